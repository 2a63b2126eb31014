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

//! A motion of five samples 0.25 s apart, the platform rising 10 mm per sample.
Motion risingMotion()
{
    Motion motion;
    motion.platform.geometry = planner::Geometry::semiRegular(656.0, 328.0, 450.0, 5.237, 10.686);
    for (int k = 0; k < 5; ++k) {
        MotionSample s;
        s.time = 0.25 * k;
        planner::Pose p;
        p.z = 10.0 * k;
        s.position = planner::legLengths(motion.platform.geometry, p);
        motion.samples.push_back(s);
    }
    return motion;
}

} // namespace

void TestPlatformPoses::posesOfEverySample()
{
    QString error;
    const auto poses = platformPoses(risingMotion(), &error);
    QVERIFY2(poses, qPrintable(error));
    QCOMPARE(poses->size(), std::size_t{5});
    for (std::size_t k = 0; k < poses->size(); ++k)
        QVERIFY(std::abs((*poses)[k].z - 10.0 * double(k)) < 1e-9);
}

void TestPlatformPoses::unreachableLengthsNameTheirTime()
{
    Motion motion = risingMotion();
    motion.samples[3].position[1] += 5000.0; // no pose has a leg 5 m longer than the others
    motion.samples[4].position[2] += 5000.0;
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
