// Joint-space cubic spline with two virtual knots, section 3 of the paper, eq. (8)-(14).
#pragma once

#include "planner/timing.h"
#include "planner/types.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace bs::planner {

//! One cubic piece per cylinder between knots t_i and t_{i+1}, given by the knot positions q and
//! knot accelerations M (eq. (11)-(12)). Knots 1 and n-1 are the virtual ones.
class JointSpline
{
public:
    struct Sample
    {
        CylinderValues position{};     //!< [mm]
        CylinderValues velocity{};     //!< [mm/s]
        CylinderValues acceleration{}; //!< [mm/s^2]
        CylinderValues jerk{};         //!< [mm/s^3]
    };

    JointSpline() = default;
    //! `viaPointOfKnot`: per knot, the via point it passes (0-based) or -1 for a virtual knot;
    //! empty for the single move of the paper (knots 1 and n-1 virtual, no holds).
    JointSpline(std::vector<double> knots, std::array<std::vector<double>, kCylinders> q,
                std::array<std::vector<double>, kCylinders> m,
                std::vector<int> viaPointOfKnot = {});

    bool empty() const { return m_knots.size() < 2; }
    std::size_t pieceCount() const { return m_knots.empty() ? 0 : m_knots.size() - 1; }
    double totalTime() const { return m_knots.empty() ? 0.0 : m_knots.back() - m_knots.front(); }
    //! All knot times t_0..t_n, virtual ones included [s].
    const std::vector<double> &knots() const { return m_knots; }
    //! Knot positions q_{j,i} [mm] (the virtual ones are computed by eq. (9)).
    const std::vector<double> &positions(int cylinder) const { return m_q[cylinder]; }
    //! Knot accelerations M_{j,i} [mm/s^2].
    const std::vector<double> &accelerations(int cylinder) const { return m_m[cylinder]; }
    //! True for the virtual knots of eq. (9): knots 1 and n-1 of every move.
    bool isVirtualKnot(std::size_t knot) const;
    //! The via point (0-based) a knot passes, -1 for a virtual knot. A held via point has two
    //! knots: its arrival and, after the hold, its departure.
    int viaPointOfKnot(std::size_t knot) const;
    //! True for a constant piece: the platform holds still at a via point.
    bool isHoldPiece(std::size_t piece) const;
    //! When each via point is first reached [s], one per via point.
    std::vector<double> arrivalTimes() const;
    //! The hold pieces as stretches of time, in order.
    std::vector<Hold> holds() const;

    //! Index of the piece that holds t (clamped to the first and last piece).
    std::size_t pieceAt(double t) const;
    //! Position, velocity, acceleration and jerk of every cylinder at time t [s].
    Sample evaluate(double t) const;
    //! Coefficients {a, b, c, d} of eq. (8): a s^3 + b s^2 + c s + d with s = t - t_i.
    std::array<double, 4> coefficients(int cylinder, std::size_t piece) const;
    //! Integral of squared jerk over the motion, eq. (15): sum_j sum_i (M_{i+1}-M_i)^2 / h_i
    //! [mm^2/s^5].
    double jerkIntegral() const;

private:
    std::vector<double> m_knots;
    std::array<std::vector<double>, kCylinders> m_q;
    std::array<std::vector<double>, kCylinders> m_m;
    std::vector<int> m_via; //!< per knot: via point (0-based) or -1 (virtual)
};

//! Splits real intervals into knot intervals for the midpoint rule of eq. (9): the first and last
//! real intervals are halved by the virtual knots; with only two via points the single interval
//! is cut in three equal parts (both virtual knots lie inside it).
std::vector<double> midpointKnotIntervals(const std::vector<double> &realIntervals);

//! The real intervals (between via points) of a list of knot intervals.
std::vector<double> realIntervalsOf(const std::vector<double> &knotIntervals);

//! Builds the spline through `viaPoints` with knot intervals `h` (size = viaPoints.size() + 1)
//! meeting the boundary velocity and acceleration exactly. The knot accelerations come from one
//! banded (tridiagonal) solve, eq. (13)-(14), for all six cylinders at once. Empty on a singular
//! system or bad intervals.
std::optional<JointSpline> buildSpline(const std::vector<CylinderValues> &viaPoints,
                                       const std::vector<double> &h, const Boundary &boundary);

class KnotLayout;
//! The same for a motion laid out in moves joined at rest (planner/layout.h): `h` has one entry
//! per piece of the layout, hold pieces included.
std::optional<JointSpline> buildSpline(const std::vector<CylinderValues> &viaPoints,
                                       const std::vector<double> &h, const Boundary &boundary,
                                       const KnotLayout &layout);

} // namespace bs::planner
