// balance-studio: main() parses the arguments, makes the application object the action needs and
// hands over to the window (window.cpp) or the headless actions (cli_actions.cpp).
#include "cli_actions.h"
#include "cli_parser.h"
#include "translations.h"
#include "window.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QTextStream>

#include <memory>

using namespace Qt::StringLiterals;

namespace {

QtMessageHandler g_defaultHandler = nullptr;

//! Headless, Qt's note that XDG_RUNTIME_DIR is unset (it then uses a private folder in /tmp) is
//! noise on stderr, where scripts expect one line per problem.
void quietHeadless(QtMsgType type, const QMessageLogContext &context, const QString &message)
{
    if (message.startsWith(u"QStandardPaths: XDG_RUNTIME_DIR not set"_s))
        return;
    g_defaultHandler(type, context, message);
}

//! Whether Qt can find a display for the window: one of the X11 and Wayland variables, or a
//! platform the caller chose (offscreen, vnc, ...). Checked before QApplication, which would abort.
bool haveDisplay()
{
    return !qEnvironmentVariableIsEmpty("DISPLAY") ||
           !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") ||
           !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
}

QStringList argumentList(int argc, char *argv[])
{
    QStringList arguments;
    for (int i = 0; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    return arguments;
}

} // namespace

int main(int argc, char *argv[])
{
    using bs::app::CommandLineRequest;
    // Parsed once here to choose the application object; parsed again below, once the translator
    // is installed, so that the help and the usage errors are in the user's language.
    const CommandLineRequest decided = bs::app::parseCommandLine(argumentList(argc, argv));
    const bool window = decided.needsWindow() &&
                        (decided.action == CommandLineRequest::Action::Screenshot || haveDisplay());
    if (window)
        return bs::app::runWindow(argc, argv, decided);
    // Headless: --plan, --export, --verify and --report never need a display: Qt's offscreen
    // platform unless the caller chose one. Only --report paints (fonts need a QGuiApplication).
    const bool report =
        decided.action == CommandLineRequest::Action::Report ||
        (decided.action == CommandLineRequest::Action::Assess && !decided.outputPath.isEmpty());
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    if (report)
        g_defaultHandler = qInstallMessageHandler(quietHeadless);
    std::unique_ptr<QCoreApplication> application =
        report ? std::make_unique<QGuiApplication>(argc, argv)
               : std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName(u"balance-studio"_s);
    QCoreApplication::setApplicationVersion(QStringLiteral(BS_VERSION));
    bs::app::installTranslations(bs::app::uiLocale(false)); // the command line follows LANG
    QTextStream out(stdout);
    QTextStream err(stderr);
    // A window without a display: runCommandLine says so in one line and exits 2.
    return bs::app::runCommandLine(bs::app::parseCommandLine(QCoreApplication::arguments()), out,
                                   err);
}
