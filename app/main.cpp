// sarsnap: the workstation. What it opens at start: see Startup.h; --lang de|en overrides the
// system locale; --trainee-screen N adds the trainee's display on screen N.
#include "MainWindow.h"
#include "base/Error.h"
#include "base/Memory.h"
#include "base/OpenCvThreads.h"
#include "panels/RequestPanel.h"
#include "Startup.h"
#include "PerspectiveViewGl.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QGuiApplication>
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
    QCoreApplication::setApplicationName("sarsnap");
    QCoreApplication::setOrganizationName("sarsnap");
    QCoreApplication::setApplicationVersion(SARSNAP_VERSION);
    // The command line first, without an application object: --help, --version and a wrong
    // option are answered by a QCoreApplication, which needs no display (QApplication aborts
    // without one).
    QCommandLineParser parser;
    sarsnap::app::addStartOptions(parser);
    QStringList arguments;
    for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
    arguments = sarsnap::app::withoutQtOptions(arguments); // QApplication takes those when it starts
    if (!parser.parse(arguments) || parser.isSet("help") || parser.isSet("help-all") || parser.isSet("version")) {
        QCoreApplication text(argc, argv);
        parser.process(arguments); // prints the help, the version or the error, and exits
        return 0;
    }
    QString optionError;
    const auto options = sarsnap::app::startOptions(parser, &optionError);
    if (!options) {
        std::fprintf(stderr, "sarsnap: %s\n", qPrintable(optionError));
        return 2;
    }
    QApplication app(argc, argv);
    const QString code = !options->language.isEmpty() ? options->language : QLocale::system().name().left(2);
    QTranslator qt, ours;
    // Numbers follow the interface language (German decimals with --lang de).
    if (!options->language.isEmpty()) QLocale::setDefault(QLocale(code));
    if (code != "en") {
        if (qt.load(QLocale(code), "qtbase", "_", QLibraryInfo::path(QLibraryInfo::TranslationsPath))) app.installTranslator(&qt);
        if (ours.load(":/i18n/sarsnap_" + code + ".qm")) app.installTranslator(&ours);
    }

    sarsnap::app::MainWindow w;
    w.show();
    const QString autosaveError = sarsnap::app::startSession(w, options->scenes, options->defaultSceneOnly);
    if (!autosaveError.isEmpty()) w.requestPanel()->showMessage(autosaveError, sarsnap::app::RequestPanel::MessageKind::Error);
    // The trainee's display beside the station; a screen this display lacks is said, not guessed
    // (the instructor's own screen would be covered).
    if (options->traineeScreen > 0 && !w.showTraineeScreen(options->traineeScreen - 1))
        std::fprintf(stderr, "sarsnap: --trainee-screen %d: this display has %d screen(s); no trainee display opened\n",
                     options->traineeScreen, static_cast<int>(QGuiApplication::screens().size()));
    return app.exec();
}
