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
    auto inStroke = [&](const bs::planner::Pose &q) {
        const auto l = bs::planner::legLengths(g, q);
        return std::all_of(l.begin(), l.end(), [](double x) { return x > 505.0 && x < 795.0; });
    };
    for (int i = 0; i < viaPoints; ++i) {
        out.push_back(bs::planner::legLengths(g, p));
        // A step that would leave the stroke (with 5 mm to spare) is drawn again, smaller.
        for (int attempt = 0; attempt < 50; ++attempt) {
            const double shrink = 1.0 / (1.0 + attempt / 10.0);
            bs::planner::Pose next = p;
            step(next.x, shrink * stepMm, 50.0);
            step(next.y, shrink * stepMm, 50.0);
            step(next.z, shrink * 0.75 * stepMm, 40.0);
            step(next.roll, shrink * stepDeg * rad, 10.0 * rad);
            step(next.pitch, shrink * stepDeg * rad, 10.0 * rad);
            step(next.yaw, shrink * stepDeg * rad, 10.0 * rad);
            if (inStroke(next)) {
                p = next;
                break;
            }
        }
    }
    return out;
}

} // namespace testing_support
