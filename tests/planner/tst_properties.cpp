// Seeded property tests on random via-point sets. Size and seed come from the command line:
//   tst_properties --cases 500 --seed 7 [Qt Test options]
// The cases run in data rows of kBatch cases each, so that Qt Test's watchdog
// (QTEST_FUNCTION_TIMEOUT, 300 s by default, per data row) bounds one batch, not the whole run,
// and one batch can be re-run alone by its tag ("cases 200-249"). Case c draws from its own
// generator, seeded with (seed, c), so it is the same case whichever batch runs it.
#include "gradient_check.h"
#include "planner/plan.h"
#include "planner/verify.h"
#include "random_script.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

using namespace bs::planner;

namespace {
int g_cases = 40;
unsigned g_seed = 1;
constexpr int kBatch = 50;

//! Rows "cases A-B" with columns first and last (inclusive) over `cases` cases.
void addBatches(int cases)
{
    QTest::addColumn<int>("first");
    QTest::addColumn<int>("last");
    for (int first = 0; first < cases; first += kBatch) {
        const int last = std::min(first + kBatch, cases) - 1;
        QTest::addRow("cases %d-%d", first, last) << first << last;
    }
}

//! The generator of case `c` of the run seeded `seed`: independent of the batch that runs it.
std::mt19937 caseGenerator(unsigned seed, int c)
{
    std::seed_seq seq{seed, static_cast<unsigned>(c)};
    return std::mt19937(seq);
}
} // namespace

class TestProperties : public QObject
{
    Q_OBJECT
private slots:
    void feasiblePlansKeepEveryLimitWhenSampledDensely_data() { addBatches(g_cases); }
    void feasiblePlansKeepEveryLimitWhenSampledDensely();
    void gradientsMatchFiniteDifferences_data() { addBatches(std::max(g_cases / 5, 1)); }
    void gradientsMatchFiniteDifferences();
};

//! Samples the plan densely, independently of verify(): positions, velocities and accelerations
//! at 200 points per piece plus the knots.
static QString sampledViolation(const JointSpline &s, const Limits &lim)
{
    // Sampling can only find values the closed form also bounds; the 1e-9 relative slack is the
    // same rounding allowance verify() uses (kVerifyRelTol).
    const double tol = 1.0 + kVerifyRelTol;
    for (std::size_t i = 0; i < s.pieceCount(); ++i) {
        const double t0 = s.knots()[i], t1 = s.knots()[i + 1];
        for (int k = 0; k <= 200; ++k) {
            const double t = t0 + (t1 - t0) * k / 200.0;
            const auto v = s.evaluate(t);
            for (int j = 0; j < kCylinders; ++j) {
                if (std::abs(v.velocity[j]) > lim.velocity[j] * tol)
                    return QString("t=%1 cyl %2 v=%3").arg(t).arg(j + 1).arg(v.velocity[j]);
                if (std::abs(v.acceleration[j]) > lim.acceleration[j] * tol)
                    return QString("t=%1 cyl %2 a=%3").arg(t).arg(j + 1).arg(v.acceleration[j]);
                if (v.position[j] < lim.strokeMin - 1e-6 || v.position[j] > lim.strokeMax + 1e-6)
                    return QString("t=%1 cyl %2 L=%3").arg(t).arg(j + 1).arg(v.position[j]);
            }
        }
    }
    return {};
}

void TestProperties::feasiblePlansKeepEveryLimitWhenSampledDensely()
{
    QFETCH(int, first);
    QFETCH(int, last);
    std::uniform_int_distribution<int> count(2, 40);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int feasible = 0, comparedToBaseline = 0, windowedFeasible = 0, newtonFeasible = 0;
    for (int c = first; c <= last; ++c) {
        std::mt19937 rng = caseGenerator(g_seed, c);
        PlanInput in;
        const int m = count(rng);
        in.viaPoints =
            testing_support::randomScript(m, static_cast<unsigned>(rng()), 5.0 + 25.0 * unit(rng));
        in.limits.velocity = uniform(60.0 + 80.0 * unit(rng));
        in.limits.acceleration = uniform(150.0 + 400.0 * unit(rng));
        const int policy = c % 3;
        in.virtualKnots = (c / 3) % 2 ? VirtualKnots::Optimized : VirtualKnots::Midpoint;
        // T around the time at which the equal-interval baseline just keeps its limits (exact by
        // time scaling with zero end conditions: v ~ 1/s, a ~ 1/s^2), from 0.6x to 1.6x of it,
        // and never below T_min: both feasible and infeasible baselines occur.
        const double tMin = minimumTotalTime(in.viaPoints, in.limits);
        const double tRef = std::max(tMin, 0.05);
        in.policy.kind = PolicyKind::Equal;
        in.policy.totalTime = tRef;
        const PlanResult probe = plan(in);
        double s = 0.0;
        for (int j = 0; j < kCylinders; ++j)
            s = std::max({s, probe.maxVelocity[j] / in.limits.velocity[j],
                          std::sqrt(probe.maxAcceleration[j] / in.limits.acceleration[j])});
        in.policy.kind = policy == 0 ? PolicyKind::Fixed
                                     : (policy == 1 ? PolicyKind::Weighted : PolicyKind::MinSpeed);
        in.policy.totalTime = std::max(tMin, tRef * std::max(s, 1e-3) * (0.6 + unit(rng)));
        in.solver.searchMinFeasibleTime = false; // tst_plan covers the search
        // Every fourth case is solved as a long script: Newton's method first where it applies,
        // or every eighth, the windowed optimiser alone (small windows, many seams).
        const bool forceWindows = c % 4 == 3 && m >= 12;
        if (forceWindows) {
            in.solver.windowThreshold = 8;
            in.solver.windowSize = 6;
            in.solver.windowMargin = 4;
            in.solver.newton = c % 8 == 3;
        }
        const PlanResult r = plan(in);
        const QString where =
            QString("case %1 (seed %2): %3 via points, %4, %5%6")
                .arg(c)
                .arg(g_seed)
                .arg(m)
                .arg(toString(in.policy.kind))
                .arg(toString(in.virtualKnots))
                .arg(forceWindows ? (in.solver.newton ? ", long (Newton first)" : ", windowed")
                                  : "");
        if (r.status == PlanStatus::InputError) {
            // Only the documented reasons: a dwell under min_speed or no motion at all.
            QVERIFY2(r.message.find("same") != std::string::npos ||
                         r.message.find("do not move") != std::string::npos,
                     qPrintable(where + ": " + QString::fromStdString(r.message)));
            continue;
        }
        QVERIFY2(r.status == PlanStatus::Ok || r.status == PlanStatus::Infeasible,
                 qPrintable(where));
        if (r.status != PlanStatus::Ok)
            continue;
        ++feasible;
        windowedFeasible += r.windowed ? 1 : 0;
        newtonFeasible += r.algorithm == "Newton (banded Hessian)" ? 1 : 0;
        const QString broken = sampledViolation(r.spline, in.limits);
        QVERIFY2(broken.isEmpty(), qPrintable(where + ": " + broken));
        if (in.policy.kind == PolicyKind::Fixed && r.baselineFeasible) {
            ++comparedToBaseline;
            QVERIFY2(
                r.jerk <= r.baselineJerk * (1.0 + 1e-12),
                qPrintable(where +
                           QString(": jerk %1 above baseline %2").arg(r.jerk).arg(r.baselineJerk)));
        }
    }
    const int cases = last - first + 1;
    qInfo("%d cases, %d feasible (%d of them windowed, %d by Newton's method), %d compared with "
          "a feasible baseline",
          cases, feasible, windowedFeasible, newtonFeasible, comparedToBaseline);
    // The total times straddle the baseline's limit (0.6x to 1.6x), so most cases are feasible;
    // a batch of 50 with half or fewer would mean the planner fails where it should not.
    QVERIFY(feasible > cases / 2);
}

void TestProperties::gradientsMatchFiniteDifferences()
{
    QFETCH(int, first);
    QFETCH(int, last);
    std::uniform_int_distribution<int> count(2, 40);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int c = first; c <= last; ++c) {
        std::mt19937 rng = caseGenerator(g_seed + 1, c);
        const int m = count(rng);
        testing_support::GradientCase gc;
        gc.optimizedKnots = unit(rng) < 0.5;
        gc.movingEnds = unit(rng) < 0.5;
        gc.region = m >= 22 && unit(rng) < 0.5;
        gc.timeWeight = unit(rng) < 0.3 ? 3.0 * unit(rng) : 0.0;
        gc.seed = static_cast<unsigned>(rng());
        const auto via =
            testing_support::randomScript(m, static_cast<unsigned>(rng()), 5.0 + 25.0 * unit(rng));
        const QString error = testing_support::checkGradients(via, gc);
        QVERIFY2(error.isEmpty(), qPrintable(QString("case %1 (seed %2), %3 via points: %4")
                                                 .arg(c)
                                                 .arg(g_seed)
                                                 .arg(m)
                                                 .arg(error)));
    }
}

int main(int argc, char **argv)
{
    std::vector<char *> rest;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--cases") == 0 && i + 1 < argc)
            g_cases = std::atoi(argv[++i]);
        else if (std::strcmp(argv[i], "--seed") == 0 && i + 1 < argc)
            g_seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
        else
            rest.push_back(argv[i]);
    }
    TestProperties t;
    return QTest::qExec(&t, static_cast<int>(rest.size()), rest.data());
}

#include "tst_properties.moc"
