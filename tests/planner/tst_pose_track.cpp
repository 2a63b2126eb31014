// The pose track of a plan (issue 11): at each via point's arrival the pose read-out equals the
// via point to 1e-6 mm and 1e-6 deg, over the paper example and seeded random workspace scripts;
// the track's times; followPoses' failure and cancel.
//
// Why 1e-6 is met: forwardKinematics stops once every |L_i(pose) - L_i| <= 1e-10 mm
// (ForwardKinematicsOptions::lengthTolerance), and the spline passes its via points at their
// knots to rounding (~1e-13 mm). A length error dL moves the pose by about J^-1 dL (J the
// lengthJacobian), so |d pose| <= ||J^-1||_inf * 1e-10 mm in mm and rad. Over this workspace
// ||J^-1||_inf is a few mm/mm and a few 1e-3 rad/mm (checked below at every via point), so the
// error is ~1e-10 mm and ~1e-11 deg, far inside the tolerance; the test requires a thousandth.
#include "paper_data.h"
#include "planner/forward_kinematics.h"
#include "planner/plan.h"

#include <QTest>

#include <Eigen/LU>

#include <atomic>
#include <cmath>
#include <numbers>
#include <random>

using namespace bs::planner;

class TestPoseTrack : public QObject
{
    Q_OBJECT
private slots:
    void paperExampleArrivalsAreTheViaPoints();
    void randomWorkspaceScriptsArrivalsAreTheViaPoints();
    void trackTimes();
    void poseAtBetweenSamplesIsExact();
    void followPosesNamesTheFirstUnreachableLengths();
    void trackPosesNamesTheTimeItFails();
    void cancelStops();
};

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMaxStep = 0.02; //!< [s]
constexpr double kToleranceMm = 1e-6;
constexpr double kToleranceDeg = 1e-6;

Pose pose(const std::array<double, 6> &row)
{
    return {row[0], row[1], row[2], row[3] * kDeg, row[4] * kDeg, row[5] * kDeg};
}

QString describe(const Pose &p)
{
    return QString("(%1, %2, %3 mm; %4, %5, %6 deg)")
        .arg(p.x, 0, 'g', 15)
        .arg(p.y, 0, 'g', 15)
        .arg(p.z, 0, 'g', 15)
        .arg(p.roll / kDeg, 0, 'g', 15)
        .arg(p.pitch / kDeg, 0, 'g', 15)
        .arg(p.yaw / kDeg, 0, 'g', 15);
}

//! Empty when `found` is `expected` to 1e-6 mm and 1e-6 deg, else what differs.
QString mismatch(const Pose &found, const Pose &expected)
{
    const double mm = std::max({std::abs(found.x - expected.x), std::abs(found.y - expected.y),
                                std::abs(found.z - expected.z)});
    const double deg =
        std::max({std::abs(found.roll - expected.roll), std::abs(found.pitch - expected.pitch),
                  std::abs(found.yaw - expected.yaw)}) /
        kDeg;
    if (mm <= kToleranceMm && deg <= kToleranceDeg)
        return {};
    return QString("%1 instead of %2 (%3 mm, %4 deg)")
        .arg(describe(found), describe(expected))
        .arg(mm)
        .arg(deg);
}

//! How far a length error of at most 1e-10 mm (the forward kinematics' tolerance) can move the
//! pose at `p`, by ||J^-1||_inf: the translation [mm] and the rotation [deg].
std::pair<double, double> poseErrorBound(const Geometry &g, const Pose &p)
{
    const Eigen::Matrix<double, 6, 6> inverse = lengthJacobian(g, p).inverse();
    const Eigen::Matrix<double, 6, 1> rows = inverse.cwiseAbs().rowwise().sum();
    const double tolerance = ForwardKinematicsOptions{}.lengthTolerance;
    return {tolerance * rows.head<3>().maxCoeff(), tolerance * rows.tail<3>().maxCoeff() / kDeg};
}

//! Plans `poses` (through the inverse kinematics), tracks the plan and checks every arrival:
//! the track's sample there and poseAt() there are the via point's pose.
void checkArrivals(const Geometry &g, const std::vector<Pose> &poses, PlanInput in,
                   const QString &name)
{
    in.viaPoints.clear();
    for (const Pose &p : poses)
        in.viaPoints.push_back(legLengths(g, p));
    const PlanResult r = plan(in);
    QVERIFY2(r.status == PlanStatus::Ok,
             qPrintable(name + ": " + QString::fromStdString(r.message)));
    const auto track = trackPoses(g, r.spline, poses.front(), kMaxStep);
    QVERIFY2(track, qPrintable(name + ": no track"));
    QCOMPARE(r.arrivalTimes.size(), poses.size());
    for (std::size_t v = 0; v < poses.size(); ++v) {
        const double t = r.arrivalTimes[v];
        const QString where = QString("%1, via point %2 at %3 s").arg(name).arg(v + 1).arg(t);
        // The argument at the top holds here: the length tolerance moves the pose by a
        // thousandth of the tolerance at most.
        const auto [boundMm, boundDeg] = poseErrorBound(g, poses[v]);
        QVERIFY2(
            boundMm < 1e-3 * kToleranceMm && boundDeg < 1e-3 * kToleranceDeg,
            qPrintable(where +
                       QString(": ill-conditioned (%1 mm, %2 deg)").arg(boundMm).arg(boundDeg)));
        const auto sample = std::lower_bound(track->times.begin(), track->times.end(), t);
        QVERIFY2(sample != track->times.end() && *sample == t,
                 qPrintable(where + ": the arrival is not a sample of the track"));
        const Pose &sampled = track->poses[std::size_t(sample - track->times.begin())];
        QString problem = mismatch(sampled, poses[v]);
        QVERIFY2(problem.isEmpty(), qPrintable(where + ", track sample: " + problem));
        const auto read = poseAt(*track, g, r.spline, t);
        QVERIFY2(read, qPrintable(where + ": no pose"));
        problem = mismatch(*read, poses[v]);
        QVERIFY2(problem.isEmpty(), qPrintable(where + ", poseAt: " + problem));
    }
}

//! A seeded workspace script: `count` poses drawn around home, each kept only when its inverse
//! kinematics lies within the stroke (5 mm to spare), so that the platform can reach it.
std::vector<Pose> randomReachablePoses(std::mt19937_64 &random, int count, const Geometry &g,
                                       const Limits &limits)
{
    std::uniform_real_distribution<double> xy(-60.0, 60.0), z(-40.0, 40.0), deg(-12.0, 12.0);
    std::vector<Pose> poses;
    while (int(poses.size()) < count) {
        const Pose p{xy(random),         xy(random),         z(random),
                     deg(random) * kDeg, deg(random) * kDeg, deg(random) * kDeg};
        const CylinderValues l = legLengths(g, p);
        if (std::all_of(l.begin(), l.end(), [&](double x) {
                return x > limits.strokeMin + 5.0 && x < limits.strokeMax - 5.0;
            }))
            poses.push_back(p);
    }
    return poses;
}

} // namespace

void TestPoseTrack::paperExampleArrivalsAreTheViaPoints()
{
    // Table 2's workspace poses (Table 3 is their inverse kinematics, rounded to 1 mm), planned
    // as the paper does: T = 8 s fixed, then under the weighted policy.
    const Geometry g = paper::geometry();
    std::vector<Pose> poses;
    for (const auto &row : paper::kTable2)
        poses.push_back(pose(row));
    PlanInput in = paper::table3Input();
    checkArrivals(g, poses, in, "paper, fixed 8 s");
    in.policy.kind = PolicyKind::Weighted;
    checkArrivals(g, poses, in, "paper, weighted");
}

void TestPoseTrack::randomWorkspaceScriptsArrivalsAreTheViaPoints()
{
    const Geometry g = paper::geometry();
    std::mt19937_64 random(20261216);
    std::uniform_int_distribution<int> count(2, 9);
    for (int k = 0; k < 25; ++k) {
        PlanInput in;
        in.policy.kind = PolicyKind::Weighted;
        const std::vector<Pose> poses = randomReachablePoses(random, count(random), g, in.limits);
        // Every third script holds at a via point: its arrival and departure are both knots.
        if (k % 3 == 2) {
            in.timing.resize(poses.size());
            in.timing[poses.size() / 2].hold = 1.5;
        }
        checkArrivals(g, poses, in, QString("script %1 (%2 via points)").arg(k).arg(poses.size()));
        if (QTest::currentTestFailed())
            return;
    }
}

void TestPoseTrack::trackTimes()
{
    const Geometry g = paper::geometry();
    PlanInput in = paper::table3Input();
    in.timing.resize(in.viaPoints.size());
    in.timing[2].hold = 1.0;
    in.policy.totalTime = 9.0;
    const PlanResult r = plan(in);
    QCOMPARE(r.status, PlanStatus::Ok);
    const auto track = trackPoses(g, r.spline, pose(paper::kTable2[0]), kMaxStep);
    QVERIFY(track);
    QCOMPARE(track->poses.size(), track->times.size());
    QCOMPARE(track->times.front(), 0.0);
    QCOMPARE(track->times.back(), r.totalTime);
    for (std::size_t k = 1; k < track->times.size(); ++k) {
        QVERIFY2(track->times[k] > track->times[k - 1], qPrintable(QString::number(k)));
        QVERIFY2(track->times[k] - track->times[k - 1] <= kMaxStep * (1.0 + 1e-12),
                 qPrintable(QString("gap %1 s at %2 s")
                                .arg(track->times[k] - track->times[k - 1])
                                .arg(track->times[k])));
    }
    // Every knot, virtual ones and the hold's ends included, is a sample.
    for (double knot : r.spline.knots())
        QVERIFY2(std::binary_search(track->times.begin(), track->times.end(), knot),
                 qPrintable(QString::number(knot)));
    // Not far more samples than the step asks for: about T / maxStep plus one per knot.
    QCOMPARE_LE(double(track->times.size()),
                r.totalTime / kMaxStep + double(r.spline.knots().size()) + 1.0);
    // An empty spline has an empty track.
    const auto none = trackPoses(g, JointSpline{}, Pose{}, kMaxStep);
    QVERIFY(none && none->empty());
    QVERIFY(!poseAt(*none, g, JointSpline{}, 0.0));
}

void TestPoseTrack::poseAtBetweenSamplesIsExact()
{
    // Between samples, and outside the track (clamped), poseAt is the forward kinematics of the
    // lengths there: its inverse kinematics gives the spline's lengths back.
    const Geometry g = paper::geometry();
    const PlanResult r = plan(paper::table3Input());
    QCOMPARE(r.status, PlanStatus::Ok);
    const auto track = trackPoses(g, r.spline, Pose{}, 0.25);
    QVERIFY(track);
    for (double t : {-1.0, 0.013, 1.2345, 3.99, 7.777, 8.0, 12.0}) {
        const auto p = poseAt(*track, g, r.spline, t);
        QVERIFY(p);
        const CylinderValues expected = r.spline.evaluate(std::clamp(t, 0.0, r.totalTime)).position;
        const CylinderValues found = legLengths(g, *p);
        for (int i = 0; i < kCylinders; ++i)
            QVERIFY2(std::abs(found[i] - expected[i]) <= 1e-10,
                     qPrintable(QString("t = %1 s, cylinder %2: %3 vs %4 mm")
                                    .arg(t)
                                    .arg(i + 1)
                                    .arg(found[i], 0, 'g', 15)
                                    .arg(expected[i], 0, 'g', 15)));
    }
}

void TestPoseTrack::followPosesNamesTheFirstUnreachableLengths()
{
    const Geometry g = paper::geometry();
    std::vector<CylinderValues> lengths;
    for (const auto &row : paper::kTable2)
        lengths.push_back(legLengths(g, pose(row)));
    const auto all = followPoses(g, lengths, Pose{});
    QVERIFY(all);
    QCOMPARE(all->size(), lengths.size());
    for (std::size_t k = 0; k < lengths.size(); ++k)
        QVERIFY2(mismatch((*all)[k], pose(paper::kTable2[k])).isEmpty(),
                 qPrintable(QString::number(k)));
    // Lengths no pose reaches at index 3 (one leg 5 m longer) and again at 4: 3 is named.
    lengths[3][2] += 5000.0;
    lengths[4][0] += 5000.0;
    std::size_t failedAt = 99;
    QVERIFY(!followPoses(g, lengths, Pose{}, &failedAt));
    QCOMPARE(failedAt, std::size_t{3});
}

void TestPoseTrack::trackPosesNamesTheTimeItFails()
{
    // A spline through lengths no pose reaches at its third via point: the track fails at a
    // sample on the way there, after the start, no later than that via point's knot.
    const Geometry g = paper::geometry();
    std::vector<CylinderValues> via = {legLengths(g, Pose{}),
                                       legLengths(g, pose(paper::kTable2[1])),
                                       legLengths(g, pose(paper::kTable2[2]))};
    via[2][1] += 5000.0;
    const auto spline = buildSpline(via, midpointKnotIntervals({2.0, 2.0}), Boundary{});
    QVERIFY(spline);
    double failedAt = -1.0;
    QVERIFY(!trackPoses(g, *spline, Pose{}, kMaxStep, &failedAt));
    const double arrival = spline->arrivalTimes()[2];
    QVERIFY2(failedAt > 0.0 && failedAt <= arrival,
             qPrintable(QString("%1 s (via point 3 at %2 s)").arg(failedAt).arg(arrival)));
}

void TestPoseTrack::cancelStops()
{
    const Geometry g = paper::geometry();
    const PlanResult r = plan(paper::table3Input());
    QCOMPARE(r.status, PlanStatus::Ok);
    std::atomic<bool> cancel{true};
    double failedTime = -1.0;
    QVERIFY(!trackPoses(g, r.spline, Pose{}, kMaxStep, &failedTime, &cancel));
    QCOMPARE(failedTime, -1.0); // a cancel is not a failure: the time stays untouched
    const std::vector<CylinderValues> lengths(10, legLengths(g, Pose{}));
    std::size_t failedAt = 99;
    QVERIFY(!followPoses(g, lengths, Pose{}, &failedAt, &cancel));
    QCOMPARE(failedAt, std::size_t{99});
    cancel = false;
    QVERIFY(trackPoses(g, r.spline, Pose{}, kMaxStep, &failedTime, &cancel));
    QVERIFY(followPoses(g, lengths, Pose{}, &failedAt, &cancel));
}

QTEST_APPLESS_MAIN(TestPoseTrack)
#include "tst_pose_track.moc"
