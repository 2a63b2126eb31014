// platformPoses() (the glTF export's poses) through followPoses (issue 11): the poses of every
// sample, the failing sample's time named in the message, and cancel.
#include "model/gltf_export.h"

#include <QTest>

#include <atomic>

using namespace bs;

class TestPlatformPoses : public QObject
{
    Q_OBJECT
private slots:
    void posesOfEverySample();
    void unreachableLengthsNameTheirTime();
    void cancelSaysSo();
};

namespace {

//! A motion of five samples 0.25 s apart, the platform rising 10 mm per sample: a spline through
//! the lengths at 0, 0.25, ... 1 s without curvature, sampled at 4 Hz. `far` adds to the
//! length of cylinder 2 from sample `from` (0-based) on [mm].
Motion risingMotion(int from = 5, double far = 0.0)
{
    Motion motion;
    motion.platform.geometry = planner::Geometry::semiRegular(656.0, 328.0, 450.0, 5.237, 10.686);
    std::vector<double> knots;
    std::array<std::vector<double>, planner::kCylinders> q, m;
    for (int k = 0; k < 5; ++k) {
        knots.push_back(0.25 * k);
        planner::Pose p;
        p.z = 10.0 * k;
        const planner::CylinderValues lengths = planner::legLengths(motion.platform.geometry, p);
        for (int j = 0; j < planner::kCylinders; ++j) {
            q[j].push_back(lengths[j] + (k >= from && j == 1 ? far : 0.0));
            m[j].push_back(0.0);
        }
    }
    motion.spline = planner::JointSpline(knots, q, m, {0, 1, 2, 3, 4});
    motion.totalTime = 1.0;
    motion.rateHz = 4.0;
    return motion;
}

} // namespace

void TestPlatformPoses::posesOfEverySample()
{
    QString error;
    const auto poses = platformPoses(risingMotion(), &error);
    QVERIFY2(poses, qPrintable(error));
    QCOMPARE(poses->size(), std::size_t{5});
    QCOMPARE(risingMotion().samples().size(), std::size_t{5});
    for (std::size_t k = 0; k < poses->size(); ++k)
        QVERIFY(std::abs((*poses)[k].z - 10.0 * double(k)) < 1e-9);
}

void TestPlatformPoses::unreachableLengthsNameTheirTime()
{
    // No pose has a leg 5 m longer than the others, from sample 4 (t = 0.75 s) on.
    const Motion motion = risingMotion(3, 5000.0);
    QString error;
    QVERIFY(!platformPoses(motion, &error));
    QCOMPARE(error,
             QStringLiteral("forward kinematics: no platform pose found for the lengths at t = "
                            "0.75 s"));
}

void TestPlatformPoses::cancelSaysSo()
{
    std::atomic<bool> cancel{true};
    QString error;
    QVERIFY(!platformPoses(risingMotion(), &error, &cancel));
    QCOMPARE(error, QStringLiteral("cancelled"));
}

QTEST_APPLESS_MAIN(TestPlatformPoses)
#include "tst_platform_poses.moc"
