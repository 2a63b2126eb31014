#include "paper_data.h"
#include "planner/spline.h"
#include "planner/verify.h"

#include <Eigen/Dense>
#include <QTest>

#include <cmath>
#include <random>

using namespace bs::planner;

class TestSpline : public QObject
{
    Q_OBJECT
private slots:
    void matchesDenseFormulation_data();
    void matchesDenseFormulation();
    void meetsBoundaryConditionsExactly();
    void evaluateAgreesWithCoefficients();
    void jerkIntegralIsIntegralOfSquaredJerk();
    void paperBaselineJerk();
    void intervalHelpers();
    void rejectsBadIntervals();
    void verifyReportsEachViolationOnce();
};

//! An independent formulation: the 4n cubic coefficients solved densely from the conditions
//! (interpolation of real via points, C0 at the virtual knots, C1 and C2 at every interior knot,
//! start and end velocity and acceleration). Returns the coefficients {a, b, c, d} per piece and
//! cylinder.
static std::vector<std::array<double, 4>> denseSpline(const std::vector<double> &via,
                                                      const std::vector<double> &h, double v0,
                                                      double a0, double vn, double an)
{
    const int n = static_cast<int>(h.size());
    const int m = n * 4;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
    int row = 0;
    auto pos = [&](int piece, double s, double value) {
        A(row, 4 * piece + 0) = s * s * s;
        A(row, 4 * piece + 1) = s * s;
        A(row, 4 * piece + 2) = s;
        A(row, 4 * piece + 3) = 1;
        b(row++) = value;
    };
    // Real knots: 0 -> via 0, n -> last, k = 2..n-2 -> via k-1; knots 1 and n-1 are virtual.
    pos(0, 0.0, via.front());
    pos(n - 1, h[n - 1], via.back());
    for (int k = 2; k <= n - 2; ++k) {
        pos(k - 1, h[k - 1], via[k - 1]);
        pos(k, 0.0, via[k - 1]);
    }
    for (int k : {1, n - 1}) { // C0 at the virtual knots
        const double s = h[k - 1];
        A(row, 4 * (k - 1) + 0) = s * s * s;
        A(row, 4 * (k - 1) + 1) = s * s;
        A(row, 4 * (k - 1) + 2) = s;
        A(row, 4 * (k - 1) + 3) = 1;
        A(row++, 4 * k + 3) = -1;
    }
    for (int k = 1; k < n; ++k) { // C1 and C2
        const double s = h[k - 1];
        A(row, 4 * (k - 1) + 0) = 3 * s * s;
        A(row, 4 * (k - 1) + 1) = 2 * s;
        A(row, 4 * (k - 1) + 2) = 1;
        A(row++, 4 * k + 2) = -1;
        A(row, 4 * (k - 1) + 0) = 6 * s;
        A(row, 4 * (k - 1) + 1) = 2;
        A(row++, 4 * k + 1) = -2;
    }
    const double hl = h[n - 1];
    A(row, 2) = 1;
    b(row++) = v0;
    A(row, 1) = 2;
    b(row++) = a0;
    A(row, 4 * (n - 1) + 0) = 3 * hl * hl;
    A(row, 4 * (n - 1) + 1) = 2 * hl;
    A(row, 4 * (n - 1) + 2) = 1;
    b(row++) = vn;
    A(row, 4 * (n - 1) + 0) = 6 * hl;
    A(row, 4 * (n - 1) + 1) = 2;
    b(row++) = an;
    Q_ASSERT(row == m);
    const Eigen::VectorXd x = A.fullPivLu().solve(b);
    std::vector<std::array<double, 4>> out(n);
    for (int i = 0; i < n; ++i)
        out[i] = {x(4 * i), x(4 * i + 1), x(4 * i + 2), x(4 * i + 3)};
    return out;
}

void TestSpline::matchesDenseFormulation_data()
{
    QTest::addColumn<int>("viaPoints");
    QTest::addColumn<bool>("boundaryNonZero");
    QTest::addColumn<bool>("unevenVirtual");
    for (int m : {2, 3, 4, 6, 25}) {
        QTest::addRow("%d via, zero ends", m) << m << false << false;
        QTest::addRow("%d via, moving ends", m) << m << true << false;
        QTest::addRow("%d via, uneven virtual knots", m) << m << true << true;
    }
}

void TestSpline::matchesDenseFormulation()
{
    QFETCH(int, viaPoints);
    QFETCH(bool, boundaryNonZero);
    QFETCH(bool, unevenVirtual);
    std::mt19937 rng(7u + static_cast<unsigned>(viaPoints));
    std::uniform_real_distribution<double> len(600, 750), dur(0.3, 2.0);
    std::vector<CylinderValues> via(viaPoints);
    for (auto &row : via)
        for (double &l : row)
            l = len(rng);
    std::vector<double> real(viaPoints - 1);
    for (double &r : real)
        r = dur(rng);
    std::vector<double> h = midpointKnotIntervals(real);
    if (unevenVirtual) {
        // Put the virtual knots far from the middle: stresses the pivoting of the banded solve.
        h[0] *= 0.15;
        h[1] *= 1.85;
        h[h.size() - 1] *= 1.9;
        h[h.size() - 2] *= 0.1;
    }
    Boundary bc;
    if (boundaryNonZero) {
        for (int j = 0; j < kCylinders; ++j) {
            bc.startVelocity[j] = 10.0 * (j - 2.5);
            bc.endVelocity[j] = -7.0 * (j - 2.0);
            bc.startAcceleration[j] = 30.0 * (j % 3 - 1);
            bc.endAcceleration[j] = -20.0 * (j % 2);
        }
    }
    const auto spline = buildSpline(via, h, bc);
    QVERIFY(spline.has_value());
    for (int j = 0; j < kCylinders; ++j) {
        std::vector<double> column;
        for (const auto &row : via)
            column.push_back(row[j]);
        const auto dense = denseSpline(column, h, bc.startVelocity[j], bc.startAcceleration[j],
                                       bc.endVelocity[j], bc.endAcceleration[j]);
        for (std::size_t i = 0; i < h.size(); ++i) {
            const auto c = spline->coefficients(j, i);
            for (int t = 0; t < 4; ++t) {
                // Both are direct solves of well-conditioned systems with values ~1e3:
                // agreement to 1e-7 (relative 1e-10) is rounding, anything more is a bug.
                QVERIFY2(std::abs(c[t] - dense[i][t]) < 1e-7 * (1.0 + std::abs(dense[i][t])),
                         qPrintable(QString("cyl %1 piece %2 coef %3: %4 vs %5")
                                        .arg(j)
                                        .arg(i)
                                        .arg(t)
                                        .arg(c[t], 0, 'g', 15)
                                        .arg(dense[i][t], 0, 'g', 15)));
            }
        }
    }
}

void TestSpline::meetsBoundaryConditionsExactly()
{
    Boundary bc;
    bc.startVelocity = uniform(12.5);
    bc.endVelocity = uniform(-4.0);
    bc.startAcceleration = uniform(50.0);
    bc.endAcceleration = uniform(-30.0);
    const auto spline =
        buildSpline(paper::kTable3, midpointKnotIntervals(std::vector<double>(5, 1.6)), bc);
    QVERIFY(spline);
    const auto start = spline->evaluate(0.0);
    const auto end = spline->evaluate(spline->totalTime());
    for (int j = 0; j < kCylinders; ++j) {
        QCOMPARE_LE(std::abs(start.velocity[j] - 12.5), 1e-9);
        QCOMPARE_LE(std::abs(start.acceleration[j] - 50.0), 1e-9);
        QCOMPARE_LE(std::abs(end.velocity[j] + 4.0), 1e-9);
        QCOMPARE_LE(std::abs(end.acceleration[j] + 30.0), 1e-9);
        QCOMPARE_LE(std::abs(start.position[j] - paper::kTable3.front()[j]), 1e-9);
        QCOMPARE_LE(std::abs(end.position[j] - paper::kTable3.back()[j]), 1e-9);
    }
}

void TestSpline::evaluateAgreesWithCoefficients()
{
    const auto spline =
        buildSpline(paper::kTable3, midpointKnotIntervals({2.0, 1.0, 1.5, 1.2, 2.3}), Boundary{});
    QVERIFY(spline);
    QCOMPARE(spline->pieceCount(), std::size_t{7});
    QVERIFY(spline->isVirtualKnot(1) && spline->isVirtualKnot(6) && !spline->isVirtualKnot(2));
    // Derivatives of evaluate() by central differences, away from the knots.
    for (double t : {0.37, 1.41, 2.9, 4.05, 6.6, 7.7}) {
        const double dt = 1e-5;
        const auto s = spline->evaluate(t), p = spline->evaluate(t + dt),
                   m = spline->evaluate(t - dt);
        for (int j = 0; j < kCylinders; ++j) {
            QCOMPARE_LE(std::abs((p.position[j] - m.position[j]) / (2 * dt) - s.velocity[j]), 1e-5);
            QCOMPARE_LE(std::abs((p.velocity[j] - m.velocity[j]) / (2 * dt) - s.acceleration[j]),
                        1e-5);
            QCOMPARE_LE(std::abs((p.acceleration[j] - m.acceleration[j]) / (2 * dt) - s.jerk[j]),
                        1e-4);
        }
    }
    // Via points are passed at the real knots.
    const auto &knots = spline->knots();
    for (std::size_t k : {std::size_t{0}, std::size_t{2}, std::size_t{3}, std::size_t{4},
                          std::size_t{5}, std::size_t{7}}) {
        const std::size_t via = k == 0 ? 0 : (k == 7 ? 5 : k - 1);
        const auto s = spline->evaluate(knots[k]);
        for (int j = 0; j < kCylinders; ++j)
            QCOMPARE_LE(std::abs(s.position[j] - paper::kTable3[via][j]), 1e-9);
    }
}

void TestSpline::jerkIntegralIsIntegralOfSquaredJerk()
{
    const auto spline =
        buildSpline(paper::kTable3, midpointKnotIntervals({2.0, 1.0, 1.5, 1.2, 2.3}), Boundary{});
    QVERIFY(spline);
    // Jerk is constant on a piece (6a), so the integral is sum (6a)^2 h; eq. (15) must agree.
    double integral = 0.0;
    for (int j = 0; j < kCylinders; ++j)
        for (std::size_t i = 0; i < spline->pieceCount(); ++i) {
            const double h = spline->knots()[i + 1] - spline->knots()[i];
            const double jerk = 6.0 * spline->coefficients(j, i)[0];
            integral += jerk * jerk * h;
        }
    QCOMPARE_LE(std::abs(integral - spline->jerkIntegral()), 1e-9 * integral);
}

void TestSpline::paperBaselineJerk()
{
    // The paper's ordinary cubic spline: T = 8 s, equal 1.6 s intervals, zero ends: 7.52e5.
    const auto spline =
        buildSpline(paper::kTable3, midpointKnotIntervals(std::vector<double>(5, 1.6)), Boundary{});
    QVERIFY(spline);
    const double jerk = spline->jerkIntegral();
    QCOMPARE_LE(std::abs(jerk - paper::kReportedJerkOrdinary) / paper::kReportedJerkOrdinary, 0.01);
    Limits limits; // the paper says the ordinary plan is within the limits too
    QVERIFY(verify(*spline, paper::kTable3, limits, Boundary{}).ok);
}

void TestSpline::intervalHelpers()
{
    const std::vector<double> real{2.0, 1.0, 3.0};
    const auto h = midpointKnotIntervals(real);
    QCOMPARE(h, (std::vector<double>{1.0, 1.0, 1.0, 1.5, 1.5}));
    QCOMPARE(realIntervalsOf(h), real);
    QCOMPARE(midpointKnotIntervals({3.0}), (std::vector<double>{1.0, 1.0, 1.0}));
    QCOMPARE(realIntervalsOf({1.0, 1.0, 1.0}), (std::vector<double>{3.0}));
}

void TestSpline::rejectsBadIntervals()
{
    QVERIFY(!buildSpline(paper::kTable3, {1, 1, 1}, Boundary{}));
    auto h = midpointKnotIntervals(std::vector<double>(5, 1.6));
    h[3] = 0.0;
    QVERIFY(!buildSpline(paper::kTable3, h, Boundary{}));
    h[3] = std::nan("");
    QVERIFY(!buildSpline(paper::kTable3, h, Boundary{}));
}

void TestSpline::verifyReportsEachViolationOnce()
{
    const auto spline =
        buildSpline(paper::kTable3, midpointKnotIntervals(std::vector<double>(5, 1.6)), Boundary{});
    QVERIFY(spline);
    Limits tight;
    tight.velocity = uniform(40.0);
    tight.acceleration = uniform(60.0);
    const auto v = verify(*spline, paper::kTable3, tight, Boundary{});
    QVERIFY(!v.ok);
    QCOMPARE_GT(v.worstExcess, 0.0);
    for (std::size_t a = 0; a < v.violations.size(); ++a)
        for (std::size_t b = a + 1; b < v.violations.size(); ++b) {
            const auto &x = v.violations[a], &y = v.violations[b];
            QVERIFY2(
                !(x.cylinder == y.cylinder && x.quantity == y.quantity &&
                  std::abs(x.time - y.time) < 1e-12),
                qPrintable(
                    QString("cylinder %1 at %2 s listed twice").arg(x.cylinder + 1).arg(x.time)));
        }
    // Sorted by relative excess (counted beyond the rounding allowance): the first is the worst.
    const auto &w = v.violations.front();
    QCOMPARE_LE(std::abs(std::abs(w.value) / w.limit - 1.0 - kVerifyRelTol - v.worstExcess), 1e-12);
}

QTEST_APPLESS_MAIN(TestSpline)
#include "tst_spline.moc"
