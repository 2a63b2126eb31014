// How the knots of a motion are laid out when via points hold (issue 9): the motion splits into
// moves that meet at rest, each the spline of section 3 with its own two virtual knots (eq. (9)),
// joined by constant "hold pieces". Without holds there is one move: the paper's layout.
#pragma once

#include "planner/timing.h"
#include "planner/types.h"

#include <cstddef>
#include <vector>

namespace bs::planner {

class KnotLayout
{
public:
    //! One spline of section 3 between two rest points (or the motion's ends).
    struct Move
    {
        std::size_t firstKnot = 0, lastKnot = 0; //!< knot indices of its ends
        std::size_t firstVia = 0, lastVia = 0;   //!< via points (0-based) at its ends
        bool startsAtRest = false;               //!< after a hold (else the motion's start)
        bool endsAtRest = false;                 //!< before a hold (else the motion's end)
        std::size_t firstPiece() const { return firstKnot; }
        std::size_t pieceCount() const { return lastKnot - firstKnot; }
        std::size_t realCount() const { return lastVia - firstVia; }
    };
    //! A virtual knot of eq. (9): its position hangs on the piece `owner` and the knot `anchor`
    //! at the end of the move it belongs to.
    struct Virtual
    {
        std::size_t knot = 0, owner = 0, anchor = 0;
        bool atStart = true; //!< the move's first virtual knot (else its last)
        std::size_t move = 0;
    };

    KnotLayout() = default;
    //! The layout for `viaCount` via points with the holds of `timing` (empty: no holds).
    KnotLayout(std::size_t viaCount, const std::vector<ViaPointTiming> &timing);

    std::size_t knotCount() const { return m_via.size(); }
    std::size_t pieceCount() const { return m_via.empty() ? 0 : m_via.size() - 1; }
    std::size_t viaCount() const { return m_viaCount; }
    //! Per knot: the via point it passes (0-based), -1 for a virtual knot.
    const std::vector<int> &viaOfKnot() const { return m_via; }
    //! True for the knots whose acceleration is given, not solved for: the ends of every move.
    bool isFixed(std::size_t knot) const { return m_fixed[knot]; }
    bool isVirtual(std::size_t knot) const { return m_via[knot] < 0; }
    //! True for a constant piece between two rest knots of one via point.
    bool isHold(std::size_t piece) const { return m_holdOf[piece] >= 0; }
    const std::vector<Move> &moves() const { return m_moves; }
    const std::vector<Virtual> &virtuals() const { return m_virtuals; }
    //! The real interval (via point k to k + 1, 0-based) a piece belongs to; -1 for a hold piece.
    int intervalOfPiece(std::size_t piece) const { return m_intervalOf[piece]; }
    //! The move a real interval (via point k to k + 1, 0-based) lies in.
    std::size_t moveOfInterval(std::size_t k) const;
    //! The first knot at which via point `via` is reached.
    std::size_t arrivalKnot(std::size_t via) const { return m_arrival[via]; }

    //! Knot intervals for the given real intervals: each move split by the midpoint rule of eq.
    //! (9) (midpointKnotIntervals), hold pieces as long as their holds.
    std::vector<double> knotIntervals(const std::vector<double> &realIntervals) const;
    //! The real intervals of a list of knot intervals (holds not included).
    std::vector<double> realIntervals(const std::vector<double> &knotIntervals) const;
    //! The start and end velocity and acceleration of move `m`: the motion's own boundary at the
    //! motion's ends, rest at a hold.
    Boundary moveBoundary(std::size_t m, const Boundary &motion) const;

private:
    std::size_t m_viaCount = 0;
    std::vector<int> m_via;
    std::vector<bool> m_fixed;
    std::vector<int> m_holdOf;        //!< per piece: the held via point, -1 for a moving piece
    std::vector<double> m_holdLength; //!< per piece: the hold's length (0 for a moving piece)
    std::vector<int> m_intervalOf;
    std::vector<std::size_t> m_arrival;
    std::vector<Move> m_moves;
    std::vector<Virtual> m_virtuals;
};

} // namespace bs::planner
