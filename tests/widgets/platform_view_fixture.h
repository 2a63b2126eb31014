// Motions for the 3D view's tests: one move from home to a pose and back to rest, on the
// paper's geometry (tests/planner/paper_data.h).
#pragma once

#include "paper_data.h"
#include "planner/kinematics.h"
#include "planner/spline.h"

#include <memory>
#include <numbers>

namespace view_fixture {

//! From home (t = 0) to `to` (t = seconds), at rest at both ends.
inline std::shared_ptr<const bs::planner::JointSpline> move(const bs::planner::Pose &to,
                                                            double seconds)
{
    const auto g = paper::geometry();
    const std::vector<bs::planner::CylinderValues> via = {
        bs::planner::legLengths(g, bs::planner::Pose{}), bs::planner::legLengths(g, to)};
    const auto spline =
        bs::planner::buildSpline(via, bs::planner::midpointKnotIntervals({seconds}), {});
    return spline ? std::make_shared<const bs::planner::JointSpline>(*spline) : nullptr;
}

inline double deg(double degrees)
{
    return degrees * std::numbers::pi / 180.0;
}

} // namespace view_fixture
