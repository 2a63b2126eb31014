#include "paper_data.h"
#include "planner/plan.h"
#include "planner/verify.h"
#include "random_script.h"

#include <QTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <tuple>

using namespace bs::planner;

namespace {

//! A random script of `viaPoints` via points under the fixed policy, `secondsPerInterval` each.
PlanInput randomInput(int viaPoints, unsigned seed, double secondsPerInterval)
{
    PlanInput in;
    in.viaPoints = testing_support::randomScript(viaPoints, seed);
    in.policy.totalTime = secondsPerInterval * (viaPoints - 1);
    return in;
}

} // namespace

class TestPlan : public QObject
{
    Q_OBJECT
private slots:
    void paperComparison_data();
    void paperComparison();
    void weightedTradesTimeForJerk();
    void minSpeedCapsEveryInterval();
    void equalPolicyIsTheBaseline();
    void fixedBelowTMinIsAnInputError();
    void infeasibleFixedReportsSmallestFeasibleTime();
    void aLongScriptPlansAtItsShortestFeasibleTime();
    void theShortestTimeIsNoLongerThanTheBisections_data();
    void theShortestTimeIsNoLongerThanTheBisections();
    void inputErrors_data();
    void inputErrors();
    void cancelStopsPromptly();
    void progressIsReported();
    void deterministic();
    void windowedMatchesTheFullOptimum_data();
    void windowedMatchesTheFullOptimum();
    void thousandViaPoints();
    void limitsThatBindAreHeld();
    void keepsTheStrokeBetweenViaPoints();
};

void TestPlan::paperComparison_data()
{
    QTest::addColumn<int>("knots");
    QTest::addRow("midpoint") << static_cast<int>(VirtualKnots::Midpoint);
    QTest::addRow("optimized") << static_cast<int>(VirtualKnots::Optimized);
}

void TestPlan::paperComparison()
{
    QFETCH(int, knots);
    PlanInput in = paper::table3Input();
    in.virtualKnots = static_cast<VirtualKnots>(knots);
    const PlanResult r = plan(in);
    QCOMPARE(r.status, PlanStatus::Ok);
    QCOMPARE_LE(std::abs(r.totalTime - paper::kTotalTime), 1e-12);
    // The baseline is the paper's ordinary spline: within 1 % of its 7.52e5.
    QCOMPARE_LE(std::abs(r.baselineJerk - paper::kReportedJerkOrdinary) /
                    paper::kReportedJerkOrdinary,
                0.01);
    QVERIFY(r.baselineFeasible);
    QCOMPARE_LT(r.jerk, r.baselineJerk);
    // Both are at or below the paper's optimum of 4.89e5 plus a few percent: the paper's own
    // figure comes from an unstated solver and limits (Table 4 is blank). README lists ours.
    QCOMPARE_LT(r.jerk, 1.05 * paper::kReportedJerkOptimal);
    QCOMPARE(r.realIntervals.size(), std::size_t{5});
    QCOMPARE(r.spline.knots().size(), std::size_t{8});
    QVERIFY(r.violations.empty());
    QVERIFY(verify(r.spline, in.viaPoints, in.limits, in.boundary).ok);
    qInfo("%s virtual knots: jerk %.4g (baseline %.4g, ratio %.3f), %d evaluations, %s",
          toString(in.virtualKnots), r.jerk, r.baselineJerk, r.jerk / r.baselineJerk, r.evaluations,
          r.algorithm.c_str());
}

void TestPlan::weightedTradesTimeForJerk()
{
    PlanInput in = paper::table3Input();
    in.policy.kind = PolicyKind::Weighted;
    in.policy.timeWeight = 1.0;
    in.policy.jerkWeight = 1e-5;
    const PlanResult smooth = plan(in);
    QCOMPARE(smooth.status, PlanStatus::Ok);
    in.policy.jerkWeight = 1e-7; // time is dearer: faster, jerkier
    const PlanResult fast = plan(in);
    QCOMPARE(fast.status, PlanStatus::Ok);
    QCOMPARE_LT(fast.totalTime, smooth.totalTime);
    QCOMPARE_GT(fast.jerk, smooth.jerk);
    QCOMPARE_GE(fast.totalTime, fast.tMin);
}

void TestPlan::minSpeedCapsEveryInterval()
{
    PlanInput in = paper::table3Input();
    in.policy.kind = PolicyKind::MinSpeed;
    in.limits.minSpeed = uniform(25.0);
    const PlanResult r = plan(in);
    QCOMPARE(r.status, PlanStatus::Ok);
    for (std::size_t k = 0; k < r.realIntervals.size(); ++k) {
        double fastest = 0.0;
        for (int j = 0; j < kCylinders; ++j)
            fastest = std::max(fastest, std::abs(in.viaPoints[k + 1][j] - in.viaPoints[k][j]) /
                                            r.realIntervals[k]);
        // eq. (21) as implemented: the fastest cylinder's mean speed in the interval >= LC.
        QCOMPARE_GE(fastest, 25.0 * (1.0 - 1e-6));
    }
}

void TestPlan::equalPolicyIsTheBaseline()
{
    PlanInput in = paper::table3Input();
    in.policy.kind = PolicyKind::Equal;
    const PlanResult r = plan(in);
    QCOMPARE(r.status, PlanStatus::Ok);
    QCOMPARE(r.jerk, r.baselineJerk);
    for (double h : r.realIntervals)
        QCOMPARE_LE(std::abs(h - 1.6), 1e-12);
}

void TestPlan::fixedBelowTMinIsAnInputError()
{
    PlanInput in = paper::table3Input();
    int cylinder = -1;
    const double tMin = minimumTotalTime(in.viaPoints, in.limits, &cylinder);
    // eq. (23) by hand: cylinder 6 travels 585-657 ... = 72+16+74+14+175? -> take the max.
    double best = 0.0;
    for (int j = 0; j < kCylinders; ++j) {
        double travel = 0.0;
        for (std::size_t i = 0; i + 1 < in.viaPoints.size(); ++i)
            travel += std::abs(in.viaPoints[i + 1][j] - in.viaPoints[i][j]);
        best = std::max(best, travel / 100.0);
    }
    QCOMPARE(tMin, best);
    in.policy.totalTime = 0.9 * tMin;
    const PlanResult r = plan(in);
    QCOMPARE(r.status, PlanStatus::InputError);
    QVERIFY2(r.message.find("T_min") != std::string::npos, r.message.c_str());
    QVERIFY2(r.message.find("cylinder " + std::to_string(cylinder + 1)) != std::string::npos,
             r.message.c_str());
}

void TestPlan::infeasibleFixedReportsSmallestFeasibleTime()
{
    PlanInput in = paper::table3Input();
    in.limits.acceleration = uniform(20.0);
    const PlanResult r = plan(in);
    QCOMPARE(r.status, PlanStatus::Infeasible);
    // Even the infeasible plan keeps the policy's total time (eq. (22)).
    QCOMPARE_LE(std::abs(r.totalTime - in.policy.totalTime), 1e-9);
    QVERIFY(!r.violations.empty());
    QCOMPARE(r.violations.front().quantity, Quantity::Acceleration);
    QVERIFY2(r.message.find("acceleration") != std::string::npos, r.message.c_str());
    QVERIFY(std::isfinite(r.minFeasibleTime));
    QCOMPARE_GT(r.minFeasibleTime, in.policy.totalTime);
    // ... and at that time the planner does find a plan.
    in.policy.totalTime = r.minFeasibleTime;
    const PlanResult again = plan(in);
    QCOMPARE(again.status, PlanStatus::Ok);
    QVERIFY(verify(again.spline, in.viaPoints, in.limits, in.boundary).ok);
}

void TestPlan::aLongScriptPlansAtItsShortestFeasibleTime()
{
    // The search of a long script (the barrier of planner/src/time_scaling.cpp; Newton's probes
    // where time scaling does not apply): the time it reports must plan, as the window's Fix and
    // --find-shortest-time then ask it to.
    PlanInput in = randomInput(100, 42, 0.35);
    const PlanResult r = plan(in);
    QCOMPARE(r.status, PlanStatus::Infeasible);
    QVERIFY(std::isfinite(r.minFeasibleTime));
    QCOMPARE_GT(r.minFeasibleTime, in.policy.totalTime);
    in.policy.totalTime = r.minFeasibleTime;
    const PlanResult again = plan(in);
    QCOMPARE(again.status, PlanStatus::Ok);
    QVERIFY(verify(again.spline, in.viaPoints, in.limits, in.boundary).ok);
    qInfo("shortest feasible time %.4f s, planned by %s", r.minFeasibleTime,
          again.algorithm.c_str());
}

void TestPlan::theShortestTimeIsNoLongerThanTheBisections_data()
{
    QTest::addColumn<int>("viaPoints");
    QTest::addColumn<bool>("holds");
    QTest::addRow("paper") << 6 << false;
    QTest::addRow("30 via points") << 30 << false;
    QTest::addRow("120 via points") << 120 << false;
    QTest::addRow("120 via points with holds") << 120 << true;
}

void TestPlan::theShortestTimeIsNoLongerThanTheBisections()
{
    // Where time scaling applies, the search solves min T subject to the limits by a barrier
    // (planner/src/time_scaling.cpp); the bisection of probes, with SLSQP and the windows
    // (solver.newton off), is the independent method. The barrier's time is never longer,
    // to the bisection's resolution, and it plans, as does every time after it.
    QFETCH(int, viaPoints);
    QFETCH(bool, holds);
    PlanInput in = viaPoints == 6 ? paper::table3Input() : randomInput(viaPoints, 11, 0.35);
    if (holds) {
        in.timing.assign(in.viaPoints.size(), ViaPointTiming{});
        for (std::size_t v = 20; v + 1 < in.viaPoints.size(); v += 20)
            in.timing[v].hold = 1.5;
    }
    in.policy.totalTime = minimumTotalTime(in.viaPoints, in.limits) + totalHold(in.timing);
    const ShortestTime direct = shortestFeasibleTime(in);
    PlanInput probed = in;
    probed.solver.newton = false;
    const ShortestTime bisected = shortestFeasibleTime(probed);
    QCOMPARE(direct.status, PlanStatus::Ok);
    QCOMPARE(bisected.status, PlanStatus::Ok);
    qInfo("barrier %.6f s (%d evaluations), bisection %.6f s (%d evaluations): %+.2e",
          direct.totalTime, direct.evaluations, bisected.totalTime, bisected.evaluations,
          direct.totalTime / bisected.totalTime - 1.0);
    QCOMPARE_LE(direct.totalTime, bisected.totalTime * (1.0 + kShortestTimeTolerance));
    for (const double later : {1.0, 1.02}) {
        PlanInput at = in;
        at.policy.totalTime = direct.totalTime * later;
        at.solver.searchMinFeasibleTime = false;
        const PlanResult r = plan(at);
        QVERIFY2(r.status == PlanStatus::Ok, r.message.c_str());
        QVERIFY(verify(r.spline, at).ok);
    }
}

void TestPlan::inputErrors_data()
{
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("expected");
    QTest::addRow("one via point") << 0 << "at least two via points";
    QTest::addRow("outside stroke") << 1 << "via point 3, cylinder 2: length 820.0 mm";
    QTest::addRow("stroke min >= max") << 2 << "stroke";
    QTest::addRow("zero velocity limit") << 3 << "velocity limit of cylinder 4";
    QTest::addRow("negative acceleration limit") << 4 << "acceleration limit of cylinder 1";
    QTest::addRow("T <= 0") << 5 << "total time must be a positive";
    QTest::addRow("both weights zero") << 6 << "both zero";
    QTest::addRow("dwell under min_speed") << 7 << "via points 2 and 3 are the same";
    QTest::addRow("NaN length") << 8 << "via point 2";
    QTest::addRow("start velocity beyond limit") << 9 << "start velocity of cylinder 1";
    QTest::addRow("infinite T") << 10 << "total time";
}

void TestPlan::inputErrors()
{
    QFETCH(int, which);
    QFETCH(QString, expected);
    PlanInput in = paper::table3Input();
    switch (which) {
    case 0:
        in.viaPoints.resize(1);
        break;
    case 1:
        in.viaPoints[2][1] = 820.0;
        break;
    case 2:
        in.limits.strokeMin = 800.0;
        break;
    case 3:
        in.limits.velocity[3] = 0.0;
        break;
    case 4:
        in.limits.acceleration[0] = -1.0;
        break;
    case 5:
        in.policy.totalTime = 0.0;
        break;
    case 6:
        in.policy.kind = PolicyKind::Weighted;
        in.policy.timeWeight = 0.0;
        in.policy.jerkWeight = 0.0;
        break;
    case 7:
        in.policy.kind = PolicyKind::MinSpeed;
        in.viaPoints[2] = in.viaPoints[1];
        break;
    case 8:
        in.viaPoints[1][4] = std::nan("");
        break;
    case 9:
        in.boundary.startVelocity[0] = 150.0;
        break;
    case 10:
        in.policy.totalTime = INFINITY;
        break;
    }
    const PlanResult r = plan(in);
    QCOMPARE(r.status, PlanStatus::InputError);
    QVERIFY2(r.message.find(expected.toStdString()) != std::string::npos, r.message.c_str());
    QVERIFY(r.spline.empty());
}

void TestPlan::cancelStopsPromptly()
{
    PlanInput in;
    in.viaPoints = testing_support::randomScript(300, 3);
    in.policy.totalTime = 0.6 * 299;
    std::atomic<bool> cancel{false};
    int calls = 0, callsAfterCancel = 0;
    const PlanResult r = plan(
        in,
        [&](const Progress &) {
            if (cancel)
                ++callsAfterCancel;
            if (++calls == 20)
                cancel = true;
        },
        &cancel);
    QCOMPARE(r.status, PlanStatus::Cancelled);
    // The flag is read at every evaluation: at most one more evaluation per running stage.
    QCOMPARE_LE(callsAfterCancel, 2);
}

void TestPlan::progressIsReported()
{
    PlanInput in = paper::table3Input();
    int calls = 0;
    bool iterateOk = true;
    const PlanResult r = plan(in, [&](const Progress &p) {
        ++calls;
        iterateOk = iterateOk && p.evaluation == calls && std::isfinite(p.objective) &&
                    p.worstViolation >= 0.0;
        if (calls == 3)
            iterateOk = iterateOk && p.iterate().pieceCount() == 7;
    });
    QCOMPARE(r.status, PlanStatus::Ok);
    QCOMPARE(calls, r.evaluations);
    QVERIFY(calls > 3);
    QVERIFY(iterateOk);
}

void TestPlan::deterministic()
{
    PlanInput in;
    in.viaPoints = testing_support::randomScript(40, 11);
    in.policy.totalTime = 0.6 * 39;
    const PlanResult a = plan(in), b = plan(in);
    QCOMPARE(a.status, b.status);
    QCOMPARE(a.jerk, b.jerk);
    QCOMPARE(a.realIntervals, b.realIntervals);
    QCOMPARE(a.evaluations, b.evaluations);
}

void TestPlan::windowedMatchesTheFullOptimum_data()
{
    QTest::addColumn<int>("viaPoints");
    QTest::addColumn<int>("policy");
    QTest::addColumn<int>("knots");
    QTest::addColumn<int>("windowSize");
    QTest::addColumn<bool>("pinned");
    QTest::addColumn<bool>("newton");
    QTest::addColumn<double>("secondsPerInterval");
    const int fixed = int(PolicyKind::Fixed), weighted = int(PolicyKind::Weighted);
    const int midpoint = int(VirtualKnots::Midpoint), optimized = int(VirtualKnots::Optimized);
    for (const bool newton : {false, true}) {
        const char *method = newton ? "Newton" : "windows";
        QTest::addRow("%s: 100 fixed midpoint", method)
            << 100 << fixed << midpoint << 24 << false << newton << 0.6;
        QTest::addRow("%s: 100 fixed optimized", method)
            << 100 << fixed << optimized << 24 << false << newton << 0.6;
        QTest::addRow("%s: 100 weighted midpoint", method)
            << 100 << weighted << midpoint << 24 << false << newton << 0.6;
        QTest::addRow("%s: 100 weighted optimized", method)
            << 100 << weighted << optimized << 24 << false << newton << 0.6;
        QTest::addRow("%s: 200 fixed midpoint", method)
            << 200 << fixed << midpoint << 24 << false << newton << 0.6;
        QTest::addRow("%s: 200 weighted midpoint", method)
            << 200 << weighted << midpoint << 24 << false << newton << 0.6;
        QTest::addRow("%s: 300 fixed midpoint, pins and holds", method)
            << 300 << fixed << midpoint << 24 << true << newton << 0.6;
    }
    QTest::addRow("windows: 100 min_speed midpoint")
        << 100 << int(PolicyKind::MinSpeed) << midpoint << 24 << false << false << 0.6;
    // Windows of 4 make 75 blocks of 4, more than one coarse step takes (64): the coarse step
    // goes in windows, below a level of blocks of 16, as it does past 1536 via points with the
    // default windows of 24. Pins every 10 via points end stretches inside the coarse windows.
    QTest::addRow("windows: 300 fixed midpoint, windows of 4")
        << 300 << fixed << midpoint << 4 << false << false << 0.6;
    QTest::addRow("windows: 300 fixed midpoint, windows of 4, pins and holds")
        << 300 << fixed << midpoint << 4 << true << false << 0.6;
    // At 0.5 s per interval the optimum without limits breaks them: Newton's method holds
    // them by its augmented Lagrangian. The windows stop short of the full optimum there:
    // 3.3e-5 above it for this script, the known gap of the fallback (docs/planner.md), which
    // their row's bound (1e-4) allows for.
    QTest::addRow("Newton: 300 fixed midpoint at 0.5 s, limits binding")
        << 300 << fixed << midpoint << 24 << false << true << 0.5;
    QTest::addRow("windows: 300 fixed midpoint at 0.5 s, limits binding")
        << 300 << fixed << midpoint << 24 << false << false << 0.5;
}

// The windowed solve and Newton's method against a second method, SLSQP on the whole problem at
// once (which takes about a second at 200 via points and grows as n^3): both reach the same
// optimum to 1e-6 of the objective. (Full SLSQP stops at its own tolerance, so they are often a
// little below it.) These scripts keep their limits at the optimum, where Newton's method
// applies; limitsReachedGoToTheWindows covers the others.
void TestPlan::windowedMatchesTheFullOptimum()
{
    QFETCH(int, viaPoints);
    QFETCH(int, policy);
    QFETCH(int, knots);
    QFETCH(int, windowSize);
    QFETCH(bool, pinned);
    QFETCH(bool, newton);
    QFETCH(double, secondsPerInterval);
    const int fixedPolicy = int(PolicyKind::Fixed);
    PlanInput in;
    in.viaPoints = testing_support::randomScript(viaPoints, 2026);
    in.policy.kind = static_cast<PolicyKind>(policy);
    in.policy.totalTime = secondsPerInterval * (viaPoints - 1);
    in.virtualKnots = static_cast<VirtualKnots>(knots);
    if (pinned) {
        // A hold of 1 s every 30 via points (each move its own spline, its ends fixed knots),
        // and pins every 10 where the equal-interval spline of 1.5 T with those holds arrives,
        // so that a plan meets them.
        in.timing.assign(in.viaPoints.size(), ViaPointTiming{});
        for (std::size_t v = 30; v + 1 < in.viaPoints.size(); v += 30)
            in.timing[v].hold = 1.0;
        in.policy.totalTime += totalHold(in.timing);
        PlanInput equal = in;
        equal.policy.kind = PolicyKind::Equal;
        equal.policy.totalTime *= 1.5;
        const PlanResult e = plan(equal);
        QCOMPARE(e.status, PlanStatus::Ok);
        for (std::size_t v = 10; v + 1 < in.viaPoints.size(); v += 10)
            if (!in.timing[v].held())
                in.timing[v].arrival = e.arrivalTimes[v];
        in.policy.totalTime = equal.policy.totalTime;
    }
    // The full problem, once per input (rows that differ only in the method share it).
    static std::map<std::tuple<int, int, int, bool, double>, PlanResult> fullPlans;
    const auto key = std::make_tuple(viaPoints, policy, knots, pinned, secondsPerInterval);
    if (!fullPlans.count(key)) {
        in.solver.windowThreshold = 1000;
        fullPlans[key] = plan(in);
    }
    const PlanResult &full = fullPlans[key];
    in.solver.windowThreshold = 10; // forced into windows, or Newton's method
    in.solver.windowSize = windowSize;
    in.solver.newton = newton;
    const PlanResult windowed = plan(in);
    QCOMPARE(full.status, PlanStatus::Ok);
    QCOMPARE(windowed.status, PlanStatus::Ok);
    QVERIFY(!full.windowed);
    QCOMPARE(windowed.windowed, !newton);
    QCOMPARE(windowed.algorithm,
             std::string(newton ? "Newton (banded Hessian)" : "SLSQP (windowed)"));
    QVERIFY(verify(windowed.spline, in.viaPoints, in.limits, in.boundary).ok);
    if (policy == fixedPolicy)
        QCOMPARE_LE(std::abs(windowed.totalTime - in.policy.totalTime), 1e-9 * in.policy.totalTime);
    for (std::size_t v = 0; v < in.timing.size(); ++v)
        if (in.timing[v].pinned())
            QCOMPARE_LE(std::abs(windowed.arrivalTimes[v] - in.timing[v].arrival), 1e-6);
    const double fullObjective =
        policy == int(PolicyKind::Weighted)
            ? in.policy.timeWeight * full.totalTime + in.policy.jerkWeight * full.jerk
            : full.jerk;
    const double windowedObjective =
        policy == int(PolicyKind::Weighted)
            ? in.policy.timeWeight * windowed.totalTime + in.policy.jerkWeight * windowed.jerk
            : windowed.jerk;
    const double gap = windowedObjective / fullObjective - 1.0;
    qInfo("full %.10g (%d evaluations), windowed %.10g (%d evaluations): %+.2e", fullObjective,
          full.evaluations, windowedObjective, windowed.evaluations, gap);
    QCOMPARE_LE(gap, newton || secondsPerInterval > 0.5 ? 1e-6 : 1e-4);
}

void TestPlan::thousandViaPoints()
{
    const PlanInput in = randomInput(1000, 1000, 0.6);
    const PlanResult r = plan(in);
    QCOMPARE(r.status, PlanStatus::Ok);
    QCOMPARE(r.algorithm, std::string("Newton (banded Hessian)"));
    QCOMPARE_LT(r.jerk, r.baselineJerk);
    QVERIFY(verify(r.spline, in.viaPoints, in.limits, in.boundary).ok);
}

void TestPlan::limitsThatBindAreHeld()
{
    // At 0.5 s per interval the optimum without limits breaks some: Newton's method holds them
    // (its augmented Lagrangian), and its plan keeps every limit with a cylinder at one.
    const PlanInput in = randomInput(300, 42, 0.5);
    const PlanResult r = plan(in);
    QCOMPARE(r.status, PlanStatus::Ok);
    QCOMPARE(r.algorithm, std::string("Newton (banded Hessian)"));
    const Verification v = verify(r.spline, in.viaPoints, in.limits, in.boundary);
    QVERIFY(v.ok);
    double reach = 0.0;
    for (int j = 0; j < kCylinders; ++j)
        reach = std::max({reach, v.maxVelocity[j] / in.limits.velocity[j],
                          v.maxAcceleration[j] / in.limits.acceleration[j]});
    QCOMPARE_GT(reach, 0.999);
    QCOMPARE_LT(reach, 1.0);
}

void TestPlan::keepsTheStrokeBetweenViaPoints()
{
    // Cylinder 1 climbs to 799 mm and turns back: every via point is within the 500-800 mm
    // stroke, but the equal-interval spline overshoots to about 813 mm between them.
    PlanInput in;
    const double path[] = {700, 760, 799, 790, 700};
    for (double l : path) {
        CylinderValues row = uniform(650.0);
        row[0] = l;
        in.viaPoints.push_back(row);
    }
    in.policy.totalTime = 6.0;
    const PlanResult r = plan(in);
    QVERIFY(!r.baselineFeasible);
    const auto base = verify(r.baseline, in.viaPoints, in.limits, in.boundary);
    QVERIFY(std::any_of(base.violations.begin(), base.violations.end(),
                        [](const Violation &v) { return v.quantity == Quantity::Position; }));
    QCOMPARE_GT(base.maxPosition[0], 810.0);
    QCOMPARE(r.status, PlanStatus::Ok);
    const auto v = verify(r.spline, in.viaPoints, in.limits, in.boundary);
    QVERIFY(v.ok);
    QCOMPARE_LE(v.maxPosition[0], in.limits.strokeMax);
}

QTEST_APPLESS_MAIN(TestPlan)
#include "tst_plan.moc"
