// Forward kinematics of the Stewart platform: the pose whose six leg lengths are given, by
// Newton's method on the inverse kinematics of kinematics.h (eq. (1)-(4)).
#pragma once

#include "planner/kinematics.h"
#include "planner/types.h"

#include <optional>

namespace bs::planner {

struct ForwardKinematicsOptions
{
    int maxIterations = 50;         //!< Newton steps before giving up
    double lengthTolerance = 1e-10; //!< largest |L_i(pose) - L_i| accepted [mm]
};

//! The pose near `start` whose leg lengths are `lengths` [mm], or nullopt when Newton's method
//! does not converge (a singular configuration, lengths no pose can reach, or a start too far
//! away). A Stewart platform has several poses for the same lengths: the one returned is the one
//! Newton's method reaches from `start`, so pass the previous sample's pose when following a
//! motion. `iterations` receives the number of Newton steps taken.
std::optional<Pose> forwardKinematics(const Geometry &geometry, const CylinderValues &lengths,
                                      const Pose &start,
                                      const ForwardKinematicsOptions &options = {},
                                      int *iterations = nullptr);

//! d L_i / d (x, y, z, roll, pitch, yaw), row i = cylinder i [mm/mm, mm/rad].
Eigen::Matrix<double, kCylinders, 6> lengthJacobian(const Geometry &geometry, const Pose &pose);

} // namespace bs::planner
