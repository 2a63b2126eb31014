#include "window.h"

#include "translations.h"
#include "widgets/main_window.h"
#include "widgets/platform_view.h"
#include "widgets/playback_clock.h"
#include "widgets/summary_strip.h"

#include <QApplication>
#include <QDir>
#include <QEventLoop>
#include <QIcon>
#include <QMessageBox>
#include <QSettings>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>

#include <functional>

using namespace Qt::StringLiterals;

namespace bs::app {

namespace {

//! The longest a screenshot waits for its plan before it grabs the window anyway [ms].
constexpr int kScreenshotPlanTimeoutMs = 120000;

void setNames()
{
    QCoreApplication::setOrganizationName(u"balance-studio"_s);
    QCoreApplication::setApplicationName(u"balance-studio"_s);
    QCoreApplication::setApplicationVersion(QStringLiteral(BS_VERSION));
}

//! Runs the event loop until `ready` holds, a signal of `sender` re-checking it, or `timeoutMs`
//! passed. Returns `ready()`.
template <typename Sender, typename Signal>
bool waitFor(const Sender *sender, Signal signal, const std::function<bool()> &ready, int timeoutMs)
{
    if (ready())
        return true;
    QEventLoop loop;
    QObject::connect(sender, signal, &loop, [&] {
        if (ready())
            loop.quit();
    });
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    loop.exec();
    return ready();
}

int screenshot(widgets::MainWindow &window, const CommandLineRequest &request)
{
    QTextStream err(stderr);
    const QString &path = request.outputPath;
    auto fail = [&](const QString &message) {
        err << message << Qt::endl;
        return static_cast<int>(ExitCode::BadInput);
    };
    window.resize(1600, 1000);
    // The 3D view is in every screenshot (its placeholder without OpenGL), whatever the size of
    // the screen it is taken on.
    if (!window.platformViewAction()->isChecked())
        window.platformViewAction()->trigger();
    window.show();
    QEventLoop loop;
    bool shown = false;
    QObject::connect(&window, &widgets::MainWindow::planShown, &loop, [&] {
        shown = true;
        loop.quit();
    });
    QTimer::singleShot(kScreenshotPlanTimeoutMs, &loop, &QEventLoop::quit);
    const bool planning = window.plan();
    if (planning)
        loop.exec();
    if (planning && !shown)
        return fail(QCoreApplication::translate("CommandLine",
                                                "%1: the plan did not finish within %2 s; no "
                                                "screenshot was written")
                        .arg(QCoreApplication::applicationName())
                        .arg(kScreenshotPlanTimeoutMs / 1000));
    // The pose charts and the 3D view: the pose track and the scene's mesh come from workers.
    waitFor(
        &window, &widgets::MainWindow::poseTrackShown, [&] { return !window.isPoseTrackPending(); },
        kScreenshotPlanTimeoutMs);
    waitFor(
        window.platformView(), &widgets::PlatformView::sceneLoaded,
        [&] { return !window.platformView()->isLoadingScene(); }, kScreenshotPlanTimeoutMs);
    if (request.atSeconds) {
        widgets::PlaybackClock *clock = window.clock();
        const QLocale c = QLocale::c();
        const QString who = request.projectPath.isEmpty() ? QCoreApplication::applicationName()
                                                          : request.projectPath;
        if (clock->duration() <= 0.0)
            return fail(QCoreApplication::translate(
                            "CommandLine", "%1: --at %2: there is no planned motion to put the "
                                           "cursor on; no screenshot was written")
                            .arg(who, c.toString(*request.atSeconds, 'g', 6)));
        if (*request.atSeconds > clock->duration())
            return fail(QCoreApplication::translate(
                            "CommandLine", "%1: --at %2: the motion ends at %3 s; no screenshot "
                                           "was written")
                            .arg(who, c.toString(*request.atSeconds, 'g', 6),
                                 c.toString(clock->duration(), 'g', 12)));
        clock->setTime(*request.atSeconds);
    }
    QCoreApplication::processEvents();
    if (!window.grab().save(path, "PNG")) {
        err << QCoreApplication::translate("CommandLine", "%1: %2: cannot write the image")
                   .arg(QCoreApplication::applicationName(), path)
            << Qt::endl;
        return static_cast<int>(ExitCode::BadInput);
    }
    // What the screenshot shows: the plan's verdict as the summary strip states it.
    QTextStream(stdout) << QCoreApplication::translate("CommandLine",
                                                       "%1: window written with the plan: %2")
                               .arg(path, window.summary()->verdict())
                        << Qt::endl;
    return static_cast<int>(ExitCode::Ok);
}

} // namespace

int runWindow(int &argc, char *argv[], const CommandLineRequest &request)
{
    const bool headless = request.action == CommandLineRequest::Action::Screenshot;
    // A screenshot under a display (Xvfb, a desktop) uses it, so that the 3D view is drawn;
    // without one, Qt's offscreen platform (the 3D view then shows its placeholder).
    if (headless && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") &&
        qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication application(argc, argv);
    setNames();
    QIcon icon;
    for (int size : {16, 24, 32, 48, 64, 128, 256})
        icon.addFile(QStringLiteral(":/icons/%1x%1/apps/balance-studio.png").arg(size));
    QApplication::setWindowIcon(icon);
    QGuiApplication::setDesktopFileName(QStringLiteral("io.github.gbalance.BalanceStudio"));
    // A screenshot must not depend on (or change) the user's saved window layout.
    QTemporaryDir settingsDir;
    if (headless)
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir.path());
    // After the settings path: a screenshot follows the system locale (LANG), not saved choices.
    installTranslations(uiLocale(!headless));

    widgets::MainWindow window;
    if (!request.projectPath.isEmpty()) {
        QString error;
        if (!window.openFile(request.projectPath, &error)) {
            QTextStream(stderr) << error << Qt::endl;
            if (headless)
                return static_cast<int>(ExitCode::BadInput);
            QMessageBox::warning(&window,
                                 QCoreApplication::translate("CommandLine", "Open project"), error);
        }
    }
    if (headless)
        return screenshot(window, request);
    // Autosave and the offer of what a crash left: the interactive window only (never the
    // screenshot nor the command line).
    window.setAutosaveEnabled(true);
    window.show();
    window.offerRecovery();
    return QApplication::exec();
}

} // namespace bs::app
