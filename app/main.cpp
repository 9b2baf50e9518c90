// sarsnap: the workstation. What it opens at start: see Startup.h; --lang de|en overrides the
// system locale.
#include "MainWindow.h"
#include "base/Error.h"
#include "base/Memory.h"
#include "base/OpenCvThreads.h"
#include "panels/RequestPanel.h"
#include "Startup.h"
#include "PerspectiveViewGl.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QSurfaceFormat>
#include <QTranslator>

#include <cstdio>

int main(int argc, char** argv)
{
    sarsnap::core::retainLayerMemory();
    try {
        sarsnap::core::applyOpenCvThreadsVariable(); // Debian's OpenCV ignores it (base/OpenCvThreads.h)
    } catch (const sarsnap::core::InputError& e) {
        std::fprintf(stderr, "sarsnap: %s\n", e.what());
        return 2;
    }
    // The out-the-window view's OpenGL format for every window, before the first (Qt composes a
    // QOpenGLWidget in its window's context, which must match the widget's).
    QSurfaceFormat::setDefaultFormat(sarsnap::ui::PerspectiveViewGl::surfaceFormat());
    QApplication app(argc, argv);
    QApplication::setApplicationName("sarsnap");
    QApplication::setOrganizationName("sarsnap");
    QApplication::setApplicationVersion(SARSNAP_VERSION);
    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "SAR snapshot simulation workstation"));
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption lang("lang", QApplication::translate("main", "User interface language (de, en)."), "code");
    QCommandLineOption fresh("default-scene", QApplication::translate("main", "Open the embedded default scene, not the last session."));
    parser.addOption(lang);
    parser.addOption(fresh);
    parser.addPositionalArgument("scene", QApplication::translate("main", "Scene manifest to open"));
    parser.process(app);

    const QString code = parser.isSet(lang) ? parser.value(lang) : QLocale::system().name().left(2);
    QTranslator qt, ours;
    // Numbers follow the interface language (German decimals with --lang de).
    if (parser.isSet(lang)) QLocale::setDefault(QLocale(code));
    if (code != "en") {
        if (qt.load(QLocale(code), "qtbase", "_", QLibraryInfo::path(QLibraryInfo::TranslationsPath))) app.installTranslator(&qt);
        if (ours.load(":/i18n/sarsnap_" + code + ".qm")) app.installTranslator(&ours);
    }

    sarsnap::app::MainWindow w;
    w.show();
    const QString autosaveError = sarsnap::app::startSession(w, parser.positionalArguments(), parser.isSet(fresh));
    if (!autosaveError.isEmpty()) w.requestPanel()->showMessage(autosaveError, sarsnap::app::RequestPanel::MessageKind::Error);
    return app.exec();
}
