// Independent check of a finished spline: recomputes every limit in closed form from the cubic
// coefficients, without using the optimiser's constraint code.
#pragma once

#include "planner/spline.h"
#include "planner/types.h"

#include <vector>

namespace bs::planner {

//! Relative tolerance of the verification: values are accepted up to limit * (1 + kVerifyRelTol).
//! It only absorbs the rounding of evaluating cubics of ~1e3 mm (about 1e-13 relative);
//! the optimiser aims 1e-6 inside every limit, so a real excess is never hidden by it.
inline constexpr double kVerifyRelTol = 1e-9;

struct Verification
{
    bool ok = false;
    std::vector<Violation> violations; //!< every violation found, worst relative excess first
    double worstExcess = 0.0;          //!< largest relative excess over a limit (0 when ok)
    CylinderValues maxVelocity{};      //!< [mm/s]
    CylinderValues maxAcceleration{};  //!< [mm/s^2]
    CylinderValues minPosition{};      //!< [mm]
    CylinderValues maxPosition{};      //!< [mm]
};

//! Checks interpolation of the via points, C2 continuity, the boundary conditions, the stroke over
//! the whole motion, |v| <= VC at piece ends and interior extrema (eq. (17)-(18)) and
//! |a| <= AC at every knot (eq. (19)).
Verification verify(const JointSpline &spline, const std::vector<CylinderValues> &viaPoints,
                    const Limits &limits, const Boundary &boundary);

//! All of the above and the timing of `input` (planner/timing.h), from the knots alone: every
//! pinned arrival met to 1e-9 s, every hold at its via point and as long as asked (the hold
//! pieces themselves are checked still above), every interval within its bounds, and under a
//! fixed or equal policy the total time.
Verification verify(const JointSpline &spline, const PlanInput &input);

} // namespace bs::planner
