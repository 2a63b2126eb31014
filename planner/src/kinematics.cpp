#include "planner/kinematics.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace bs::planner {

namespace {
double radians(double degrees)
{
    return degrees * std::numbers::pi / 180.0;
}
} // namespace

Geometry Geometry::semiRegular(double baseRadius, double platformRadius, double homeHeight,
                               double baseHalfSpacingDeg, double platformHalfSpacingDeg)
{
    const double d = baseHalfSpacingDeg;
    const double e = platformHalfSpacingDeg;
    const std::array<double, kCylinders> baseAngles{d, 120 - d, 120 + d, 240 - d, 240 + d, 360 - d};
    const std::array<double, kCylinders> platformAngles{60 - e,  60 + e,  180 - e,
                                                        180 + e, 300 - e, 300 + e};
    Geometry g;
    for (int i = 0; i < kCylinders; ++i) {
        const double b = radians(baseAngles[i]);
        const double p = radians(platformAngles[i]);
        g.baseJoints[i] = {baseRadius * std::cos(b), baseRadius * std::sin(b), 0.0};
        g.platformJoints[i] = {platformRadius * std::cos(p), platformRadius * std::sin(p), 0.0};
    }
    g.homeHeight = homeHeight;
    return g;
}

std::string Geometry::validate() const
{
    auto finite = [](const Eigen::Vector3d &v) { return v.allFinite(); };
    for (int i = 0; i < kCylinders; ++i) {
        if (!finite(baseJoints[i]) || !finite(platformJoints[i])) {
            std::ostringstream s;
            s << "hinge point of cylinder " << i + 1 << " is not a finite number";
            return s.str();
        }
    }
    if (!std::isfinite(homeHeight) || homeHeight <= 0.0) {
        std::ostringstream s;
        s << "home height must be a positive number of mm, got " << homeHeight;
        return s.str();
    }
    // Legs must have a length at home: a zero leg has no direction for eq. (7).
    const auto lengths = legLengths(*this, Pose{});
    for (int i = 0; i < kCylinders; ++i) {
        if (!(lengths[i] > 1e-6)) {
            std::ostringstream s;
            s << "cylinder " << i + 1 << " has zero length at the home pose";
            return s.str();
        }
    }
    return {};
}

Eigen::Matrix3d rotation(const Pose &pose)
{
    using Eigen::AngleAxisd;
    using Eigen::Vector3d;
    return (AngleAxisd(pose.yaw, Vector3d::UnitZ()) * AngleAxisd(pose.pitch, Vector3d::UnitY()) *
            AngleAxisd(pose.roll, Vector3d::UnitX()))
        .toRotationMatrix();
}

std::array<Eigen::Vector3d, kCylinders> legVectors(const Geometry &geometry, const Pose &pose)
{
    const Eigen::Matrix3d r = rotation(pose);
    // eq. (1): P = P0 + T, translations in the base frame.
    const Eigen::Vector3d origin(pose.x, pose.y, geometry.homeHeight + pose.z);
    std::array<Eigen::Vector3d, kCylinders> legs;
    for (int i = 0; i < kCylinders; ++i)
        legs[i] = origin + r * geometry.platformJoints[i] - geometry.baseJoints[i]; // eq. (3)
    return legs;
}

CylinderValues legLengths(const Geometry &geometry, const Pose &pose)
{
    const auto legs = legVectors(geometry, pose);
    CylinderValues lengths;
    for (int i = 0; i < kCylinders; ++i)
        lengths[i] = legs[i].norm(); // eq. (4)
    return lengths;
}

CylinderValues legSpeeds(const Geometry &geometry, const Pose &pose, const Twist &twist)
{
    const Eigen::Matrix3d r = rotation(pose);
    const auto legs = legVectors(geometry, pose);
    CylinderValues speeds;
    for (int i = 0; i < kCylinders; ++i) {
        const Eigen::Vector3d hingeVelocity =
            twist.velocity + twist.omega.cross(r * geometry.platformJoints[i]); // eq. (6)
        speeds[i] = legs[i].normalized().dot(hingeVelocity);                    // eq. (7)
    }
    return speeds;
}

} // namespace bs::planner
