// What a therapist may say about time at a via point: a pinned arrival, a hold at rest, bounds on
// the interval that follows (issue 9). The planner keeps them exactly: pins and interval bounds
// are linear constraints on the intervals of section 4, a hold splits the motion into moves that
// meet at rest (each a spline of section 3 with its own two virtual knots, eq. (9) with zero
// velocity and acceleration at the rest ends) joined by a constant piece.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

namespace bs::planner {

//! The timing of one via point. All times in seconds.
struct ViaPointTiming
{
    //! Pinned arrival time after the start of the motion; NaN when the optimiser chooses it.
    //! A pin on the first via point can only be 0.
    double arrival = std::numeric_limits<double>::quiet_NaN();
    //! Time the platform stays still at this via point after arriving; 0 for none. It arrives
    //! with zero velocity and acceleration and leaves from rest.
    double hold = 0.0;
    //! Bounds on the interval from this via point to the next (not counting its hold);
    //! 0 and infinity when not bounded.
    double minInterval = 0.0;
    double maxInterval = std::numeric_limits<double>::infinity();

    bool pinned() const { return !std::isnan(arrival); }
    bool held() const { return hold > 0.0; }
    bool bounded() const
    {
        return minInterval > 0.0 || maxInterval < std::numeric_limits<double>::infinity();
    }
    bool isFree() const { return !pinned() && !held() && !bounded(); }
    bool operator==(const ViaPointTiming &o) const
    {
        const bool sameArrival = (pinned() == o.pinned()) && (!pinned() || arrival == o.arrival);
        return sameArrival && hold == o.hold && minInterval == o.minInterval &&
               maxInterval == o.maxInterval;
    }
};

//! One hold of a plan: the platform is still at `viaPoint` (0-based) from `start` to `end` [s].
struct Hold
{
    int viaPoint = 0;
    double start = 0.0, end = 0.0;

    bool operator==(const Hold &) const = default;
};

//! A pinned arrival the limits do not allow: the earliest arrival at `viaPoint` (0-based) that a
//! plan within the limits reaches, with the pins before it kept [s].
struct UnmetPin
{
    int viaPoint = 0;
    double pinned = 0.0;
    double earliest = std::numeric_limits<double>::quiet_NaN(); //!< NaN when none was found

    bool operator==(const UnmetPin &) const = default;
};

//! True when no via point says anything about time (the paper's problem as it stands).
inline bool allFree(const std::vector<ViaPointTiming> &timing)
{
    for (const ViaPointTiming &t : timing)
        if (!t.isFree())
            return false;
    return true;
}

//! Sum of every hold [s].
inline double totalHold(const std::vector<ViaPointTiming> &timing)
{
    double sum = 0.0;
    for (const ViaPointTiming &t : timing)
        sum += t.hold;
    return sum;
}

} // namespace bs::planner
