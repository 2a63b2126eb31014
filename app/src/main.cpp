// balance-studio: main() only makes the application object; the command line is CommandLine.
#include "command_line.h"
#include "translations.h"
#include "window.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QTextStream>

#include <cstdio>
#include <cstring>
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

} // namespace

int main(int argc, char *argv[])
{
    // The window: `balance-studio [PROJECT]` and `--screenshot OUT.png [PROJECT]` (window.cpp);
    // only that path makes a QApplication.
    if (const auto window = bs::app::windowRequest(argc, argv))
        return bs::app::runWindow(argc, argv, *window);
    // Headless: --plan, --export, --verify and --report never need a display: Qt's offscreen
    // platform unless the caller chose one. Only --report paints (fonts need a QGuiApplication).
    bool headless = false;
    bool report = false;
    for (int i = 1; i < argc; ++i) {
        for (const char *option : {"--plan", "--export", "--verify", "--report"})
            headless = headless || std::strncmp(argv[i], option, std::strlen(option)) == 0;
        report = report || std::strncmp(argv[i], "--report", 8) == 0;
    }
    if (headless && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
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
    return bs::app::CommandLine::run(QCoreApplication::arguments(), out, err);
}
