// The analytic gradients against central finite differences (see gradient_check.h).
#include "gradient_check.h"
#include "random_script.h"

#include <QTest>

#include <cmath>
#include <random>

using testing_support::GradientCase;

class TestGradient : public QObject
{
    Q_OBJECT
private slots:
    void matchesFiniteDifferences_data();
    void matchesFiniteDifferences();
    void localSolveMatchesWholeSolve_data();
    void localSolveMatchesWholeSolve();
    void strokeBoundIsAnUpperBound();
};

void TestGradient::matchesFiniteDifferences_data()
{
    QTest::addColumn<int>("viaPoints");
    QTest::addColumn<bool>("optimizedKnots");
    QTest::addColumn<bool>("movingEnds");
    QTest::addColumn<bool>("region");
    QTest::addColumn<double>("timeWeight");
    for (int m : {2, 3, 6, 30}) {
        QTest::addRow("%d via midpoint", m) << m << false << false << false << 0.0;
        QTest::addRow("%d via optimized, moving ends", m) << m << true << true << false << 0.0;
        QTest::addRow("%d via weighted", m) << m << false << true << false << 2.0;
    }
    // Longer than 2 x 64 knots: each variable's derivatives are solved on its own knots
    // (SplineSystem::kReach), not on the whole spline.
    for (int m : {200}) {
        QTest::addRow("%d via midpoint", m) << m << false << false << false << 0.0;
        QTest::addRow("%d via optimized, moving ends", m) << m << true << true << false << 0.0;
        QTest::addRow("%d via weighted", m) << m << false << true << false << 2.0;
    }
    QTest::addRow("30 via window") << 30 << false << false << true << 0.0;
    QTest::addRow("30 via window optimized") << 30 << true << true << true << 0.0;
}

void TestGradient::matchesFiniteDifferences()
{
    QFETCH(int, viaPoints);
    GradientCase gc;
    QFETCH(bool, optimizedKnots);
    QFETCH(bool, movingEnds);
    QFETCH(bool, region);
    QFETCH(double, timeWeight);
    gc.optimizedKnots = optimizedKnots;
    gc.movingEnds = movingEnds;
    gc.region = region;
    gc.timeWeight = timeWeight;
    const auto via =
        testing_support::randomScript(viaPoints, 99u + static_cast<unsigned>(viaPoints));
    int checked = 0;
    const QString error = testing_support::checkGradients(via, gc, &checked);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY(checked > 0);
}

void TestGradient::localSolveMatchesWholeSolve_data()
{
    QTest::addColumn<double>("spread");
    // Equal intervals (the influence falls by 0.27 per knot), and intervals spread over three
    // decades in random order, the rows least diagonally dominant the matrix can have.
    QTest::addRow("equal") << 0.0;
    QTest::addRow("three decades") << 3.0;
}

// The windowed solve judges a step by re-solving only kSettle = SplineSystem::kReach knots beyond
// the intervals it changed, with the accelerations further out held (windowed.cpp). Here an
// independent whole solve of the changed spline is the reference: the held accelerations must
// be those of the whole solve to rounding, everywhere.
void TestGradient::localSolveMatchesWholeSolve()
{
    using namespace bs::planner;
    using namespace bs::planner::detail;
    QFETCH(double, spread);
    const auto via = testing_support::randomScript(400, 7);
    Boundary bc;
    for (int j = 0; j < kCylinders; ++j)
        bc.startVelocity[j] = 4.0 * (j - 2);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> decades(-spread, 0.0);
    std::vector<double> real(via.size() - 1);
    for (double &r : real)
        r = std::pow(10.0, decades(rng));
    SplineSystem local(via, bc), whole(via, bc);
    local.h() = midpointKnotIntervals(real);
    QVERIFY(local.solveAll());
    const std::size_t n = local.pieceCount(), p0 = 190, p1 = 205;
    for (std::size_t p = p0; p < p1; ++p)
        local.h()[p] *= 1.0 + 0.5 * std::sin(static_cast<double>(p));
    whole.h() = local.h();
    QVERIFY(whole.solveAll());
    const std::size_t reach = SplineSystem::kReach;
    QVERIFY(local.solve(p0 - reach, p1 + reach));
    for (int j = 0; j < kCylinders; ++j) {
        double scale = 0.0, worst = 0.0, change = 0.0;
        for (std::size_t k = 0; k <= n; ++k)
            scale = std::max(scale, std::abs(whole.m(j, k)));
        for (std::size_t k = 0; k <= n; ++k) {
            worst = std::max(worst, std::abs(local.m(j, k) - whole.m(j, k)));
            change = std::max(change, std::abs(local.q(j, k) - whole.q(j, k)));
        }
        // Rounding of a banded solve of about 400 rows: a few 1e-16 relative.
        QVERIFY2(worst <= 1e-13 * scale,
                 qPrintable(QString("cylinder %1: %2 of %3").arg(j).arg(worst).arg(scale)));
        QCOMPARE(change, 0.0); // positions of real knots are given, virtual ones far away
    }
}

void TestGradient::strokeBoundIsAnUpperBound()
{
    // positionBound() lets the planner skip the stroke's exact extremum where it cannot be the
    // worst limit: it must never be below the stroke value of the piece, which is checked here
    // on the cubic of eq. (8) sampled densely (an independent evaluation), and against
    // positionValue().
    using namespace bs::planner;
    using namespace bs::planner::detail;
    const Limits limits;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> stroke(limits.strokeMin, limits.strokeMax),
        acceleration(-2000.0, 2000.0), decades(-2.0, 0.5);
    int tight = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        PieceState p{stroke(rng), stroke(rng), acceleration(rng), acceleration(rng),
                     std::pow(10.0, decades(rng))};
        const double mid = 0.5 * (limits.strokeMax + limits.strokeMin);
        const double half = 0.5 * (limits.strokeMax - limits.strokeMin);
        double sampled = -1.0;
        for (int k = 0; k <= 1000; ++k) {
            const double s = p.h * k / 1000.0, t = p.h - s;
            // Q(s) = M0 t^3 / 6h + M1 s^3 / 6h + (q0 / h - M0 h / 6) t + (q1 / h - M1 h / 6) s
            const double q = p.m0 * t * t * t / (6.0 * p.h) + p.m1 * s * s * s / (6.0 * p.h) +
                             (p.q0 / p.h - p.m0 * p.h / 6.0) * t +
                             (p.q1 / p.h - p.m1 * p.h / 6.0) * s;
            const double u = (q - mid) / half;
            sampled = std::max(sampled, u * u - 1.0);
        }
        double d[5];
        const double exact = positionValue(p, limits, 0.0, d);
        const double bound = positionBound(p, limits, 0.0);
        QVERIFY2(bound >= sampled - 1e-12 * (1.0 + std::abs(exact)) &&
                     bound >= exact - 1e-12 * (1.0 + std::abs(exact)),
                 qPrintable(QString("piece %1: bound %2, sampled %3, exact %4")
                                .arg(trial)
                                .arg(bound)
                                .arg(sampled)
                                .arg(exact)));
        // The sampled cubic is the piece positionValue() sees (to the sampling's resolution).
        QVERIFY2(exact >= sampled - 1e-9 * (1.0 + std::abs(exact)) &&
                     exact - sampled < 1e-4 * (1.0 + std::abs(exact)),
                 qPrintable(
                     QString("piece %1: exact %2, sampled %3").arg(trial).arg(exact).arg(sampled)));
        tight += bound - exact < 0.01;
    }
    // And it is not vacuous: often within 0.01 of the exact value.
    QCOMPARE_GT(tight, 1000);
}

QTEST_APPLESS_MAIN(TestGradient)
#include "tst_gradient.moc"
