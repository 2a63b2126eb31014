// The optimal-jerk planner, section 4 of the paper: time policies, SQP, verification.
#pragma once

#include "planner/spline.h"
#include "planner/types.h"

#include <atomic>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace bs::planner {

//! The phase a plan is in. A run passes through them in this order and never goes back; a run
//! may skip one (a plan that converges at once is never refined, a feasible one is not searched).
enum class PlanStage
{
    FirstSolve,         //!< the first optimisation of the whole motion (or its first sweep)
    Refining,           //!< restarts, further sweeps and fallbacks after the first solve
    ShortestTimeSearch, //!< probes of other total times: shortestFeasibleTime()
};

//! Reported during optimisation, at most once per objective evaluation.
struct Progress
{
    PlanStage stage = PlanStage::FirstSolve;
    int evaluation = 0;          //!< objective evaluations so far, all stages: never decreases
    double fraction = 0.0;       //!< estimated share of the run done, 0..1: never decreases
    double objective = 0.0;      //!< current objective (jerk [mm^2/s^5] or weighted sum)
    double worstViolation = 0.0; //!< largest relative limit excess of the iterate (0 when within)
    //! Builds the current iterate; costs one spline solve, so call it only to draw it. For a
    //! fixed total time it is scaled in time onto T, so that it spans the planned time even
    //! where a solver's step has not met the sum yet. Lifetime: it refers to the planner's
    //! working state, so it may be called only during the callback (copy the spline it returns,
    //! never the function). Empty during the shortest-time search, whose probes plan other
    //! total times than the one asked for.
    std::function<JointSpline()> iterate;
};
using ProgressCallback = std::function<void(const Progress &)>;

//! Why an input cannot be planned, as data, so that the program's edge can word it in the
//! user's language (model/messages.h describeInputError); `message` is the English wording.
struct InputError
{
    enum Code
    {
        None,
        TooFewViaPoints,       //!< value = number of via points
        StrokeOrder,           //!< value = stroke min, limit = stroke max [mm]
        VelocityLimit,         //!< cylinder, value [mm/s]
        AccelerationLimit,     //!< cylinder, value [mm/s^2]
        MinSpeed,              //!< cylinder, value [mm/s]
        StartVelocity,         //!< cylinder, value, limit [mm/s]
        EndVelocity,           //!< cylinder, value, limit [mm/s]
        StartAcceleration,     //!< cylinder, value, limit [mm/s^2]
        EndAcceleration,       //!< cylinder, value, limit [mm/s^2]
        ViaPointNotFinite,     //!< viaPoint
        ViaPointOutsideStroke, //!< viaPoint, cylinder, value = length, limit = min, other = max
        TotalTimeNotPositive,  //!< value [s]
        TotalTimeBelowMinimum, //!< value = T, limit = T_min [s], cylinder sets T_min
        NegativeWeights,       //!< value = time weight, limit = jerk weight
        BothWeightsZero,
        TimeWeightZero,
        NoMotion,
        Dwell, //!< viaPoint and viaPoint + 1 are the same
        // Timing (planner/timing.h). viaPoint is the via point the timing belongs to.
        TimingCount,     //!< value = timing entries, limit = via points
        ArrivalNotValid, //!< value = the pin [s]: not finite, negative, or not 0 on the first
        PinOrder,        //!< value = the pin, limit = the earlier pin at otherViaPoint [s]
        PinBeforeVelocityBound, //!< value = the pin, limit = the earliest the velocity limits
                                //!< allow (eq. (23) from the pin or start before), cylinder sets it
        PinAfterTotalTime,      //!< value = the pin, limit = T (Fixed, Equal) [s]
        PinOnEqual,             //!< the Equal policy does not optimise times: no pins or bounds
        HoldNotValid,           //!< value = the hold [s]: negative or not finite
        HoldWhileMoving,        //!< hold on the first or last via point whose boundary velocity or
                                //!< acceleration is not zero: cylinder, value
        HoldsExceedTotalTime,   //!< value = sum of holds, limit = T [s]
        IntervalBoundNotValid,  //!< value = the bound [s]: negative, not finite, or on the last
        IntervalBoundsOrder,    //!< value = min, limit = max [s]
        MinIntervalAboveSpeedCap, //!< min_speed: value = min interval, limit = the cap of eq. (21)
        PinsAndIntervalBounds,    //!< between pins at otherViaPoint and viaPoint: value = the time
                                  //!< between them, limit = the sum of the bounds it breaks [s]
        LastPinNotTotalTime, //!< fixed/equal: the last via point pinned at value, but the total
                             //!< time reaches it at limit (T less its hold) [s]
    };
    Code code = None;
    int viaPoint = 0;      //!< counted from 1 (0: none)
    int cylinder = 0;      //!< counted from 1 (0: none)
    int otherViaPoint = 0; //!< a second via point the error names, counted from 1 (0: none)
    double value = 0.0, limit = 0.0, other = 0.0;
    std::string message; //!< one English line naming the field, via point, cylinder and value

    explicit operator bool() const { return code != None; }
};

struct PlanResult
{
    PlanStatus status = PlanStatus::InputError;
    std::string message;   //!< why, when not Ok, in English (for logs): model/messages.h words it
    InputError inputError; //!< set whenever status is InputError
    PolicyKind policy = PolicyKind::Fixed;
    JointSpline spline;                //!< the plan (also when infeasible, for display)
    std::vector<double> realIntervals; //!< intervals between consecutive via points [s]
    //! When each via point is reached, one per via point (its hold, if any, starts then) [s].
    std::vector<double> arrivalTimes;
    std::vector<Hold> holds; //!< the still stretches, in time order
    //! When infeasible because of pins: each pin the limits do not allow, with the earliest
    //! arrival that they do.
    std::vector<UnmetPin> unmetPins;
    double totalTime = 0.0;    //!< [s], holds included
    double tMin = 0.0;         //!< eq. (23) [s], moving time only (holds not included)
    int tMinCylinder = 0;      //!< the cylinder that sets T_min (0-based)
    double jerk = 0.0;         //!< eq. (15) [mm^2/s^5]
    double baselineJerk = 0.0; //!< the Equal plan of the same total time [mm^2/s^5]
    bool baselineFeasible = false;
    JointSpline baseline;              //!< the Equal plan of the same total time
    CylinderValues maxVelocity{};      //!< largest |v| per cylinder over the plan [mm/s]
    CylinderValues maxAcceleration{};  //!< largest |a| per cylinder over the plan [mm/s^2]
    std::vector<Violation> violations; //!< empty when Ok
    //! When a fixed-T plan is infeasible: the smallest total time for which one was found [s].
    double minFeasibleTime = std::numeric_limits<double>::quiet_NaN();
    int evaluations = 0;  //!< objective evaluations, all stages
    double solveMs = 0.0; //!< wall time of plan() [ms]
    //! What produced the plan, e.g. "SLSQP", "SLSQP (windowed)", "Newton (banded Hessian)".
    std::string algorithm;
    //! The windowed solve ran: a long script where Newton's method does not apply or did not
    //! converge (the plan is still the better of the two; `algorithm` says whose).
    bool windowed = false;
};

//! T_min of eq. (23): max_j sum_i |L[j][i+1]-L[j][i]| / VC_j [s]; `cylinder` gets the argmax.
double minimumTotalTime(const std::vector<CylinderValues> &viaPoints, const Limits &limits,
                        int *cylinder = nullptr);

//! Checks the input before planning.
InputError checkInput(const PlanInput &input);

//! checkInput(input).message: empty when the input can be planned.
std::string validateInput(const PlanInput &input);

//! How close shortestFeasibleTime() brackets the answer: to 0.1 % of the total time.
inline constexpr double kShortestTimeTolerance = 1e-3;

//! The outcome of shortestFeasibleTime().
struct ShortestTime
{
    //! Ok: `totalTime` was found; Infeasible: no probe up to 1.5^12 times the start was feasible;
    //! Cancelled: stopped by the flag (nothing is offered); InputError: see `message`.
    PlanStatus status = PlanStatus::Infeasible;
    double totalTime = std::numeric_limits<double>::quiet_NaN(); //!< when Ok [s]
    int evaluations = 0;
    std::string message;   //!< why, when not Ok (English, for logs)
    InputError inputError; //!< when InputError: the code, worded at the program's edge
};

//! The smallest total time with a feasible plan, for the Fixed or Equal policy of `input` (other
//! policies are searched as Fixed). The search starts at `input.policy.totalTime`, taken to be
//! infeasible (plan() passes a T it found infeasible; the window passes T_min of eq. (23), below
//! which nothing is feasible; a start below what the pins and holds allow is raised to that).
//! Fixed, with the ends at rest and no pins or interval bounds: min T subject to the limits,
//! solved directly (a logarithmic barrier, to 0.05 % of T), and plan() of any T from there on
//! starts from that plan's shape if it finds none itself. Otherwise T grows by 1.5 until a
//! probe plans feasibly, up to 12 times, then bisects to 0.1 % of T (kShortestTimeTolerance),
//! keeping the pins and holds; a probe takes plan()'s own first steps, so a time found
//! feasible here is feasible for plan() too. Reports progress in the ShortestTimeSearch stage;
//! never throws.
ShortestTime shortestFeasibleTime(const PlanInput &input, const ProgressCallback &progress = {},
                                  const std::atomic<bool> *cancel = nullptr);

//! Plans the motion. Never throws; errors and infeasibility come back in the status.
PlanResult plan(const PlanInput &input, const ProgressCallback &progress = {},
                const std::atomic<bool> *cancel = nullptr);

} // namespace bs::planner
