// What the window tests share: the paper example opened in a window that does not replan by
// itself, closed without the "save changes?" question, the long random project, the time a plan
// may take (scaled for sanitizer builds, see CMakeLists.txt) and the answer to a modal dialog.
#pragma once

#include "model/document.h"
#include "random_script.h"
#include "widgets/main_window.h"

#include <QApplication>
#include <QStandardPaths>
#include <QString>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <functional>
#include <memory>

namespace testing_support {

inline const QString kPaper = QStringLiteral(BS_SOURCE_DIR "/assets/examples/paper-table3.json");
//! Sanitizer builds plan many times slower; the waits grow with them (they assert no time).
inline constexpr int kPlanTimeoutMs = 30000 * BS_TEST_TIME_SCALE;

//! For initTestCase: QSettings go to a test location.
inline void isolateSettings()
{
    QStandardPaths::setTestModeEnabled(true);
}

//! For init: a window on the paper example that plans only when asked.
inline void openPaperWindow(std::unique_ptr<bs::widgets::MainWindow> &window)
{
    window = std::make_unique<bs::widgets::MainWindow>();
    window->setAutoReplan(false);
    QString error;
    QVERIFY2(window->openFile(kPaper, &error), qPrintable(error));
}

//! For cleanup: closes the window without asking to save.
inline void closeWindow(std::unique_ptr<bs::widgets::MainWindow> &window)
{
    window->document()->undoStack()->setClean();
    window.reset();
}

//! A joint-space project of `viaPoints` random via points (a recording), fixed T at 0.6 s each.
inline bs::Project longProject(int viaPoints)
{
    QString error;
    bs::Project project = *bs::Document::newProject(QStringLiteral("g-balance"), &error);
    project.space = bs::ViaPointSpace::Joint;
    project.viaPoints.clear();
    for (const auto &lengths : randomScript(viaPoints, 42))
        project.viaPoints.push_back(lengths);
    project.policy.kind = bs::planner::PolicyKind::Fixed;
    project.policy.totalTime = 0.6 * (viaPoints - 1);
    return project;
}

//! A project whose plan runs for a second or more (more under the sanitizers), for tests that
//! act while it runs: 600 random via points at 0.5 s each with one interval bounded (at least
//! 0.1 s, which the plan keeps anyway), so that the windowed solve plans it: Newton's method,
//! which leaves interval bounds to the windows, plans 1000 via points in a tenth of a second.
inline bs::Project slowProject()
{
    bs::Project project = longProject(600);
    project.policy.totalTime = 0.5 * 599;
    project.timing.assign(project.viaPoints.size(), bs::planner::ViaPointTiming{});
    project.timing[0].minInterval = 0.1;
    return project;
}

//! Runs `handle` on the next modal dialog, from the event loop that its exec() runs (exec()
//! blocks the test until the dialog closes).
inline void whenModal(std::function<void(QWidget *)> handle)
{
    auto *timer = new QTimer;
    timer->setInterval(10);
    QObject::connect(timer, &QTimer::timeout, timer, [timer, handle] {
        if (QWidget *dialog = QApplication::activeModalWidget()) {
            timer->stop();
            timer->deleteLater();
            handle(dialog);
        }
    });
    timer->start();
}

} // namespace testing_support
