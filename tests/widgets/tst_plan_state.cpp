// What the window shows about the state of its plan (issue 8, items 7-11 and 15): a plan that no
// longer matches the document is greyed with the reason and cannot be exported, the limit lines
// follow the document, export says why it is disabled (also for its shortcut), T is checked as it
// is typed, the shortest feasible time is searched on the worker and offered as a fix, a
// cancelled search or plan offers nothing, progress only moves forward in named stages, the first
// iterate of a long plan is drawn on the document's time span, and starting a plan while one
// runs shows the new one; an exception in the worker is an error result. No test sleeps:
// QSignalSpy::wait and QTRY_*.
#include "model/document.h"
#include "model/time_rounding.h"
#include "model/via_point_model.h"
#include "widgets/main_window.h"
#include "widgets/plan_charts.h"
#include "widgets/summary_strip.h"
#include "widgets/time_policy_panel.h"
#include "window_fixture.h"

#include <QAction>
#include <QChart>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <new>

using namespace bs;
using namespace bs::widgets;
using namespace testing_support;

namespace {

//! The y values of the velocity chart's limit lines.
QList<double> velocityLimitLines(PlanCharts *charts)
{
    QList<double> ys;
    for (QAbstractSeries *s : charts->chart(PlanCharts::Velocity)->series()) {
        auto *line = qobject_cast<QLineSeries *>(s);
        if (line && !charts->cylinderSeries(PlanCharts::Velocity).contains(line) &&
            !charts->baselineSeries(PlanCharts::Velocity).contains(line) && line->count() == 2)
            ys << line->at(0).y();
    }
    std::sort(ys.begin(), ys.end());
    return ys;
}

//! True when every cylinder curve is drawn grey (saturation far below the palette's).
bool curvesGreyed(PlanCharts *charts)
{
    for (QLineSeries *s : charts->cylinderSeries(PlanCharts::Position))
        if (s->pen().color().hslSaturationF() > 0.3f)
            return false;
    return true;
}

} // namespace

class TestPlanState : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void lowerLimitMarksThePlanAndRedrawsTheLimitLines();
    void editThatCannotBePlannedMarksThePlan();
    void boundaryBeyondALimitMarksThePlan();
    void cancelledReplanLeavesTheOldPlanMarked();
    void exportSaysWhyItIsDisabled();
    void totalTimeIsCheckedWhileTyping();
    void shortestFeasibleTimeIsSearchedAndOffered();
    void cancelledSearchOffersNothing();
    void cancelInEveryStageIsCancelled_data();
    void cancelInEveryStageIsCancelled();
    void progressMovesForwardInNamedStages();
    void firstIterateOfALongPlanIsDrawnOnTheDocumentSpan();
    void aSearchDuringAPlanDoesNotLeaveItsIterate();
    void startingAPlanWhileOneRunsShowsTheNewOne();
    void anExceptionInTheWorkerIsAnErrorResult();

private:
    void planAndWait(planner::PlanStatus expected);
    std::unique_ptr<MainWindow> m_window;
};

void TestPlanState::initTestCase()
{
    isolateSettings();
}

void TestPlanState::init()
{
    openPaperWindow(m_window);
}

void TestPlanState::cleanup()
{
    closeWindow(m_window);
}

void TestPlanState::planAndWait(planner::PlanStatus expected)
{
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    QVERIFY(shown.wait(kPlanTimeoutMs));
    QVERIFY2(m_window->shownPlan()->result->status == expected,
             planner::toString(m_window->shownPlan()->result->status));
}

void TestPlanState::lowerLimitMarksThePlanAndRedrawsTheLimitLines()
{
    planAndWait(planner::PlanStatus::Ok);
    PlanCharts *charts = m_window->charts();
    QCOMPARE(velocityLimitLines(charts), (QList<double>{-100.0, 100.0}));
    QVERIFY(charts->outOfDateReason().isEmpty());
    QVERIFY(!curvesGreyed(charts));
    QVERIFY(m_window->exportMotionAction()->isEnabled());

    // The platform dialog's edit: the velocity limit 100 -> 50 mm/s.
    PlatformSpec platform = m_window->document()->project().platform;
    platform.limits.velocity = planner::uniform(50.0);
    m_window->document()->setPlatform(platform);
    QCOMPARE(velocityLimitLines(charts), (QList<double>{-50.0, 50.0}));
    QVERIFY2(charts->outOfDateReason().contains(QStringLiteral("Out of date")),
             qPrintable(charts->outOfDateReason()));
    QVERIFY(curvesGreyed(charts));
    QVERIFY(!m_window->statusText().startsWith(QStringLiteral("Planned in")));
    QVERIFY(!m_window->exportMotionAction()->isEnabled());
    QVERIFY(m_window->exportBlockReason().contains(QStringLiteral("out of date")));

    // Undo brings the document back to the plan: still marked until it is planned again, and
    // the lines follow the document once more.
    m_window->document()->undoStack()->undo();
    QCOMPARE(velocityLimitLines(charts), (QList<double>{-100.0, 100.0}));
    planAndWait(planner::PlanStatus::Ok);
    QVERIFY(charts->outOfDateReason().isEmpty());
    QVERIFY(!curvesGreyed(charts));
    QVERIFY(m_window->exportMotionAction()->isEnabled());
}

void TestPlanState::editThatCannotBePlannedMarksThePlan()
{
    planAndWait(planner::PlanStatus::Ok);
    // A stroke change that leaves every pose out of reach.
    PlatformSpec platform = m_window->document()->project().platform;
    platform.limits.strokeMax = platform.limits.strokeMin + 10.0;
    m_window->document()->setPlatform(platform);
    QVERIFY(!m_window->plan());
    PlanCharts *charts = m_window->charts();
    QVERIFY2(charts->outOfDateReason().contains(QStringLiteral("cannot be planned")),
             qPrintable(charts->outOfDateReason()));
    QVERIFY(curvesGreyed(charts));
    QVERIFY(!m_window->issueText().isEmpty());
    QVERIFY(!m_window->exportMotionAction()->isEnabled());
    QVERIFY(!m_window->exportBlockReason().isEmpty());
    QVERIFY(!m_window->statusText().startsWith(QStringLiteral("Planned in")));
}

void TestPlanState::boundaryBeyondALimitMarksThePlan()
{
    planAndWait(planner::PlanStatus::Ok);
    // The planner refuses a start velocity beyond the velocity limit (the model passes it on).
    planner::Boundary boundary = m_window->document()->project().boundary;
    boundary.startVelocity = planner::uniform(150.0);
    m_window->document()->setBoundary(boundary);
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    if (m_window->plan())
        QVERIFY(shown.wait(kPlanTimeoutMs));
    PlanCharts *charts = m_window->charts();
    // The old curves stay, greyed, with the reason; the message says what is wrong.
    QVERIFY(charts->hasPlan());
    QVERIFY2(charts->outOfDateReason().contains(QStringLiteral("cannot be planned")),
             qPrintable(charts->outOfDateReason()));
    QVERIFY(curvesGreyed(charts));
    QVERIFY2(m_window->issueText().contains(QStringLiteral("start velocity")),
             qPrintable(m_window->issueText()));
    QVERIFY(!m_window->exportMotionAction()->isEnabled());
    QCOMPARE(velocityLimitLines(charts), (QList<double>{-100.0, 100.0}));
}

void TestPlanState::cancelledReplanLeavesTheOldPlanMarked()
{
    planAndWait(planner::PlanStatus::Ok);
    planner::TimePolicy policy = m_window->document()->project().policy;
    policy.totalTime = 3.0; // infeasible: the run goes on into the search
    m_window->document()->setTimePolicy(policy);
    QSignalSpy finished(m_window->runner(), &PlanningRunner::finished);
    QVERIFY(m_window->plan());
    m_window->cancelPlan();
    QVERIFY(finished.wait(kPlanTimeoutMs));
    QVERIFY(finished.at(0).at(0).value<PlanOutcome>().result->status ==
            planner::PlanStatus::Cancelled);
    PlanCharts *charts = m_window->charts();
    // The old plan is back on the charts, greyed, with the reason.
    QVERIFY(charts->hasPlan());
    QVERIFY(charts->cylinderSeries(PlanCharts::Position).at(0)->count() > 100);
    QVERIFY2(charts->outOfDateReason().contains(QStringLiteral("cancelled")),
             qPrintable(charts->outOfDateReason()));
    QVERIFY(curvesGreyed(charts));
    QCOMPARE(m_window->statusText(), QStringLiteral("Planning cancelled."));
    QVERIFY(!m_window->exportMotionAction()->isEnabled());
    QVERIFY(!m_window->fixAction()->isEnabled());
}

void TestPlanState::exportSaysWhyItIsDisabled()
{
    QAction *exportAction = m_window->exportMotionAction();
    // No plan yet.
    QVERIFY(!exportAction->isEnabled());
    QVERIFY(!m_window->exportBlockReason().isEmpty());
    QCOMPARE(exportAction->toolTip(), m_window->exportBlockReason());
    QCOMPARE(exportAction->statusTip(), m_window->exportBlockReason());
    // The disabled action swallows Ctrl+E; the window says why in the status bar instead.
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
    m_window->statusBar()->clearMessage();
    QTest::keyClick(m_window.get(), Qt::Key_E, Qt::ControlModifier);
    QCOMPARE(m_window->statusBar()->currentMessage(), m_window->exportBlockReason());

    // Infeasible: the reason names the limit.
    PlatformSpec platform = m_window->document()->project().platform;
    platform.limits.acceleration = planner::uniform(100.0);
    m_window->document()->setPlatform(platform);
    planAndWait(planner::PlanStatus::Infeasible);
    QVERIFY(!exportAction->isEnabled());
    QVERIFY2(m_window->exportBlockReason().contains(QStringLiteral("limit")),
             qPrintable(m_window->exportBlockReason()));
    QCOMPARE(exportAction->toolTip(), m_window->exportBlockReason());

    // Feasible and current: enabled, nothing to explain.
    m_window->document()->undoStack()->undo();
    planAndWait(planner::PlanStatus::Ok);
    QVERIFY(exportAction->isEnabled());
    QVERIFY(m_window->exportBlockReason().isEmpty());
    QVERIFY(exportAction->statusTip().isEmpty());
}

void TestPlanState::totalTimeIsCheckedWhileTyping()
{
    TimePolicyPanel *panel = m_window->policyPanel();
    QDoubleSpinBox *box = panel->totalTimeBox();
    const int steps = m_window->document()->undoStack()->count();
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QStringLiteral("1.5")); // no Enter yet
    // Flagged at the field with both values while typing...
    QVERIFY(!panel->errorLabel()->isHidden());
    const QString error = panel->errorLabel()->text();
    QVERIFY2(error.contains(QStringLiteral("1.50 s")) && error.contains(QStringLiteral("1.93 s")),
             qPrintable(error));
    QCOMPARE(box->toolTip(), error);
    // ... without an undo step or a change of the document per keystroke.
    QCOMPARE(m_window->document()->undoStack()->count(), steps);
    QCOMPARE(m_window->document()->project().policy.totalTime, 8.0);
    // Typing a time above T_min clears it, still without an undo step.
    box->selectAll();
    QTest::keyClicks(box, QStringLiteral("2.5"));
    QVERIFY2(panel->errorLabel()->isHidden(), qPrintable(box->text()));
    QCOMPARE(m_window->document()->undoStack()->count(), steps);
}

void TestPlanState::shortestFeasibleTimeIsSearchedAndOffered()
{
    TimePolicyPanel *panel = m_window->policyPanel();
    // T_min is labelled as the velocity bound; the button beside it is the window's action.
    QCOMPARE(panel->findShortestButton()->text(), m_window->findShortestTimeAction()->iconText());
    QVERIFY(panel->findShortestButton()->isEnabled());

    planner::TimePolicy policy = m_window->document()->project().policy;
    policy.totalTime = 3.0; // above T_min (1.93 s) and yet infeasible
    m_window->document()->setTimePolicy(policy);
    QSignalSpy found(m_window->runner(), &PlanningRunner::searchFinished);
    QSignalSpy progress(m_window->runner(), &PlanningRunner::progress);
    QTest::mouseClick(panel->findShortestButton(), Qt::LeftButton);
    QVERIFY(m_window->runner()->isSearching());
    // Without a plan the search starts at T_min; with the infeasible plan at T it starts at T,
    // as plan() does, and so offers what the plan offered (checked below).
    QVERIFY(found.wait(kPlanTimeoutMs));
    const auto outcome = found.at(0).at(0).value<SearchOutcome>();
    QVERIFY(outcome.result.status == planner::PlanStatus::Ok);
    // The real minimum of the paper example is about 4.9 s.
    QVERIFY2(outcome.result.totalTime > 4.5 && outcome.result.totalTime < 5.3,
             qPrintable(QString::number(outcome.result.totalTime)));
    for (const auto &args : std::as_const(progress))
        QVERIFY(args.at(0).value<PlanProgress>().stage == planner::PlanStage::ShortestTimeSearch);
    // Offered as a one-click fix, rounded up to the field's decimals.
    const double offered = roundUpTime(outcome.result.totalTime);
    const QString text = QStringLiteral("Set T = %1 s").arg(offered, 0, 'f', 2);
    QVERIFY(m_window->fixAction()->isEnabled());
    QCOMPARE(m_window->fixAction()->text(), text);
    QVERIFY2(m_window->issueText().contains(QString::number(offered, 'f', 2)),
             qPrintable(m_window->issueText()));
    // Planned at T = 3 s, the plan offers its own search's time; a search now offers the same.
    planAndWait(planner::PlanStatus::Infeasible);
    const double planOffer = roundUpTime(m_window->shownPlan()->result->minFeasibleTime);
    QVERIFY(m_window->findShortestTime());
    QVERIFY(found.wait(kPlanTimeoutMs));
    QCOMPARE(roundUpTime(found.last().at(0).value<SearchOutcome>().result.totalTime), planOffer);
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    m_window->fixAction()->trigger();
    QCOMPARE(m_window->document()->project().policy.totalTime, planOffer);
    QVERIFY(shown.wait(kPlanTimeoutMs));
    QVERIFY2(m_window->shownPlan()->result->status == planner::PlanStatus::Ok,
             planner::toString(m_window->shownPlan()->result->status));
}

void TestPlanState::cancelledSearchOffersNothing()
{
    QSignalSpy found(m_window->runner(), &PlanningRunner::searchFinished);
    QVERIFY(m_window->findShortestTime());
    m_window->cancelPlan();
    QVERIFY(found.wait(kPlanTimeoutMs));
    const auto outcome = found.at(0).at(0).value<SearchOutcome>();
    QVERIFY2(outcome.result.status == planner::PlanStatus::Cancelled,
             planner::toString(outcome.result.status));
    QVERIFY(std::isnan(outcome.result.totalTime));
    QVERIFY(!m_window->fixAction()->isEnabled());
    QVERIFY(m_window->issueText().isEmpty());
    QCOMPARE(m_window->statusText(), QStringLiteral("Search cancelled: no time is offered."));
}

void TestPlanState::cancelInEveryStageIsCancelled_data()
{
    // The window sees a throttled sample of the progress: the first report (first solve) and
    // the long search are always among it; tst_plan_stages cancels in every stage exactly.
    QTest::addColumn<int>("stage");
    QTest::addRow("first solve") << static_cast<int>(planner::PlanStage::FirstSolve);
    QTest::addRow("search") << static_cast<int>(planner::PlanStage::ShortestTimeSearch);
}

void TestPlanState::cancelInEveryStageIsCancelled()
{
    QFETCH(int, stage);
    // 40 random via points just above T_min: infeasible, and each stage lasts long enough for
    // the window's throttled reports to see it (the paper example plans in milliseconds).
    m_window->document()->reset(longProject(40));
    QVERIFY(m_window->policyPanel()->tMin().has_value());
    planner::TimePolicy policy = m_window->document()->project().policy;
    policy.totalTime = roundUpTime(1.1 * *m_window->policyPanel()->tMin());
    m_window->document()->setTimePolicy(policy);
    PlanningRunner *runner = m_window->runner();
    bool reached = false;
    connect(runner, &PlanningRunner::progress, this, [&](const PlanProgress &p) {
        if (static_cast<int>(p.stage) == stage && !reached) {
            reached = true;
            m_window->cancelPlan();
        }
    });
    QSignalSpy finished(runner, &PlanningRunner::finished);
    QVERIFY(m_window->plan());
    QVERIFY(finished.wait(kPlanTimeoutMs));
    QVERIFY(reached);
    const auto outcome = finished.at(0).at(0).value<PlanOutcome>();
    QVERIFY2(outcome.result->status == planner::PlanStatus::Cancelled,
             planner::toString(outcome.result->status));
    QCOMPARE(m_window->summary()->verdict(), QStringLiteral("Cancelled"));
    QVERIFY(!m_window->fixAction()->isEnabled());
    QVERIFY(!m_window->issueText().contains(QStringLiteral("smallest total time")));
}

void TestPlanState::progressMovesForwardInNamedStages()
{
    m_window->document()->reset(slowProject());
    PlanningRunner *runner = m_window->runner();
    int lastEvaluation = 0, lastBar = 0, backwards = 0, unnamed = 0;
    double lastFraction = 0.0;
    planner::PlanStage lastStage = planner::PlanStage::FirstSolve;
    connect(runner, &PlanningRunner::progress, this, [&](const PlanProgress &p) {
        backwards += p.evaluation <= lastEvaluation || p.fraction < lastFraction ||
                     p.stage < lastStage || m_window->progressBar()->value() < lastBar;
        // The status bar names the stage as the summary does, in the user's language.
        unnamed += !m_window->statusText().startsWith(SummaryStrip::stageName(p.stage));
        lastEvaluation = p.evaluation;
        lastFraction = p.fraction;
        lastStage = p.stage;
        lastBar = m_window->progressBar()->value();
    });
    QSignalSpy progress(runner, &PlanningRunner::progress);
    QSignalSpy finished(runner, &PlanningRunner::finished);
    QVERIFY(m_window->plan());
    QVERIFY(finished.wait(kPlanTimeoutMs));
    QVERIFY(progress.count() >= 3);
    QCOMPARE(backwards, 0);
    QCOMPARE(unnamed, 0);
    // The bar moves: it is not a busy indicator stuck full.
    QCOMPARE(m_window->progressBar()->maximum(), MainWindow::kProgressSteps);
    QVERIFY(lastBar > 0);
}

void TestPlanState::firstIterateOfALongPlanIsDrawnOnTheDocumentSpan()
{
    m_window->document()->reset(slowProject());
    const double total = slowProject().policy.totalTime;
    PlanningRunner *runner = m_window->runner();
    QSignalSpy progress(runner, &PlanningRunner::progress);
    QSignalSpy finished(runner, &PlanningRunner::finished);
    QVERIFY(m_window->plan());
    QVERIFY(progress.wait(kPlanTimeoutMs));
    QCOMPARE(finished.count(), 0);
    // The first report already carries an iterate of the first solve, spanning T.
    const auto first = progress.at(0).at(0).value<PlanProgress>();
    QVERIFY(first.stage == planner::PlanStage::FirstSolve);
    QVERIFY(first.iterate);
    QVERIFY(std::abs(first.iterate->totalTime() - total) < 1e-6 * total);
    // ... and the window drew it, on the document's span, saying that it is planning.
    PlanCharts *charts = m_window->charts();
    QVERIFY(charts->hasPlan());
    QVERIFY(std::abs(charts->visibleRange().second - total) < 1e-6 * total);
    QVERIFY(!charts->readout().startsWith(QStringLiteral("No plan yet")));
    QTRY_VERIFY(charts->cylinderSeries(PlanCharts::Position).at(0)->count() > 100);
    m_window->cancelPlan();
    QVERIFY(finished.wait(kPlanTimeoutMs));
}

void TestPlanState::aSearchDuringAPlanDoesNotLeaveItsIterate()
{
    // Seen in the window: T typed, its plan running, "Find the shortest feasible time" pressed.
    // The search replaces the plan run, and when it ended the charts still showed the dropped
    // run's last iterate under "Planning: the curves show the solver's current step."
    m_window->document()->reset(slowProject());
    PlanningRunner *runner = m_window->runner();
    QSignalSpy progress(runner, &PlanningRunner::progress);
    QSignalSpy found(runner, &PlanningRunner::searchFinished);
    QVERIFY(m_window->plan());
    QVERIFY(progress.wait(kPlanTimeoutMs));
    PlanCharts *charts = m_window->charts();
    QVERIFY(charts->showsIterate());
    QVERIFY(m_window->findShortestTime());
    m_window->cancelPlan();
    QVERIFY(found.wait(kPlanTimeoutMs));
    QVERIFY(!charts->showsIterate());
    QVERIFY2(!charts->readout().startsWith(QStringLiteral("Planning")),
             qPrintable(charts->readout()));
}

void TestPlanState::startingAPlanWhileOneRunsShowsTheNewOne()
{
    // The runner: a second start() replaces the first run, whose result is dropped.
    const Project paper = m_window->document()->project();
    QString error;
    const auto fast = toPlanInput(paper, QStringLiteral("paper"), &error);
    QVERIFY2(fast, qPrintable(error));
    const auto slow = toPlanInput(slowProject(), QStringLiteral("long"), &error);
    QVERIFY2(slow, qPrintable(error));
    {
        PlanningRunner runner;
        QSignalSpy finished(&runner, &PlanningRunner::finished);
        runner.start(*slow, 1);
        runner.start(*fast, 2);
        QVERIFY(finished.wait(kPlanTimeoutMs));
        QCOMPARE(finished.count(), 1);
        const auto outcome = finished.at(0).at(0).value<PlanOutcome>();
        QCOMPARE(outcome.generation, quint64(2));
        QCOMPARE(outcome.input->viaPoints.size(), fast->viaPoints.size());
        QVERIFY(outcome.result->status == planner::PlanStatus::Ok);
        QVERIFY(!runner.isRunning());
        // The runner waits for the first run's thread as it goes; its result never arrives.
    }
    // The window: Plan pressed twice; one plan is shown, of the document as it is.
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    QVERIFY(m_window->plan());
    QVERIFY(shown.wait(kPlanTimeoutMs));
    QCOMPARE(shown.count(), 1);
    QVERIFY(!m_window->runner()->isRunning());
    QCOMPARE(m_window->shownPlan()->generation, m_window->document()->generation());
    QVERIFY(m_window->charts()->outOfDateReason().isEmpty());
}

void TestPlanState::anExceptionInTheWorkerIsAnErrorResult()
{
    // Thrown on the worker thread, an exception used to end the program (std::terminate).
    m_window->runner()->setPlanFunction(
        [](const planner::PlanInput &, const planner::ProgressCallback &,
           const std::atomic<bool> *) -> planner::PlanResult { throw std::bad_alloc(); });
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    QVERIFY(shown.wait(kPlanTimeoutMs));
    QVERIFY(!m_window->runner()->isRunning());
    QVERIFY2(m_window->issueText().contains(QStringLiteral("internal error")),
             qPrintable(m_window->issueText()));
    QVERIFY(!m_window->exportMotionAction()->isEnabled());
}

QTEST_MAIN(TestPlanState)
#include "tst_plan_state.moc"
