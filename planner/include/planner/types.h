// Values in, values out: the planner's input and result types.
// Units inside the planner are mm, s and rad; conversion to degrees happens at the file and
// screen edges (model, widgets).
#pragma once

#include "planner/timing.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace bs::planner {

//! The G-Balance platform has six electric cylinders.
inline constexpr int kCylinders = 6;

//! One value per cylinder, in cylinder order 1..6 (index 0..5).
using CylinderValues = std::array<double, kCylinders>;

inline CylinderValues uniform(double value)
{
    CylinderValues v;
    v.fill(value);
    return v;
}

//! Kinematic limits of the cylinders (eq. (16), (21) and the stroke).
struct Limits
{
    double strokeMin = 500.0;                     //!< shortest cylinder length [mm]
    double strokeMax = 800.0;                     //!< longest cylinder length [mm]
    CylinderValues velocity = uniform(100.0);     //!< VC_j, largest |speed| [mm/s]
    CylinderValues acceleration = uniform(400.0); //!< AC_j, largest |acceleration| [mm/s^2]
    CylinderValues minSpeed = uniform(10.0);      //!< LC_j, for the min_speed policy [mm/s]

    bool operator==(const Limits &) const = default;
};

//! Velocity and acceleration of every cylinder at the start and end of the motion (eq. (10)).
struct Boundary
{
    CylinderValues startVelocity{};     //!< v_0 [mm/s]
    CylinderValues endVelocity{};       //!< v_n [mm/s]
    CylinderValues startAcceleration{}; //!< a_0 [mm/s^2]
    CylinderValues endAcceleration{};   //!< a_n [mm/s^2]

    bool operator==(const Boundary &) const = default;
};

enum class PolicyKind
{
    Fixed,    //!< sum of intervals = T, eq. (22), checked against T_min, eq. (23)
    Weighted, //!< minimise alpha * T + beta * J, eq. (20)
    MinSpeed, //!< lower speed bound LC, eq. (21): caps every interval
    Equal,    //!< the paper's ordinary cubic spline: equal intervals summing to T, not optimised
};

struct TimePolicy
{
    PolicyKind kind = PolicyKind::Fixed;
    double totalTime = 0.0;   //!< T for Fixed and Equal [s]
    double timeWeight = 1.0;  //!< alpha for Weighted [1/s]
    double jerkWeight = 1e-5; //!< beta for Weighted [s^5/mm^2]; alpha*T + beta*J is dimensionless

    bool operator==(const TimePolicy &) const = default;
};

enum class VirtualKnots
{
    Midpoint,  //!< the paper's choice, eq. (9): each virtual knot in the middle of its interval
    Optimized, //!< the virtual knots' placement is a decision variable too
};

struct SolverOptions
{
    int maxEvaluations = 3000; //!< per SLSQP run
    double tolerance = 1e-9;   //!< relative tolerance on the (scaled) objective and variables
    //! Above this many decision variables the planner optimises in overlapping windows.
    int windowThreshold = 60;
    int windowSize = 24;   //!< real intervals optimised together in one window
    int windowMargin = 8;  //!< knots beyond a window whose accelerations are re-solved with it
    int windowSweeps = 12; //!< at most this many passes of (coarse, windowed) refinement
    //! Above windowThreshold, first try Newton's method on the whole problem (fixed and weighted
    //! policies without interval bounds); its plan is kept when it keeps every limit.
    bool newton = true;
    bool searchMinFeasibleTime = true; //!< on an infeasible fixed-T plan, look for the smallest T
    //! On an infeasible plan with pins, look for the earliest arrival each unmet pin allows (one
    //! probe series per pin: a session's pinned samples skip it).
    bool findUnmetPins = true;
};

//! Everything the planner needs: joint-space via points (after inverse kinematics), limits,
//! boundary conditions and the time policy.
struct PlanInput
{
    std::vector<CylinderValues> viaPoints; //!< L[i][j]: via point i, cylinder j [mm]
    Limits limits;
    Boundary boundary;
    TimePolicy policy;
    //! Empty, or one per via point: pins, holds and interval bounds (planner/timing.h). Under
    //! Fixed and Equal, `policy.totalTime` is the whole motion: intervals plus holds.
    std::vector<ViaPointTiming> timing;
    VirtualKnots virtualKnots = VirtualKnots::Midpoint;
    SolverOptions solver;
};

enum class PlanStatus
{
    Ok,         //!< a plan that the independent verification passed
    Infeasible, //!< no plan within the limits was found; violations say where
    InputError, //!< the input cannot be planned (message says why)
    Cancelled,  //!< stopped through the cancel flag
};

enum class Quantity
{
    Position,
    Velocity,
    Acceleration,
    Interpolation,
    Continuity,
    Boundary,
    Timing //!< a pin, a hold or an interval bound not kept (value found, limit asked) [s]
};

//! One broken limit: which cylinder (0-based), when, what, and by how much.
struct Violation
{
    int cylinder = 0;
    double time = 0.0; //!< [s]
    Quantity quantity = Quantity::Velocity;
    double value = 0.0; //!< the value found [mm, mm/s or mm/s^2]
    double limit = 0.0; //!< the limit it breaks, same unit
};

const char *toString(PolicyKind kind);
const char *toString(PlanStatus status);
const char *toString(Quantity quantity);
const char *toString(VirtualKnots knots);
bool policyFromString(const std::string &text, PolicyKind &kind);

} // namespace bs::planner
