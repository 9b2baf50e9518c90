// The workstation window: opens the default scene off the GUI thread, shows its terrain, reports
// a bad scene in a dialog and keeps the previous one; a screenshot is written for the README.
#include "MainWindow.h"
#include "Scene.h"
#include "TerrainOverview.h"
#include "TestSupport.h"

#include <QApplication>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

using namespace sarsnap;

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void opensDefaultScene();
    void badSceneKeepsPrevious();
};

void TestMainWindow::opensDefaultScene()
{
    app::MainWindow w;
    w.show();
    QSignalSpy loaded(&w, &app::MainWindow::sceneLoaded);
    w.openScene("default");
    QVERIFY(loaded.wait(60000));
    QVERIFY(w.scene());
    QVERIFY(!w.overview()->image().isNull());
    const QImage shot = w.grab().toImage();
    // Non-blank: the hillshade gives many distinct grey levels.
    QSet<QRgb> colours;
    for (int y = 0; y < shot.height(); y += 7)
        for (int x = 0; x < shot.width(); x += 7) colours.insert(shot.pixel(x, y));
    QVERIFY2(colours.size() > 50, qPrintable(QString::number(colours.size())));
    shot.save(QString::fromStdString(test::tempDir("screenshots")) + "/mainwindow.png");
}

void TestMainWindow::badSceneKeepsPrevious()
{
    app::MainWindow w;
    QSignalSpy loaded(&w, &app::MainWindow::sceneLoaded);
    w.openScene("default");
    QVERIFY(loaded.wait(60000));
    const auto previous = w.scene();
    QSignalSpy failed(&w, &app::MainWindow::sceneFailed);
    // Close the error dialog as a user would.
    QTimer closer;
    connect(&closer, &QTimer::timeout, [] {
        for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* box = qobject_cast<QMessageBox*>(top)) box->accept();
    });
    closer.start(50);
    w.openScene("/nonexistent/scene.json");
    QVERIFY(failed.wait(20000));
    QVERIFY(failed.first().first().toString().contains("/nonexistent/scene.json"));
    QCOMPARE(w.scene(), previous);
}

QTEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
