// The paper's example (section 6), as corrected in shared/spec/paper-data.json: Table 2's
// workspace via points and Table 3 with rows = via points, columns = cylinders.
#pragma once

#include "planner/kinematics.h"
#include "planner/types.h"

#include <array>
#include <vector>

namespace paper {

//! x, y, z [mm], then roll, pitch, yaw [deg] (Table 2's alpha, beta, gamma).
inline const std::vector<std::array<double, 6>> kTable2 = {
    {0, 0, 0, 0, 0, 0},       {15, 20, 15, 4, 5, 12},  {25, 31, 42, 7, 8, 6},
    {40, 60, 30, 15, 14, 13}, {50, 40, 40, 8, 12, 16}, {25, 67, 20, 16, 15, 14}};

inline const std::vector<bs::planner::CylinderValues> kTable3 = {
    {657, 657, 657, 657, 657, 657}, {712, 634, 725, 657, 715, 585}, {702, 685, 729, 716, 701, 601},
    {724, 682, 760, 727, 711, 527}, {722, 660, 779, 711, 754, 541}, {733, 665, 755, 722, 699, 524}};

inline constexpr double kReportedJerkOrdinary = 7.52e5; //!< mm^2/s^5
inline constexpr double kReportedJerkOptimal = 4.89e5;  //!< mm^2/s^5
inline constexpr double kTotalTime = 8.0;               //!< s

//! The recovered semi-regular geometry (paper-data.json recovered_geometry).
inline bs::planner::Geometry geometry()
{
    return bs::planner::Geometry::semiRegular(656.0, 328.0, 450.0, 5.237, 10.686);
}

inline bs::planner::PlanInput table3Input()
{
    bs::planner::PlanInput in;
    in.viaPoints = kTable3;
    in.policy.kind = bs::planner::PolicyKind::Fixed;
    in.policy.totalTime = kTotalTime;
    return in;
}

} // namespace paper
