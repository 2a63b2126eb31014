// Forward kinematics of the Stewart platform: the pose whose six leg lengths are given, by
// Newton's method on the inverse kinematics of kinematics.h (eq. (1)-(4)).
#pragma once

#include "planner/kinematics.h"
#include "planner/spline.h"
#include "planner/types.h"

#include <atomic>
#include <optional>
#include <span>
#include <vector>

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

//! Follows a motion: the pose at each of `lengths` in turn, Newton's method from the previous
//! pose (the first from `start`), so that the branch of the forward kinematics never jumps.
//! nullopt at the first set of lengths with no nearby pose (its index in `failedAt`) or when
//! `cancel` becomes true (`failedAt` then stays untouched).
std::optional<std::vector<Pose>> followPoses(const Geometry &geometry,
                                             std::span<const CylinderValues> lengths,
                                             const Pose &start, std::size_t *failedAt = nullptr,
                                             const std::atomic<bool> *cancel = nullptr);

//! The platform pose along a planned motion, sampled: at every knot of the spline (so that a
//! via point's arrival is a sample) and at most `maxStep` apart between them.
struct PoseTrack
{
    std::vector<double> times; //!< ascending, the first 0, the last the spline's total time [s]
    std::vector<Pose> poses;   //!< one per time

    bool empty() const { return times.empty(); }
};

//! The pose track of `spline` by followPoses() from `start` (the pose of the first via point of
//! a workspace project, else home). nullopt where the forward kinematics fails (the time in
//! `failedAt`) or when `cancel` becomes true.
std::optional<PoseTrack> trackPoses(const Geometry &geometry, const JointSpline &spline,
                                    const Pose &start, double maxStep, double *failedAt = nullptr,
                                    const std::atomic<bool> *cancel = nullptr);

//! The pose at time t (clamped to the track), exact: the forward kinematics of spline(t) from the
//! track's sample at or before t. nullopt for an empty track or where Newton's method fails.
std::optional<Pose> poseAt(const PoseTrack &track, const Geometry &geometry,
                           const JointSpline &spline, double t);

//! d L_i / d (x, y, z, roll, pitch, yaw), row i = cylinder i [mm/mm, mm/rad].
Eigen::Matrix<double, kCylinders, 6> lengthJacobian(const Geometry &geometry, const Pose &pose);

} // namespace bs::planner
