// The window: T < T_min blocks planning, a plan completes on the worker and fills the charts,
// Cancel ends a long run, the event loop keeps running while planning, stale results are
// dropped, an infeasible plan offers its fix, the title follows the undo stack, the charts stay
// decimated at 1000 via points. No test sleeps: QSignalSpy::wait and QTRY_*.
#include "model/curves_csv.h"
#include "model/document.h"
#include "model/motion_verify.h"
#include "model/scene_link.h"
#include "model/via_point_model.h"
#include "scene_dialog.h"
#include "widgets/main_window.h"
#include "widgets/plan_charts.h"
#include "widgets/summary_strip.h"
#include "widgets/time_policy_panel.h"
#include "widgets/via_point_editor.h"
#include "window_fixture.h"

#include <QAction>
#include <QChart>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QLineSeries>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

using namespace bs;
using namespace bs::widgets;
using namespace testing_support;

namespace {

const QString kSurf = QStringLiteral(BS_SOURCE_DIR "/assets/scenes/surf.gltf");

} // namespace

class TestMainWindow : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void totalTimeBelowTMinShowsTheErrorAndBlocksPlanning();
    void planCompletesOnTheWorkerAndFillsTheCharts();
    void cancelEndsALongRun();
    void eventLoopKeepsRunningWhilePlanning();
    void staleResultsAreDropped();
    void autoReplanIsDebounced();
    void infeasiblePlanOffersTheSmallestFeasibleTime();
    void titleFollowsTheUndoStack();
    void pasteInTheEditorIsOneUndoStep();
    void weightedSliderMapsFasterToSmoother();
    void chartsStayDecimatedAndExport();
    void legendAndBaselineToggle();
    void exportWritesVerifiedMotionFiles();
    void sceneDialogLinksTheSceneAndUndoRestoresIt();
    void sceneThatCannotBeReadIsAnErrorInPlace();

private:
    std::unique_ptr<MainWindow> m_window;
};

void TestMainWindow::initTestCase()
{
    isolateSettings();
}

void TestMainWindow::init()
{
    openPaperWindow(m_window);
}

void TestMainWindow::cleanup()
{
    closeWindow(m_window);
}

void TestMainWindow::totalTimeBelowTMinShowsTheErrorAndBlocksPlanning()
{
    TimePolicyPanel *panel = m_window->policyPanel();
    QVERIFY(panel->canPlan());
    QVERIFY(panel->tMin().has_value());
    QCOMPARE(panel->tMinLabel()->text(), QStringLiteral("T_min = 1.93 s (cylinder 6)"));
    QVERIFY(panel->errorLabel()->isHidden());

    QSignalSpy blocked(panel, &TimePolicyPanel::blockedChanged);
    panel->totalTimeBox()->setValue(1.5);
    QCOMPARE(m_window->document()->project().policy.totalTime, 1.5);
    QCOMPARE(blocked.count(), 1);
    QVERIFY(!panel->canPlan());
    QVERIFY(!panel->errorLabel()->isHidden());
    const QString error = panel->errorLabel()->text();
    QVERIFY2(error.contains(QStringLiteral("1.50 s")) && error.contains(QStringLiteral("1.93 s")),
             qPrintable(error));
    QVERIFY(!m_window->planAction()->isEnabled());

    QSignalSpy started(m_window->runner(), &PlanningRunner::started);
    QVERIFY(!m_window->plan());
    QCOMPARE(started.count(), 0);
    QVERIFY(!m_window->runner()->isRunning());

    // Back above T_min: the error goes and planning is possible again.
    panel->totalTimeBox()->setValue(2.5);
    QVERIFY(panel->canPlan());
    QVERIFY(panel->errorLabel()->isHidden());
    QVERIFY(m_window->planAction()->isEnabled());
    // The two spin-box edits merged into one step.
    QCOMPARE(m_window->document()->undoStack()->count(), 1);
}

void TestMainWindow::planCompletesOnTheWorkerAndFillsTheCharts()
{
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    QVERIFY(m_window->runner()->isRunning());
    QVERIFY(shown.wait(kPlanTimeoutMs));
    QVERIFY(!m_window->runner()->isRunning());
    QVERIFY(m_window->shownPlan().has_value());
    QVERIFY2(m_window->shownPlan()->result->status == planner::PlanStatus::Ok,
             planner::toString(m_window->shownPlan()->result->status));
    QCOMPARE(m_window->summary()->verdict(), QStringLiteral("\u2714 Feasible"));
    PlanCharts *charts = m_window->charts();
    for (auto kind :
         {PlanCharts::Position, PlanCharts::Velocity, PlanCharts::Acceleration, PlanCharts::Jerk}) {
        const QList<QLineSeries *> series = charts->cylinderSeries(kind);
        QCOMPARE(series.size(), 6);
        for (QLineSeries *s : series) {
            QVERIFY(s->count() > 100);
            QCOMPARE(s->at(0).x(), 0.0);
            QVERIFY(qAbs(s->at(s->count() - 1).x() - 8.0) < 1e-9);
        }
    }
    // Position starts at the first via point and ends at the last one (cylinder 1: 657 -> 733).
    const QLineSeries *l1 = charts->cylinderSeries(PlanCharts::Position).at(0);
    QVERIFY(qAbs(l1->at(0).y() - 657.0) < 1e-6);
    QVERIFY(qAbs(l1->at(l1->count() - 1).y() - 733.0) < 1e-6);
    QCOMPARE(charts->visibleRange(), std::make_pair(0.0, 8.0));
    QVERIFY(m_window->issueText().isEmpty());
}

void TestMainWindow::cancelEndsALongRun()
{
    m_window->document()->reset(slowProject());
    PlanningRunner *runner = m_window->runner();
    QSignalSpy progress(runner, &PlanningRunner::progress);
    QSignalSpy finished(runner, &PlanningRunner::finished);
    QVERIFY(m_window->plan());
    QVERIFY(progress.wait(kPlanTimeoutMs)); // it is really running
    QElapsedTimer sinceCancel;
    sinceCancel.start();
    m_window->cancelAction()->trigger();
    QVERIFY(finished.wait(kPlanTimeoutMs));
    const auto outcome = finished.at(0).at(0).value<PlanOutcome>();
    QVERIFY2(outcome.result->status == planner::PlanStatus::Cancelled,
             planner::toString(outcome.result->status));
    QVERIFY(!runner->isRunning());
    QVERIFY(!m_window->cancelAction()->isEnabled());
    qInfo("cancelled after %lld ms", static_cast<long long>(sinceCancel.elapsed()));
}

void TestMainWindow::eventLoopKeepsRunningWhilePlanning()
{
    m_window->document()->reset(slowProject());
    int ticks = 0;
    QTimer timer;
    timer.setInterval(5);
    connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
    timer.start();
    PlanningRunner *runner = m_window->runner();
    QSignalSpy progress(runner, &PlanningRunner::progress);
    QSignalSpy finished(runner, &PlanningRunner::finished);
    QElapsedTimer clock;
    clock.start();
    QVERIFY(m_window->plan());
    QVERIFY(finished.wait(kPlanTimeoutMs));
    const qint64 ms = clock.elapsed();
    const auto outcome = finished.at(0).at(0).value<PlanOutcome>();
    QVERIFY(outcome.result->status == planner::PlanStatus::Ok ||
            outcome.result->status == planner::PlanStatus::Infeasible);
    // The timer kept ticking while the planner worked on its thread (a blocked GUI thread would
    // give one tick), and progress stayed within ~25 reports a second.
    QVERIFY2(ticks >= 5, qPrintable(QStringLiteral("%1 ticks in %2 ms").arg(ticks).arg(ms)));
    QVERIFY2(progress.count() <= ms / PlanningRunner::kProgressIntervalMs + 2,
             qPrintable(QStringLiteral("%1 reports in %2 ms").arg(progress.count()).arg(ms)));
    QVERIFY(progress.count() >= 1);
    QCOMPARE(m_window->charts()->cylinderSeries(PlanCharts::Velocity).size(), 6);
    qInfo("%d ticks and %lld progress reports in %lld ms", ticks,
          static_cast<long long>(progress.count()), static_cast<long long>(ms));
}

void TestMainWindow::staleResultsAreDropped()
{
    m_window->document()->reset(slowProject());
    PlanningRunner *runner = m_window->runner();
    QSignalSpy finished(runner, &PlanningRunner::finished);
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    const quint64 planned = runner->runningGeneration();
    // An edit while planning: the run's result belongs to an older document.
    QVERIFY(m_window->viaPointModel()->setData(m_window->viaPointModel()->index(5, 0), 700.0));
    QVERIFY(m_window->document()->generation() != planned);
    QVERIFY(finished.wait(kPlanTimeoutMs));
    QCOMPARE(finished.at(0).at(0).value<PlanOutcome>().generation, planned);
    QCOMPARE(shown.count(), 0);
    QVERIFY(!m_window->shownPlan().has_value());
}

void TestMainWindow::autoReplanIsDebounced()
{
    m_window->setAutoReplan(true);
    QSignalSpy started(m_window->runner(), &PlanningRunner::started);
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    ViaPointModel *model = m_window->viaPointModel();
    for (double v : {700.0, 701.0, 702.0, 703.0})
        QVERIFY(model->setData(model->index(2, 1), v));
    QVERIFY(shown.wait(kPlanTimeoutMs));
    QCOMPARE(started.count(), 1); // four quick edits, one plan
    QCOMPARE(m_window->shownPlan()->generation, m_window->document()->generation());
}

void TestMainWindow::infeasiblePlanOffersTheSmallestFeasibleTime()
{
    PlatformSpec platform = m_window->document()->project().platform;
    platform.limits.acceleration = planner::uniform(100.0);
    m_window->document()->setPlatform(platform);
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    QVERIFY(shown.wait(kPlanTimeoutMs));
    QVERIFY2(m_window->shownPlan()->result->status == planner::PlanStatus::Infeasible,
             planner::toString(m_window->shownPlan()->result->status));
    QCOMPARE(m_window->summary()->verdict(), QStringLiteral("\u2716 Infeasible"));
    const QString issue = m_window->issueText();
    QVERIFY2(issue.contains(QStringLiteral("Cylinder 5")) &&
                 issue.contains(QStringLiteral("t = 6.22 s")) &&
                 issue.contains(QStringLiteral("acceleration limit is 100.0 mm/s\u00b2")),
             qPrintable(issue));
    QVERIFY2(issue.contains(QStringLiteral("9.40 s")), qPrintable(issue));
    QVERIFY(m_window->fixAction()->isEnabled());

    m_window->fixAction()->trigger();
    QCOMPARE(m_window->document()->project().policy.totalTime, 9.40);
    QVERIFY(shown.wait(kPlanTimeoutMs));
    QVERIFY2(m_window->shownPlan()->result->status == planner::PlanStatus::Ok,
             planner::toString(m_window->shownPlan()->result->status));
    QVERIFY(m_window->issueText().isEmpty());
}

void TestMainWindow::titleFollowsTheUndoStack()
{
    QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("paper-table3.json[*]")));
    QVERIFY(!m_window->isWindowModified());
    ViaPointModel *model = m_window->viaPointModel();
    QVERIFY(model->setData(model->index(1, 1), 640.0));
    QVERIFY(m_window->isWindowModified());
    m_window->document()->undoStack()->undo();
    QVERIFY(!m_window->isWindowModified());

    QTemporaryDir dir;
    QVERIFY(model->setData(model->index(1, 1), 640.0));
    QString error;
    QVERIFY(m_window->document()->save(dir.filePath(QStringLiteral("copy.json")), &error));
    QVERIFY(!m_window->isWindowModified());
    QTRY_VERIFY(m_window->windowTitle().startsWith(QStringLiteral("copy.json")));
}

void TestMainWindow::pasteInTheEditorIsOneUndoStep()
{
    ViaPointEditor *editor = m_window->viaPointEditor();
    editor->selectRow(0);
    QVERIFY(editor->paste(QStringLiteral("700,650,700,700,700,600\n701,651,701,701,701,601\n"
                                         "702,652,702,702,702,602\n")));
    QCOMPARE(m_window->viaPointModel()->rowCount(), 9);
    QCOMPARE(m_window->document()->undoStack()->count(), 1);
    QCOMPARE(m_window->document()->project().viaPoints[1][0], 700.0);
    m_window->document()->undoStack()->undo();
    QCOMPARE(m_window->viaPointModel()->rowCount(), 6);
    QSignalSpy message(editor, &ViaPointEditor::message);
    QVERIFY(!editor->paste(QStringLiteral("not numbers at all\n1,2")));
    QCOMPARE(message.count(), 1);
}

void TestMainWindow::weightedSliderMapsFasterToSmoother()
{
    QCOMPARE(TimePolicyPanel::positionOf(1.0, 1e-5), TimePolicyPanel::kSliderSteps / 2);
    QCOMPARE(TimePolicyPanel::jerkWeightAt(TimePolicyPanel::kSliderSteps / 2), 1e-5);
    QVERIFY(TimePolicyPanel::jerkWeightAt(80) > TimePolicyPanel::jerkWeightAt(20));
    for (int p : {0, 17, 50, 83, 100})
        QCOMPARE(TimePolicyPanel::positionOf(1.0, TimePolicyPanel::jerkWeightAt(p)), p);

    // Smoother (right) plans a longer motion with less jerk.
    planner::TimePolicy policy = m_window->document()->project().policy;
    policy.kind = planner::PolicyKind::Weighted;
    m_window->document()->setTimePolicy(policy);
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    double time[2], jerk[2];
    for (int i = 0; i < 2; ++i) {
        m_window->policyPanel()->smoothnessSlider()->setValue(i == 0 ? 30 : 70);
        QVERIFY(m_window->plan());
        QVERIFY(shown.wait(kPlanTimeoutMs));
        time[i] = m_window->shownPlan()->result->totalTime;
        jerk[i] = m_window->shownPlan()->result->jerk;
    }
    QVERIFY(time[1] > time[0]);
    QVERIFY(jerk[1] < jerk[0]);
}

void TestMainWindow::chartsStayDecimatedAndExport()
{
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    m_window->document()->reset(longProject(1000));
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    QVERIFY(shown.wait(kPlanTimeoutMs));
    PlanCharts *charts = m_window->charts();
    const double width = charts->chart(PlanCharts::Velocity)->plotArea().width();
    QVERIFY(width > 100);
    for (QLineSeries *s : charts->cylinderSeries(PlanCharts::Velocity)) {
        // At most two points (minimum and maximum) per pixel column and the two ends, however long
        // the script.
        QVERIFY2(s->count() <= 2 * static_cast<int>(width) + 4,
                 qPrintable(QStringLiteral("%1 points for %2 px").arg(s->count()).arg(width)));
        QVERIFY(qAbs(s->at(s->count() - 1).x() - 0.6 * 999) < 1e-6);
    }

    QTemporaryDir dir;
    QString error;
    const QString png = dir.filePath(QStringLiteral("charts.png"));
    QVERIFY2(charts->exportPng(png, &error), qPrintable(error));
    QVERIFY(QFile(png).size() > 1000);
    // File > Export curves as CSV writes what serializeCurvesCsv gives for the shown plan.
    QVERIFY(m_window->shownPlan());
    const QList<QByteArray> lines =
        serializeCurvesCsv(m_window->shownPlan()->result->spline, 0.1).trimmed().split('\n');
    QVERIFY(lines[0].startsWith("t_s,L1_mm,L2_mm"));
    QCOMPARE(lines[0].split(',').size(), 25);
    QCOMPARE(lines.size(), 1 + 5995); // 0 .. 599.4 s every 0.1 s
    QVERIFY(lines.last().startsWith("599.4,"));
}

void TestMainWindow::legendAndBaselineToggle()
{
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    QVERIFY(shown.wait(kPlanTimeoutMs));
    PlanCharts *charts = m_window->charts();
    charts->setCylinderVisible(2, false);
    for (auto kind : {PlanCharts::Position, PlanCharts::Jerk})
        QVERIFY(!charts->cylinderSeries(kind).at(2)->isVisible());
    QVERIFY(charts->cylinderSeries(PlanCharts::Position).at(1)->isVisible());
    charts->setCylinderVisible(2, true);
    QVERIFY(charts->cylinderSeries(PlanCharts::Velocity).at(2)->isVisible());

    QVERIFY(charts->baselineSeries(PlanCharts::Velocity).at(0)->count() == 0);
    charts->setBaselineVisible(true);
    QLineSeries *baseline = charts->baselineSeries(PlanCharts::Velocity).at(0);
    QVERIFY(baseline->isVisible());
    QVERIFY(baseline->count() > 100);
    QVERIFY(qAbs(baseline->at(baseline->count() - 1).x() - 8.0) < 1e-9);
}

void TestMainWindow::exportWritesVerifiedMotionFiles()
{
    // File > Export motion, without the dialog: every format of a scene-linked example, written
    // on the worker and passed by the independent verifier.
    QString error;
    QVERIFY2(m_window->openFile(QStringLiteral(BS_SOURCE_DIR "/assets/examples/surf-waves.json"),
                                &error),
             qPrintable(error));
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    QVERIFY(shown.wait(kPlanTimeoutMs));
    QVERIFY(m_window->exportMotionAction()->isEnabled());
    QTemporaryDir dir;
    QSignalSpy exported(m_window.get(), &MainWindow::motionExported);
    const struct
    {
        const char *file;
        MotionFormat format;
    } cases[] = {{"surf.motion.json", MotionFormat::Motion},
                 {"surf.csv", MotionFormat::Csv},
                 {"surf.glb", MotionFormat::Gltf}};
    for (const auto &c : cases) {
        const QString path = dir.filePath(QString::fromLatin1(c.file));
        QVERIFY(m_window->exportMotionTo(path, c.format, 50.0));
        QVERIFY(exported.wait(kPlanTimeoutMs));
        const QList<QVariant> args = exported.takeFirst();
        QVERIFY2(args.at(0).toBool(), qPrintable(args.at(1).toString()));
        const MotionCheck check = verifyMotionFile(path);
        QVERIFY2(check.ok, qPrintable(path));
    }
    // An edit makes the shown plan out of date: nothing is exported until it is planned again.
    m_window->setAutoReplan(false);
    Project changed = m_window->document()->project();
    changed.policy.totalTime += 1.0;
    m_window->document()->reset(changed, m_window->document()->filePath());
    QVERIFY(!m_window->exportMotionAction()->isEnabled());
    QVERIFY(!m_window->exportMotionTo(dir.filePath(QStringLiteral("stale.json")),
                                      MotionFormat::Motion, 100.0));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("stale.json"))));
}

void TestMainWindow::sceneDialogLinksTheSceneAndUndoRestoresIt()
{
    Document *document = m_window->document();
    QUndoStack *undo = document->undoStack();
    const std::optional<SceneLink> original = document->project().scene;
    QVERIFY(original);
    QCOMPARE(m_window->sceneSummaryText(),
             QStringLiteral("Scene: surf.gltf, platform node surfboard, cues: 2"));

    // The dialog starts from the document's link; Remove scene link + OK unlinks it.
    {
        SceneDialog dialog(document, m_window.get());
        QCOMPARE(dialog.scenePath(), QFileInfo(kSurf).absoluteFilePath());
        QCOMPARE(dialog.platformNode(), QStringLiteral("surfboard"));
        QVERIFY(dialog.nodeNames().contains(QStringLiteral("wave_crest")));
        QCOMPARE(dialog.cueCount(), 2);
        QCOMPARE(dialog.cue(1).node, QStringLiteral("wave_crest"));
        QVERIFY2(dialog.hashStatusText().startsWith(QStringLiteral("Matches")),
                 qPrintable(dialog.hashStatusText()));
        QVERIFY(dialog.errorText().isEmpty());
        dialog.removeSceneLink();
        dialog.accept();
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
    }
    QVERIFY(!document->project().scene);
    QCOMPARE(undo->count(), 1);
    QCOMPARE(m_window->sceneSummaryText(), QStringLiteral("No VR scene linked"));

    // Edit > VR scene: link surf.gltf again, platform node "surfboard", one cue.
    bool driven = false;
    QTimer::singleShot(0, m_window.get(), [&] {
        auto *dialog = m_window->findChild<SceneDialog *>();
        if (!dialog)
            return;
        if (dialog->setScenePath(kSurf) && dialog->setPlatformNode(QStringLiteral("surfboard")) &&
            !dialog->setPlatformNode(QStringLiteral("no such node"))) {
            dialog->addCue({QStringLiteral("wave passes"), 3, QStringLiteral("wave_crest")});
            driven = dialog->hashStatusText().startsWith(QStringLiteral("New link"));
            dialog->accept();
        }
        if (dialog->isVisible())
            dialog->reject();
    });
    m_window->sceneAction()->trigger();
    QVERIFY(driven);
    QVERIFY(!m_window->findChild<SceneDialog *>()); // closed and gone
    QCOMPARE(undo->count(), 2);
    const std::optional<SceneLink> &linked = document->project().scene;
    QVERIFY(linked);
    QCOMPARE(linked->file, QStringLiteral("../scenes/surf.gltf")); // relative to the project
    QCOMPARE(linked->platformNode, QStringLiteral("surfboard"));
    QString error;
    QCOMPARE(linked->sha256, fileSha256(kSurf, &error).value_or(QString()));
    QCOMPARE(linked->cues.size(), std::size_t(1));
    QCOMPARE(linked->cues[0].name, QStringLiteral("wave passes"));
    QCOMPARE(linked->cues[0].viaPoint, 3);
    QCOMPARE(linked->cues[0].node, QStringLiteral("wave_crest"));
    QVERIFY2(checkSceneLink(*linked, document->filePath(), &error), qPrintable(error));
    QCOMPARE(m_window->sceneSummaryText(),
             QStringLiteral("Scene: surf.gltf, platform node surfboard, cues: 1"));

    undo->undo();
    QVERIFY(!document->project().scene);
    undo->undo();
    QCOMPARE(document->project().scene, original);
    QVERIFY(document->isClean());
    undo->redo();
    undo->redo();
    QCOMPARE(document->project().scene->cues.size(), std::size_t(1));

    // An unsaved project stores the scene's absolute path.
    document->reset(*Document::newProject(QStringLiteral("g-balance"), &error));
    SceneDialog dialog(document, m_window.get());
    QVERIFY(dialog.setScenePath(kSurf));
    QVERIFY(dialog.setPlatformNode(QStringLiteral("surfboard")));
    dialog.accept();
    QVERIFY(document->project().scene);
    QCOMPARE(document->project().scene->file, QFileInfo(kSurf).absoluteFilePath());
}

void TestMainWindow::sceneThatCannotBeReadIsAnErrorInPlace()
{
    Document *document = m_window->document();
    const std::optional<SceneLink> original = document->project().scene;
    const quint64 generation = document->generation();
    QTemporaryDir dir;
    const QString garbage = dir.filePath(QStringLiteral("not-a-scene.gltf"));
    {
        QFile file(garbage);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("this is not a scene\n");
    }
    for (const QString &path : {garbage, kPaper, dir.filePath(QStringLiteral("missing.glb"))}) {
        SceneDialog dialog(document, m_window.get());
        QVERIFY2(!dialog.setScenePath(path), qPrintable(path));
        QVERIFY2(dialog.errorText().contains(path), qPrintable(dialog.errorText()));
        QVERIFY(dialog.nodeNames().isEmpty());
        QVERIFY(!dialog.sceneLink());
        dialog.accept(); // refused: stays open with the error
        QCOMPARE(dialog.result(), int(QDialog::Rejected));
        QVERIFY(!dialog.errorText().isEmpty());
    }
    QCOMPARE(document->project().scene, original);
    QCOMPARE(document->undoStack()->count(), 0);
    QCOMPARE(document->generation(), generation);
}

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
