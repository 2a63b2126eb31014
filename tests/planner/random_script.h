// Seeded random motion scripts: a bounded random walk of workspace poses through the inverse
// kinematics of the G-Balance geometry, the kind of input a recording or an earthquake gives.
#pragma once

#include "planner/kinematics.h"
#include "planner/types.h"

#include <algorithm>
#include <numbers>
#include <random>
#include <vector>

namespace testing_support {

inline std::vector<bs::planner::CylinderValues>
randomScript(int viaPoints, unsigned seed, double stepMm = 20.0, double stepDeg = 3.0)
{
    const auto g = bs::planner::Geometry::semiRegular(656.0, 328.0, 450.0, 5.237, 10.686);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double rad = std::numbers::pi / 180.0;
    bs::planner::Pose p;
    std::vector<bs::planner::CylinderValues> out;
    auto step = [&](double &v, double s, double lim) { v = std::clamp(v + s * u(rng), -lim, lim); };
    for (int i = 0; i < viaPoints; ++i) {
        out.push_back(bs::planner::legLengths(g, p));
        step(p.x, stepMm, 50.0);
        step(p.y, stepMm, 50.0);
        step(p.z, 0.75 * stepMm, 40.0);
        step(p.roll, stepDeg * rad, 10.0 * rad);
        step(p.pitch, stepDeg * rad, 10.0 * rad);
        step(p.yaw, stepDeg * rad, 10.0 * rad);
    }
    return out;
}

} // namespace testing_support
