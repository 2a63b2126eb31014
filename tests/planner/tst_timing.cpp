// Pins, holds and interval bounds (issue 9): the planner keeps them exactly, on the paper's
// example and on random scripts, and the shortest feasible time agrees with a bisection over
// plan() done here. The checks sample the finished spline and compare with the input; they do
// not use the planner's own verification.
#include "paper_data.h"
#include "random_script.h"

#include "planner/layout.h"
#include "planner/plan.h"
#include "planner/verify.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace bs::planner;

namespace {

// QCOMPARE would find planner::toString(PlanStatus) by ADL and free its static string.
#define QCOMPARE_STATUS(actual, expected)                                                          \
    QVERIFY2((actual) == (expected), qPrintable(QStringLiteral("status %1, expected %2")           \
                                                    .arg(QLatin1String(toString(actual)),          \
                                                         QLatin1String(toString(expected)))))

PlanInput paperFixed(double total)
{
    PlanInput in = paper::table3Input();
    in.policy.totalTime = total;
    in.timing.assign(in.viaPoints.size(), ViaPointTiming{});
    return in;
}

//! Largest |v| and |a| relative to the limits over samples every `step` seconds (and the knots).
double worstUse(const JointSpline &spline, const Limits &limits, double step = 1e-3)
{
    double worst = 0.0;
    std::vector<double> times = spline.knots();
    for (double t = 0.0; t < spline.totalTime(); t += step)
        times.push_back(t);
    for (double t : times) {
        const auto s = spline.evaluate(t);
        for (int j = 0; j < kCylinders; ++j) {
            worst = std::max(worst, std::abs(s.velocity[j]) / limits.velocity[j]);
            worst = std::max(worst, std::abs(s.acceleration[j]) / limits.acceleration[j]);
        }
    }
    return worst;
}

//! Checks everything a pin, a hold and a bound promise, from samples of the spline alone.
void checkTiming(const PlanInput &in, const PlanResult &r)
{
    if (r.status != PlanStatus::Ok)
        qWarning("%s", r.message.c_str());
    QCOMPARE_STATUS(r.status, PlanStatus::Ok);
    QCOMPARE(r.arrivalTimes.size(), in.viaPoints.size());
    const JointSpline &s = r.spline;
    for (std::size_t v = 0; v < in.viaPoints.size(); ++v) {
        // The via point is where the platform is at its arrival time.
        const auto at = s.evaluate(r.arrivalTimes[v]);
        for (int j = 0; j < kCylinders; ++j)
            QVERIFY2(std::abs(at.position[j] - in.viaPoints[v][j]) < 1e-6,
                     qPrintable(QStringLiteral("via point %1 missed").arg(v + 1)));
        const ViaPointTiming &t = in.timing[v];
        if (t.pinned())
            QVERIFY2(std::abs(r.arrivalTimes[v] - t.arrival) <= 1e-9,
                     qPrintable(QStringLiteral("via point %1 arrives at %2 s, pinned at %3 s")
                                    .arg(v + 1)
                                    .arg(r.arrivalTimes[v], 0, 'g', 15)
                                    .arg(t.arrival)));
        if (v + 1 < in.viaPoints.size()) {
            const double interval = r.arrivalTimes[v + 1] - r.arrivalTimes[v] - t.hold;
            QVERIFY(interval >= t.minInterval - 1e-9);
            QVERIFY(interval <= t.maxInterval + 1e-9);
        }
    }
    // Every hold: still over its whole span at 1 kHz, and it starts at the arrival.
    double holds = 0.0;
    for (std::size_t v = 0; v < in.viaPoints.size(); ++v) {
        const double d = in.timing[v].hold;
        if (!(d > 0.0))
            continue;
        holds += d;
        const double start = r.arrivalTimes[v];
        bool listed = false;
        for (const Hold &h : r.holds)
            listed =
                listed || (h.viaPoint == static_cast<int>(v) && std::abs(h.start - start) < 1e-12 &&
                           std::abs(h.end - start - d) < 1e-9);
        QVERIFY2(listed, qPrintable(QStringLiteral("hold at via point %1 not listed").arg(v + 1)));
        for (double t = start; t <= start + d; t += std::min(1e-3, d / 50.0)) {
            const auto x = s.evaluate(t);
            for (int j = 0; j < kCylinders; ++j) {
                QVERIFY(std::abs(x.position[j] - in.viaPoints[v][j]) <= 1e-6);
                QVERIFY(std::abs(x.velocity[j]) <= 1e-9);
                QVERIFY(std::abs(x.acceleration[j]) <= 1e-9);
            }
        }
        // It leaves from rest: just after the hold the velocity is still tiny (C1 at zero).
        const double after = start + d + 1e-4;
        if (after < s.totalTime()) {
            const auto x = s.evaluate(after);
            for (int j = 0; j < kCylinders; ++j)
                QVERIFY(std::abs(x.velocity[j]) < 1e-4 * in.limits.acceleration[j]);
        }
    }
    QCOMPARE(static_cast<int>(r.holds.size()),
             static_cast<int>(std::count_if(in.timing.begin(), in.timing.end(),
                                            [](const ViaPointTiming &t) { return t.held(); })));
    // Fixed: T is the sum of the intervals and the holds.
    double sum = holds;
    for (double h : r.realIntervals)
        sum += h;
    QVERIFY(std::abs(sum - s.totalTime()) < 1e-9);
    if (in.policy.kind == PolicyKind::Fixed)
        QVERIFY(std::abs(s.totalTime() - in.policy.totalTime) < 1e-9);
    // Within the limits (1e-9 relative: the rounding of the samples).
    QVERIFY2(worstUse(s, in.limits) <= 1.0 + 1e-9,
             qPrintable(QStringLiteral("limit use %1").arg(worstUse(s, in.limits), 0, 'g', 12)));
}

} // namespace

class TestTiming : public QObject
{
    Q_OBJECT

private slots:
    void layoutOfHoldsSplitsTheMotionIntoMoves()
    {
        std::vector<ViaPointTiming> timing(5);
        timing[2].hold = 1.5;
        const KnotLayout layout(5, timing);
        // Two moves of two intervals each (5 knots, 4 pieces each) and one hold piece.
        QCOMPARE(layout.moves().size(), std::size_t{2});
        QCOMPARE(layout.pieceCount(), std::size_t{4 + 1 + 4});
        QVERIFY(layout.isHold(4));
        QCOMPARE(layout.virtuals().size(), std::size_t{4});
        const auto h = layout.knotIntervals({1.0, 2.0, 3.0, 4.0});
        QCOMPARE(h, (std::vector<double>{0.5, 0.5, 1.0, 1.0, 1.5, 1.5, 1.5, 2.0, 2.0}));
        QCOMPARE(layout.realIntervals(h), (std::vector<double>{1.0, 2.0, 3.0, 4.0}));
        QCOMPARE(layout.arrivalKnot(2), std::size_t{4});
        QCOMPARE(layout.arrivalKnot(3), std::size_t{7});
    }

    void untimedPlansAreUnchanged()
    {
        // An all-free timing plans exactly what no timing plans.
        PlanInput a = paper::table3Input();
        PlanInput b = paperFixed(8.0);
        const auto ra = plan(a), rb = plan(b);
        QCOMPARE_STATUS(ra.status, PlanStatus::Ok);
        QCOMPARE_STATUS(rb.status, PlanStatus::Ok);
        QCOMPARE(ra.realIntervals.size(), rb.realIntervals.size());
        for (std::size_t k = 0; k < ra.realIntervals.size(); ++k)
            QVERIFY(std::abs(ra.realIntervals[k] - rb.realIntervals[k]) < 1e-9);
        QCOMPARE(rb.arrivalTimes.size(), std::size_t{6});
        QVERIFY(rb.holds.empty());
    }

    void pinIsMetExactlyOnThePaperExample()
    {
        PlanInput in = paperFixed(8.0);
        in.timing[2].arrival = 4.0; // via point 3 at 4 s
        const auto r = plan(in);
        checkTiming(in, r);
        // The optimiser still chooses the intervals on both sides of the pin.
        const auto free = plan(paperFixed(8.0));
        QVERIFY(std::abs(free.arrivalTimes[2] - 4.0) > 1e-3);
        QVERIFY(r.jerk >= free.jerk * (1.0 - 1e-9));
    }

    void holdIsATrueStop_data()
    {
        QTest::addColumn<int>("policy");
        QTest::newRow("fixed") << int(PolicyKind::Fixed);
        QTest::newRow("weighted") << int(PolicyKind::Weighted);
        QTest::newRow("min_speed") << int(PolicyKind::MinSpeed);
        QTest::newRow("equal") << int(PolicyKind::Equal);
    }
    void holdIsATrueStop()
    {
        QFETCH(int, policy);
        PlanInput in = paperFixed(10.5);
        in.policy.kind = static_cast<PolicyKind>(policy);
        in.timing[3].hold = 2.5; // via point 4
        in.limits.minSpeed = uniform(5.0);
        const auto r = plan(in);
        checkTiming(in, r);
        QCOMPARE(r.holds.size(), std::size_t{1});
        QCOMPARE(r.holds.front().viaPoint, 3);
    }

    void holdsAtTheEndsAndPinsTogether()
    {
        PlanInput in = paperFixed(14.0);
        in.timing[0].hold = 1.0;
        in.timing[5].hold = 2.0;
        in.timing[2].hold = 0.5;
        in.timing[2].arrival = 4.0;
        in.timing[4].arrival = 9.0;
        in.timing[3].minInterval = 1.5;
        in.timing[1].maxInterval = 2.0;
        const auto r = plan(in);
        checkTiming(in, r);
        QCOMPARE(r.holds.size(), std::size_t{3});
        QVERIFY(std::abs(r.holds.front().start) < 1e-12);
        QVERIFY(std::abs(r.holds.back().end - 14.0) < 1e-9);
    }

    void weightedAndMinSpeedKeepPins()
    {
        for (PolicyKind kind : {PolicyKind::Weighted, PolicyKind::MinSpeed}) {
            PlanInput in = paperFixed(8.0);
            in.policy.kind = kind;
            in.limits.minSpeed = uniform(5.0);
            in.timing[2].arrival = 5.0;
            in.timing[4].hold = 1.0;
            const auto r = plan(in);
            checkTiming(in, r);
        }
    }

    void optimizedVirtualKnotsKeepTheTiming()
    {
        PlanInput in = paperFixed(12.0);
        in.virtualKnots = VirtualKnots::Optimized;
        in.timing[2].arrival = 4.5;
        in.timing[3].hold = 1.0;
        in.timing[4].minInterval = 1.8;
        const auto r = plan(in);
        checkTiming(in, r);
    }

    void randomScriptsKeepPinsAndHolds_data()
    {
        QTest::addColumn<int>("seed");
        QTest::addColumn<int>("viaPoints");
        for (int seed = 1; seed <= 12; ++seed)
            QTest::addRow("seed %d", seed) << seed << (seed % 3 == 0 ? 90 : 8 + seed);
    }
    void randomScriptsKeepPinsAndHolds()
    {
        QFETCH(int, seed);
        QFETCH(int, viaPoints);
        std::mt19937 rng(static_cast<unsigned>(seed));
        PlanInput in;
        in.viaPoints = testing_support::randomScript(viaPoints, static_cast<unsigned>(seed));
        in.timing.assign(in.viaPoints.size(), ViaPointTiming{});
        std::uniform_int_distribution<int> pick(1, viaPoints - 2);
        for (int i = 0; i < 2; ++i)
            in.timing[pick(rng)].hold = 0.5 + 0.25 * i;
        // Pins where the ordinary spline (equal intervals) with these holds arrives, at a total
        // time it keeps the limits in: a plan meeting them exists, and it is not the optimum.
        in.policy.kind = PolicyKind::Equal;
        in.policy.totalTime = totalHold(in.timing) + minimumTotalTime(in.viaPoints, in.limits);
        PlanResult equal;
        for (int i = 0; i < 20 && equal.status != PlanStatus::Ok; ++i) {
            in.policy.totalTime *= 1.3;
            equal = plan(in);
        }
        QCOMPARE_STATUS(equal.status, PlanStatus::Ok);
        for (int i = 0; i < 3; ++i) {
            const int v = pick(rng);
            in.timing[v].arrival = equal.arrivalTimes[v];
        }
        in.policy.kind = PolicyKind::Fixed;
        const auto r = plan(in);
        checkTiming(in, r);
        QVERIFY(r.jerk <= equal.jerk * (1.0 + 1e-9));
        // The same under weighted, where only the pins and holds are given.
        in.policy.kind = PolicyKind::Weighted;
        checkTiming(in, plan(in));
    }

    void everyViaPointPinnedLeavesNothingToChoose()
    {
        // 120 via points (the windowed solve), each pinned where the ordinary spline arrives:
        // the plan is that spline, whatever the policy.
        PlanInput in;
        in.viaPoints = testing_support::randomScript(120, 7);
        in.policy.kind = PolicyKind::Equal;
        in.policy.totalTime = minimumTotalTime(in.viaPoints, in.limits);
        PlanResult equal;
        for (int i = 0; i < 20 && equal.status != PlanStatus::Ok; ++i) {
            in.policy.totalTime *= 1.3;
            equal = plan(in);
        }
        QCOMPARE_STATUS(equal.status, PlanStatus::Ok);
        in.timing.assign(in.viaPoints.size(), ViaPointTiming{});
        for (std::size_t v = 1; v < in.viaPoints.size(); ++v)
            in.timing[v].arrival = equal.arrivalTimes[v];
        for (PolicyKind kind : {PolicyKind::Fixed, PolicyKind::Weighted}) {
            in.policy.kind = kind;
            const PlanResult r = plan(in);
            checkTiming(in, r);
            QVERIFY(std::abs(r.jerk - equal.jerk) <= 1e-6 * equal.jerk);
        }
    }

    void limitUseBelowAMarginOfTheLimits()
    {
        // The model plans against limits * p / 100; the planner keeps whatever it is given.
        PlanInput in = paperFixed(8.0);
        const Limits truth = in.limits;
        for (int j = 0; j < kCylinders; ++j) {
            in.limits.velocity[j] *= 0.9;
            in.limits.acceleration[j] *= 0.9;
        }
        in.timing[3].hold = 1.0;
        in.policy.totalTime = 9.5;
        const auto r = plan(in);
        QCOMPARE_STATUS(r.status, PlanStatus::Ok);
        QVERIFY(worstUse(r.spline, truth) <= 0.9 * (1.0 + 1e-9));
    }

    void inconsistentTimingIsAnInputError_data()
    {
        QTest::addColumn<int>("code");
        QTest::addColumn<int>("viaPoint");
        QTest::addColumn<int>("setup");
        QTest::newRow("pins out of order") << int(InputError::PinOrder) << 4 << 0;
        QTest::newRow("pin before the velocity bound")
            << int(InputError::PinBeforeVelocityBound) << 2 << 1;
        QTest::newRow("holds longer than T") << int(InputError::HoldsExceedTotalTime) << 0 << 2;
        QTest::newRow("pin after T") << int(InputError::PinAfterTotalTime) << 3 << 3;
        QTest::newRow("hold while moving") << int(InputError::HoldWhileMoving) << 1 << 4;
        QTest::newRow("pin on equal") << int(InputError::PinOnEqual) << 3 << 5;
        QTest::newRow("bounds crossed") << int(InputError::IntervalBoundsOrder) << 2 << 6;
        QTest::newRow("bounds and pins") << int(InputError::PinsAndIntervalBounds) << 3 << 7;
        QTest::newRow("negative hold") << int(InputError::HoldNotValid) << 2 << 8;
        QTest::newRow("first via point pinned late") << int(InputError::ArrivalNotValid) << 1 << 9;
        QTest::newRow("little time after the pin")
            << int(InputError::TotalTimeBelowMinimum) << 3 << 10;
        QTest::newRow("last pin before T") << int(InputError::LastPinNotTotalTime) << 6 << 11;
        QTest::newRow("holds longer than T, with a pin")
            << int(InputError::HoldsExceedTotalTime) << 0 << 12;
    }
    void inconsistentTimingIsAnInputError()
    {
        QFETCH(int, code);
        QFETCH(int, viaPoint);
        QFETCH(int, setup);
        PlanInput in = paperFixed(8.0);
        auto &t = in.timing;
        switch (setup) {
        case 0:
            t[2].arrival = 5.0;
            t[3].arrival = 4.0;
            break;
        case 1:
            t[1].arrival = 0.1; // 55 mm at 100 mm/s takes 0.55 s at least
            break;
        case 2:
            t[2].hold = 5.0;
            t[3].hold = 3.0;
            break;
        case 3:
            t[2].arrival = 9.0;
            break;
        case 4:
            in.boundary.startVelocity[2] = 5.0;
            t[0].hold = 1.0;
            break;
        case 5:
            in.policy.kind = PolicyKind::Equal;
            t[2].arrival = 3.0;
            break;
        case 6:
            t[1].minInterval = 2.0;
            t[1].maxInterval = 1.0;
            break;
        case 7:
            t[2].arrival = 6.0;
            t[0].maxInterval = 1.0;
            t[1].maxInterval = 1.0;
            break;
        case 8:
            t[1].hold = -1.0;
            break;
        case 9:
            t[0].arrival = 0.5;
            break;
        case 10:
            t[2].arrival = 7.9;
            break;
        case 11:
            t[5].arrival = 7.0;
            break;
        case 12:
            t[2].arrival = 4.0;
            t[4].hold = 9.0;
            break;
        }
        const auto r = plan(in);
        QCOMPARE_STATUS(r.status, PlanStatus::InputError);
        QCOMPARE(int(r.inputError.code), code);
        if (viaPoint > 0)
            QCOMPARE(r.inputError.viaPoint, viaPoint);
        QVERIFY(!r.inputError.message.empty());
    }

    void unmetPinSaysTheEarliestArrival()
    {
        // Via point 2 at 0.8 s: past the velocity bound (0.72 s, cylinder 6) but not the
        // acceleration limit.
        PlanInput in = paperFixed(10.0);
        in.timing[1].arrival = 0.8;
        const auto r = plan(in);
        QVERIFY2(r.status == PlanStatus::Infeasible, r.message.c_str());
        QCOMPARE(r.unmetPins.size(), std::size_t{1});
        const UnmetPin &u = r.unmetPins.front();
        QCOMPARE(u.viaPoint, 1);
        QVERIFY(u.earliest > 0.8);
        // At the earliest arrival found the pin can be met; 0.2 % before it the probe could not.
        in.timing[1].arrival = u.earliest;
        QCOMPARE_STATUS(plan(in).status, PlanStatus::Ok);
    }

    void shortestFeasibleTimeAgreesWithABisectionOverPlan_data()
    {
        QTest::addColumn<bool>("timed");
        QTest::newRow("paper example") << false;
        QTest::newRow("with a pin and a hold") << true;
    }
    void shortestFeasibleTimeAgreesWithABisectionOverPlan()
    {
        QFETCH(bool, timed);
        PlanInput in = paperFixed(8.0);
        if (timed) {
            in.timing[2].arrival = 3.0;
            in.timing[4].hold = 1.5;
        }
        PlanInput start = in;
        start.policy.totalTime = minimumTotalTime(in.viaPoints, in.limits) + totalHold(in.timing);
        const ShortestTime found = shortestFeasibleTime(start);
        QCOMPARE_STATUS(found.status, PlanStatus::Ok);
        // An independent bisection over whole plan() runs, from a bracket found here.
        double lo = start.policy.totalTime, hi = 2.0 * found.totalTime;
        auto feasible = [&](double t) {
            PlanInput probe = in;
            probe.policy.totalTime = t;
            probe.solver.searchMinFeasibleTime = false;
            const auto r = plan(probe);
            return r.status == PlanStatus::Ok;
        };
        QVERIFY(feasible(hi));
        while (hi - lo > 1e-4 * hi)
            (feasible(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
        // The search brackets to 0.1 %; plan()'s restarts may find a plan a little below the
        // search's SLSQP-only probes, never above (a time the search finds feasible is).
        QVERIFY(feasible(found.totalTime));
        QVERIFY2(std::abs(found.totalTime - hi) <= 2e-3 * hi,
                 qPrintable(QStringLiteral("search %1 s, bisection over plan() %2 s")
                                .arg(found.totalTime, 0, 'f', 4)
                                .arg(hi, 0, 'f', 4)));
        if (!timed)
            qInfo("paper example, VC 100 mm/s, AC 400 mm/s^2: shortest feasible T = %.4f s "
                  "(bisection over plan(): %.4f s)",
                  found.totalTime, hi);
    }
};

QTEST_APPLESS_MAIN(TestTiming)
#include "tst_timing.moc"
