#include "paper_data.h"
#include "planner/kinematics.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace bs::planner;

class TestKinematics : public QObject
{
    Q_OBJECT
private slots:
    void table3FromTable2();
    void rotationOrderIsRollPitchYaw();
    void homeIsSymmetric();
    void legSpeedsMatchFiniteDifferences();
    void validateRejectsBadGeometry();
};

static Pose pose(const std::array<double, 6> &row)
{
    const double r = std::numbers::pi / 180.0;
    return {row[0], row[1], row[2], row[3] * r, row[4] * r, row[5] * r};
}

void TestKinematics::table3FromTable2()
{
    // The acceptance test of the recovered geometry: all 36 lengths round to Table 3.
    const Geometry g = paper::geometry();
    for (std::size_t i = 0; i < paper::kTable2.size(); ++i) {
        const auto lengths = legLengths(g, pose(paper::kTable2[i]));
        for (int j = 0; j < kCylinders; ++j) {
            const auto rounded = std::lround(lengths[j]);
            if (rounded != std::lround(paper::kTable3[i][j]))
                QFAIL(qPrintable(QString("via point %1, cylinder %2: %3 rounds to %4, table has %5")
                                     .arg(i + 1)
                                     .arg(j + 1)
                                     .arg(lengths[j], 0, 'f', 3)
                                     .arg(rounded)
                                     .arg(paper::kTable3[i][j])));
        }
    }
}

void TestKinematics::rotationOrderIsRollPitchYaw()
{
    // R = Rz(yaw) Ry(pitch) Rx(roll): roll is applied first, about the base x axis.
    const double q = std::numbers::pi / 2.0;
    Pose p;
    p.roll = q;
    Eigen::Vector3d y = rotation(p) * Eigen::Vector3d::UnitY();
    QVERIFY((y - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
    p = {};
    p.roll = q;
    p.yaw = q;
    // x stays x under the roll, then the yaw takes it to y.
    const Eigen::Vector3d x = rotation(p) * Eigen::Vector3d::UnitX();
    QVERIFY((x - Eigen::Vector3d::UnitY()).norm() < 1e-12);
    // ... and y goes to z under the roll and stays there under the yaw.
    y = rotation(p) * Eigen::Vector3d::UnitY();
    QVERIFY((y - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
}

void TestKinematics::homeIsSymmetric()
{
    const auto lengths = legLengths(paper::geometry(), Pose{});
    for (int j = 0; j < kCylinders; ++j)
        QVERIFY(std::abs(lengths[j] - lengths[0]) < 1e-9);
    QVERIFY(std::abs(lengths[0] - 656.7) < 0.05); // paper-data.json: home leg length 656.7 mm
}

void TestKinematics::legSpeedsMatchFiniteDifferences()
{
    // eq. (6)-(7) against d|L|/dt along a motion with a constant twist (rotation about a fixed
    // axis composed on the left, so omega is constant in the base frame).
    const Geometry g = paper::geometry();
    const Pose p0 = pose(paper::kTable2[3]);
    Twist tw;
    tw.velocity = {12.0, -7.0, 5.0};
    tw.omega = {0.05, -0.08, 0.11};
    auto at = [&](double t) {
        const Eigen::Matrix3d r =
            Eigen::AngleAxisd(tw.omega.norm() * t, tw.omega.normalized()).toRotationMatrix() *
            rotation(p0);
        const Eigen::Vector3d origin =
            Eigen::Vector3d(p0.x, p0.y, g.homeHeight + p0.z) + tw.velocity * t;
        CylinderValues l;
        for (int j = 0; j < kCylinders; ++j)
            l[j] = (origin + r * g.platformJoints[j] - g.baseJoints[j]).norm();
        return l;
    };
    const auto speeds = legSpeeds(g, p0, tw);
    const double dt = 1e-5;
    const auto plus = at(dt), minus = at(-dt);
    for (int j = 0; j < kCylinders; ++j) {
        const double fd = (plus[j] - minus[j]) / (2.0 * dt);
        // Central differences: error O(dt^2 * L''') ~ 1e-9 mm/s; 1e-6 leaves room for rounding.
        QVERIFY2(std::abs(fd - speeds[j]) < 1e-6, qPrintable(QString::number(fd - speeds[j])));
    }
}

void TestKinematics::validateRejectsBadGeometry()
{
    Geometry g = paper::geometry();
    QVERIFY(g.validate().empty());
    g.homeHeight = -1.0;
    QVERIFY(!g.validate().empty());
    g = paper::geometry();
    g.baseJoints[2].x() = std::nan("");
    QVERIFY(g.validate().find("cylinder 3") != std::string::npos);
}

QTEST_APPLESS_MAIN(TestKinematics)
#include "tst_kinematics.moc"
