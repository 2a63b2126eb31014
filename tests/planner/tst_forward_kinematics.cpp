// Forward kinematics: FK(IK(pose)) == pose, seeded over the platform's working range, the
// analytic Jacobian against finite differences, and a clear failure for unreachable lengths.
#include "paper_data.h"
#include "planner/forward_kinematics.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace bs::planner;

class TestForwardKinematics : public QObject
{
    Q_OBJECT
private slots:
    void inverseOfInverseKinematics_data();
    void inverseOfInverseKinematics();
    void randomPosesRoundTrip();
    void jacobianMatchesFiniteDifferences();
    void unreachableLengthsFail();
};

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Pose pose(const std::array<double, 6> &row)
{
    return {row[0], row[1], row[2], row[3] * kDeg, row[4] * kDeg, row[5] * kDeg};
}

//! Largest difference of two poses: translations [mm] and angles [rad] alike.
double distance(const Pose &a, const Pose &b)
{
    return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z),
                     std::abs(a.roll - b.roll), std::abs(a.pitch - b.pitch),
                     std::abs(a.yaw - b.yaw)});
}

} // namespace

void TestForwardKinematics::inverseOfInverseKinematics_data()
{
    QTest::addColumn<int>("row");
    for (int i = 0; i < int(paper::kTable2.size()); ++i)
        QTest::addRow("table 2, via point %d", i + 1) << i;
}

void TestForwardKinematics::inverseOfInverseKinematics()
{
    // From home, as the exporter starts a joint-space project.
    QFETCH(int, row);
    const Geometry g = paper::geometry();
    const Pose expected = pose(paper::kTable2[std::size_t(row)]);
    int iterations = 0;
    const auto found = forwardKinematics(g, legLengths(g, expected), Pose{}, {}, &iterations);
    QVERIFY(found);
    QVERIFY2(distance(*found, expected) < 1e-9,
             qPrintable(QString::number(distance(*found, expected))));
    QVERIFY(iterations < 20);
}

void TestForwardKinematics::randomPosesRoundTrip()
{
    // Seeded: poses within +-60 mm and +-15 deg, started from a nearby pose as when following a
    // motion sample by sample.
    std::mt19937 random(20261213);
    std::uniform_real_distribution<double> mm(-60.0, 60.0), deg(-15.0, 15.0), near(-2.0, 2.0);
    const Geometry g = paper::geometry();
    for (int k = 0; k < 500; ++k) {
        const Pose expected{mm(random),         mm(random),         mm(random),
                            deg(random) * kDeg, deg(random) * kDeg, deg(random) * kDeg};
        const Pose start{expected.x + near(random),
                         expected.y + near(random),
                         expected.z + near(random),
                         expected.roll + near(random) * kDeg,
                         expected.pitch + near(random) * kDeg,
                         expected.yaw + near(random) * kDeg};
        const auto found = forwardKinematics(g, legLengths(g, expected), start);
        QVERIFY2(found, qPrintable(QString("case %1 did not converge").arg(k)));
        QVERIFY2(distance(*found, expected) < 1e-9,
                 qPrintable(QString("case %1: %2").arg(k).arg(distance(*found, expected))));
    }
}

void TestForwardKinematics::jacobianMatchesFiniteDifferences()
{
    const Geometry g = paper::geometry();
    const Pose p = pose(paper::kTable2[3]);
    const auto j = lengthJacobian(g, p);
    const double step[6] = {1e-4, 1e-4, 1e-4, 1e-7, 1e-7, 1e-7};
    for (int c = 0; c < 6; ++c) {
        Pose plus = p, minus = p;
        auto shift = [&](Pose &q, double d) {
            double *v[6] = {&q.x, &q.y, &q.z, &q.roll, &q.pitch, &q.yaw};
            *v[c] += d;
        };
        shift(plus, step[c]);
        shift(minus, -step[c]);
        const auto lp = legLengths(g, plus), lm = legLengths(g, minus);
        for (int i = 0; i < kCylinders; ++i) {
            const double fd = (lp[i] - lm[i]) / (2.0 * step[c]);
            // Central differences: truncation ~ step^2 * L''' and rounding ~ 1e-13 / step.
            QVERIFY2(std::abs(fd - j(i, c)) < 1e-5 * std::max(1.0, std::abs(fd)),
                     qPrintable(QString("column %1, cylinder %2: %3 vs %4")
                                    .arg(c)
                                    .arg(i + 1)
                                    .arg(fd)
                                    .arg(j(i, c))));
        }
    }
}

void TestForwardKinematics::unreachableLengthsFail()
{
    // One leg far longer than the others: no pose has these lengths.
    const Geometry g = paper::geometry();
    CylinderValues lengths = legLengths(g, Pose{});
    lengths[2] += 5000.0;
    QVERIFY(!forwardKinematics(g, lengths, Pose{}));
}

QTEST_APPLESS_MAIN(TestForwardKinematics)
#include "tst_forward_kinematics.moc"
