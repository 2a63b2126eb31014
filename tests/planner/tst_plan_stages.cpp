// The planner's progress and cancel semantics: stages that only advance, a step count and a
// fraction that never go back (also across the shortest-time search's probes), iterates that span
// the fixed T, shortestFeasibleTime() as plan() uses it, and a cancel in any stage that ends
// Cancelled with nothing offered (issue 8, items 8, 9 and 11).
#include "paper_data.h"
#include "planner/plan.h"
#include "random_script.h"

#include <QTest>

#include <atomic>
#include <cmath>
#include <map>

using namespace bs::planner;

namespace {

//! The paper example at T = 3 s: above T_min, yet infeasible (the accelerations need more).
PlanInput infeasiblePaper()
{
    PlanInput in = paper::table3Input();
    in.policy.totalTime = 3.0;
    return in;
}

} // namespace

class TestPlanStages : public QObject
{
    Q_OBJECT
private slots:
    void progressIsMonotoneAcrossStages();
    void iteratesSpanTheFixedTime();
    void shortestFeasibleTimeIsWhatPlanOffers();
    void cancelInEveryStageIsCancelled_data();
    void cancelInEveryStageIsCancelled();
    void cancelDuringTheSearchOffersNothing();
    void searchOnABadInputCarriesItsCode();
};

void TestPlanStages::progressIsMonotoneAcrossStages()
{
    std::map<PlanStage, int> seen;
    int last = 0, backwards = 0, stageBack = 0, fractionBack = 0, searchIterates = 0;
    double lastFraction = 0.0;
    PlanStage lastStage = PlanStage::FirstSolve;
    const PlanResult r = plan(infeasiblePaper(), [&](const Progress &p) {
        ++seen[p.stage];
        backwards += p.evaluation != last + 1;
        stageBack += p.stage < lastStage;
        fractionBack += p.fraction < lastFraction || p.fraction < 0.0 || p.fraction > 1.0;
        searchIterates += p.stage == PlanStage::ShortestTimeSearch && bool(p.iterate);
        last = p.evaluation;
        lastStage = p.stage;
        lastFraction = p.fraction;
    });
    QVERIFY(r.status == PlanStatus::Infeasible);
    // All three stages, in order, and one step per evaluation across the probes.
    QVERIFY(seen[PlanStage::FirstSolve] > 0);
    QVERIFY(seen[PlanStage::Refining] > 0);
    QVERIFY(seen[PlanStage::ShortestTimeSearch] > 0);
    QCOMPARE(backwards, 0);
    QCOMPARE(stageBack, 0);
    QCOMPARE(fractionBack, 0);
    QCOMPARE(last, r.evaluations);
    // The search's probes plan other times: no iterate to draw.
    QCOMPARE(searchIterates, 0);
    // The fraction gets well into the search by its end.
    QCOMPARE_GT(lastFraction, 0.9);
}

void TestPlanStages::iteratesSpanTheFixedTime()
{
    // Beyond windowThreshold, by Newton's method and by the windows, whose block-scaling steps
    // leave sum h != T until they converge (the iterate is scaled onto T). Every fifth evaluation
    // is drawn: Newton's method takes about 60 on this script.
    for (const bool newton : {true, false}) {
        PlanInput in;
        in.viaPoints = testing_support::randomScript(200, 5);
        in.policy.totalTime = 0.6 * 199;
        in.solver.searchMinFeasibleTime = false;
        in.solver.newton = newton;
        int drawn = 0, wrongSpan = 0, firstSolveIterates = 0;
        const PlanResult r = plan(in, [&](const Progress &p) {
            if (!p.iterate || p.evaluation % 5 != 1)
                return;
            const JointSpline s = p.iterate();
            ++drawn;
            firstSolveIterates += p.stage == PlanStage::FirstSolve;
            wrongSpan += std::abs(s.totalTime() - in.policy.totalTime) > 1e-6 * in.policy.totalTime;
        });
        QCOMPARE(r.status, PlanStatus::Ok);
        QCOMPARE(r.windowed, !newton);
        QVERIFY(drawn > 2);
        QVERIFY(firstSolveIterates > 0);
        QCOMPARE(wrongSpan, 0);
    }
}

void TestPlanStages::shortestFeasibleTimeIsWhatPlanOffers()
{
    const PlanResult r = plan(infeasiblePaper());
    QVERIFY(r.status == PlanStatus::Infeasible);
    QVERIFY(std::isfinite(r.minFeasibleTime));
    // The real minimum of the paper example is about 4.9 s, far above T_min (~1.9 s).
    QCOMPARE_GT(r.minFeasibleTime, 4.5);
    QCOMPARE_LT(r.minFeasibleTime, 5.3);
    QCOMPARE_LT(r.tMin, 2.5);
    // The same search, called alone from the same start, finds the same time.
    const ShortestTime alone = shortestFeasibleTime(infeasiblePaper());
    QVERIFY(alone.status == PlanStatus::Ok);
    QCOMPARE(alone.totalTime, r.minFeasibleTime);
    // From T_min (the window's start) it finds a feasible time within 2 % of it.
    PlanInput fromBound = infeasiblePaper();
    fromBound.policy.totalTime = r.tMin;
    const ShortestTime bound = shortestFeasibleTime(fromBound);
    QVERIFY(bound.status == PlanStatus::Ok);
    QVERIFY2(std::abs(bound.totalTime - r.minFeasibleTime) <= 0.02 * r.minFeasibleTime,
             qPrintable(QString::number(bound.totalTime)));
    PlanInput at = infeasiblePaper();
    at.policy.totalTime = bound.totalTime;
    QVERIFY(plan(at).status == PlanStatus::Ok);
}

void TestPlanStages::searchOnABadInputCarriesItsCode()
{
    // The window words a refused search from the code, as it words a refused plan.
    PlanInput bad = infeasiblePaper();
    bad.limits.velocity[2] = -1.0;
    const ShortestTime r = shortestFeasibleTime(bad);
    QVERIFY(r.status == PlanStatus::InputError);
    QCOMPARE(r.inputError.code, InputError::VelocityLimit);
    QCOMPARE(r.inputError.cylinder, 3);
    QCOMPARE(r.message, r.inputError.message);
}

void TestPlanStages::cancelInEveryStageIsCancelled_data()
{
    QTest::addColumn<int>("stage");
    QTest::addRow("first solve") << static_cast<int>(PlanStage::FirstSolve);
    QTest::addRow("refining") << static_cast<int>(PlanStage::Refining);
    QTest::addRow("search") << static_cast<int>(PlanStage::ShortestTimeSearch);
}

void TestPlanStages::cancelInEveryStageIsCancelled()
{
    QFETCH(int, stage);
    std::atomic<bool> cancel{false};
    bool reached = false;
    const PlanResult r = plan(
        infeasiblePaper(),
        [&](const Progress &p) {
            if (static_cast<int>(p.stage) == stage && !reached) {
                reached = true;
                cancel = true;
            }
        },
        &cancel);
    QVERIFY(reached);
    QVERIFY2(r.status == PlanStatus::Cancelled, toString(r.status));
    QVERIFY(std::isnan(r.minFeasibleTime));
}

void TestPlanStages::cancelDuringTheSearchOffersNothing()
{
    // Count the search's evaluations, then cancel at several points of it: growing T and the
    // bisection. A cancelled bisection used to offer the upper end of its bracket.
    int searchEvaluations = 0;
    const PlanResult full = plan(infeasiblePaper(), [&](const Progress &p) {
        searchEvaluations += p.stage == PlanStage::ShortestTimeSearch;
    });
    QVERIFY(std::isfinite(full.minFeasibleTime));
    QVERIFY(searchEvaluations > 20);
    int aloneEvaluations = 0;
    const ShortestTime alone =
        shortestFeasibleTime(infeasiblePaper(), [&](const Progress &) { ++aloneEvaluations; });
    QVERIFY(alone.status == PlanStatus::Ok);
    QVERIFY(aloneEvaluations > 20);
    for (const double share : {0.05, 0.3, 0.6, 0.9, 0.99}) {
        const int at = std::max(1, static_cast<int>(share * searchEvaluations));
        std::atomic<bool> cancel{false};
        int count = 0;
        const PlanResult r = plan(
            infeasiblePaper(),
            [&](const Progress &p) {
                if (p.stage == PlanStage::ShortestTimeSearch && ++count == at)
                    cancel = true;
            },
            &cancel);
        QVERIFY2(r.status == PlanStatus::Cancelled,
                 qPrintable(QStringLiteral("at %1 of %2: %3 (offered %4 s)")
                                .arg(at)
                                .arg(searchEvaluations)
                                .arg(QString::fromUtf8(toString(r.status)))
                                .arg(r.minFeasibleTime)));
        QVERIFY(std::isnan(r.minFeasibleTime));
        // Alone, too.
        const int aloneAt = std::max(1, static_cast<int>(share * aloneEvaluations));
        count = 0;
        cancel = false;
        const ShortestTime s = shortestFeasibleTime(
            infeasiblePaper(),
            [&](const Progress &) {
                if (++count == aloneAt)
                    cancel = true;
            },
            &cancel);
        QVERIFY2(s.status == PlanStatus::Cancelled,
                 qPrintable(QStringLiteral("alone, at %1 of %2: %3 (offered %4 s)")
                                .arg(aloneAt)
                                .arg(aloneEvaluations)
                                .arg(QString::fromUtf8(toString(s.status)))
                                .arg(s.totalTime)));
        QVERIFY(std::isnan(s.totalTime));
    }
}

QTEST_APPLESS_MAIN(TestPlanStages)
#include "tst_plan_stages.moc"
