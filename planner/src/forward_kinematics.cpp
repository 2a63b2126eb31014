#include "planner/forward_kinematics.h"

#include <Eigen/LU>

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

} // namespace bs::planner
