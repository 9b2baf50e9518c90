// sarsnap: the workstation. Opens the embedded default scene unless a manifest is given.
#include "MainWindow.h"
#include "Memory.h"

#include <QApplication>
#include <QCommandLineParser>

int main(int argc, char** argv)
{
    sarsnap::core::retainLayerMemory();
    QApplication app(argc, argv);
    QApplication::setApplicationName("sarsnap");
    QApplication::setOrganizationName("sarsnap");
    QApplication::setApplicationVersion(SARSNAP_VERSION);
    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "SAR snapshot simulation workstation"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("scene", QApplication::translate("main", "Scene manifest (default: the embedded default scene)"));
    parser.process(app);
    sarsnap::app::MainWindow w;
    w.show();
    w.openScene(parser.positionalArguments().value(0, "default"));
    return app.exec();
}
