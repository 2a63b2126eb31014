#include "planner/forward_kinematics.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace bs::planner {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d &v)
{
    Eigen::Matrix3d m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}

} // namespace

Eigen::Matrix<double, kCylinders, 6> lengthJacobian(const Geometry &geometry, const Pose &pose)
{
    using Eigen::AngleAxisd;
    using Eigen::Matrix3d;
    using Eigen::Vector3d;
    const Matrix3d rz = AngleAxisd(pose.yaw, Vector3d::UnitZ()).toRotationMatrix();
    const Matrix3d ry = AngleAxisd(pose.pitch, Vector3d::UnitY()).toRotationMatrix();
    const Matrix3d rx = AngleAxisd(pose.roll, Vector3d::UnitX()).toRotationMatrix();
    const Matrix3d r = rz * ry * rx;
    // R = Rz Ry Rx: each factor's derivative is [axis]x times the factor.
    const Matrix3d dRoll = r * skew(Vector3d::UnitX());
    const Matrix3d dPitch = rz * skew(Vector3d::UnitY()) * ry * rx;
    const Matrix3d dYaw = skew(Vector3d::UnitZ()) * r;
    const auto legs = legVectors(geometry, pose);
    Eigen::Matrix<double, kCylinders, 6> j;
    for (int i = 0; i < kCylinders; ++i) {
        const Vector3d u = legs[i].normalized(); // dL/dL_vec, eq. (7)
        const Vector3d &p = geometry.platformJoints[i];
        j.row(i) << u.x(), u.y(), u.z(), u.dot(dRoll * p), u.dot(dPitch * p), u.dot(dYaw * p);
    }
    return j;
}

std::optional<Pose> forwardKinematics(const Geometry &geometry, const CylinderValues &lengths,
                                      const Pose &start, const ForwardKinematicsOptions &options,
                                      int *iterations)
{
    using Vector6 = Eigen::Matrix<double, 6, 1>;
    Vector6 x;
    x << start.x, start.y, start.z, start.roll, start.pitch, start.yaw;
    auto pose = [](const Vector6 &v) { return Pose{v[0], v[1], v[2], v[3], v[4], v[5]}; };
    for (int k = 0; k <= options.maxIterations; ++k) {
        const Pose current = pose(x);
        const CylinderValues now = legLengths(geometry, current);
        Vector6 residual;
        double worst = 0.0;
        for (int i = 0; i < kCylinders; ++i) {
            residual[i] = lengths[i] - now[i];
            worst = std::max(worst, std::abs(residual[i]));
        }
        if (!std::isfinite(worst))
            return std::nullopt;
        if (worst <= options.lengthTolerance) {
            if (iterations)
                *iterations = k;
            return current;
        }
        if (k == options.maxIterations)
            break;
        const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(lengthJacobian(geometry, current));
        if (!lu.isInvertible())
            return std::nullopt; // a singular configuration: no unique nearby pose
        x += lu.solve(residual);
    }
    return std::nullopt;
}

std::optional<std::vector<Pose>> followPoses(const Geometry &geometry,
                                             std::span<const CylinderValues> lengths,
                                             const Pose &start, std::size_t *failedAt,
                                             const std::atomic<bool> *cancel)
{
    std::vector<Pose> poses;
    poses.reserve(lengths.size());
    Pose previous = start;
    for (std::size_t k = 0; k < lengths.size(); ++k) {
        if (cancel && cancel->load(std::memory_order_relaxed))
            return std::nullopt;
        const auto pose = forwardKinematics(geometry, lengths[k], previous);
        if (!pose) {
            if (failedAt)
                *failedAt = k;
            return std::nullopt;
        }
        poses.push_back(*pose);
        previous = *pose;
    }
    return poses;
}

std::optional<PoseTrack> trackPoses(const Geometry &geometry, const JointSpline &spline,
                                    const Pose &start, double maxStep, double *failedAt,
                                    const std::atomic<bool> *cancel)
{
    PoseTrack track;
    if (spline.empty() || !(maxStep > 0.0))
        return track;
    // Every knot is a sample (a via point's arrival among them, at exactly the time
    // arrivalTimes() gives), with as few equal steps between two knots as keep them at most
    // maxStep apart. Knot times are the track's: a spline starts at 0.
    const std::vector<double> &knots = spline.knots();
    track.times.push_back(knots.front());
    for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
        const double h = knots[i + 1] - knots[i];
        const auto steps = std::max<std::size_t>(1, std::size_t(std::ceil(h / maxStep)));
        for (std::size_t s = 1; s < steps; ++s)
            track.times.push_back(knots[i] + h * double(s) / double(steps));
        track.times.push_back(knots[i + 1]);
    }
    std::vector<CylinderValues> lengths;
    lengths.reserve(track.times.size());
    for (double t : track.times)
        lengths.push_back(spline.evaluate(t).position);
    std::size_t failed = 0;
    auto poses = followPoses(geometry, lengths, start, &failed, cancel);
    if (!poses) {
        if (failedAt && !(cancel && cancel->load(std::memory_order_relaxed)))
            *failedAt = track.times[failed];
        return std::nullopt;
    }
    track.poses = std::move(*poses);
    return track;
}

std::optional<Pose> poseAt(const PoseTrack &track, const Geometry &geometry,
                           const JointSpline &spline, double t)
{
    if (track.empty() || spline.empty())
        return std::nullopt;
    t = std::clamp(t, track.times.front(), track.times.back());
    // The sample at or before t: Newton's method from there stays on the track's branch.
    const auto after = std::upper_bound(track.times.begin(), track.times.end(), t);
    const auto k = std::size_t(std::max<std::ptrdiff_t>(0, after - track.times.begin() - 1));
    return forwardKinematics(geometry, spline.evaluate(t).position, track.poses[k]);
}

} // namespace bs::planner
