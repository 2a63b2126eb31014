// The spline of eq. (8)-(14) as a function of the knot intervals h, with its derivatives.
// Internal to the planner.
#pragma once

#include "planner/layout.h"
#include "planner/types.h"

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace bs::planner::detail {

//! A direction in the space of knot intervals: sparse (piece, coefficient) pairs.
using Direction = std::vector<std::pair<std::size_t, double>>;

//! The five numbers one cubic piece depends on (eq. (12)): its end positions and accelerations
//! and its length.
struct PieceState
{
    double q0, q1, m0, m1, h;
};

//! Knot positions q and accelerations M of all six cylinders for given knot intervals h.
//! Knots are 0..n, pieces 0..n-1, laid out by a KnotLayout: for one move (no holds) n = via
//! points + 1 and knots 1 and n-1 are the virtual ones; with holds every move has its own two.
//!
//! solve() works on a region [a, b] of knots: the accelerations at a and b are held, the ones in
//! between are solved for. The whole spline is the region [0, n] with M_0 = a_0, M_n = a_n
//! (eq. (10)). A smaller region is the local model used by the windowed optimisation. The ends
//! of every move are fixed knots too (M = 0 at a rest): their rows in eq. (13) are M_k = value,
//! decoupled from their neighbours, so that one banded solve serves every move at once.
class SplineSystem
{
public:
    SplineSystem(const std::vector<CylinderValues> &viaPoints, const Boundary &boundary);
    SplineSystem(const std::vector<CylinderValues> &viaPoints, const Boundary &boundary,
                 const KnotLayout &layout);

    const KnotLayout &layout() const { return m_layout; }

    std::size_t pieceCount() const { return m_n; }
    std::size_t knotCount() const { return m_n + 1; }

    std::vector<double> &h() { return m_h; }
    const std::vector<double> &h() const { return m_h; }
    double q(int j, std::size_t k) const { return m_q[j][k]; }
    double m(int j, std::size_t k) const { return m_m[j][k]; }
    const std::array<std::vector<double>, kCylinders> &positions() const { return m_q; }
    const std::array<std::vector<double>, kCylinders> &accelerations() const { return m_m; }
    PieceState piece(int j, std::size_t i) const
    {
        return {m_q[j][i], m_q[j][i + 1], m_m[j][i], m_m[j][i + 1], m_h[i]};
    }

    //! Solves eq. (13) with the virtual positions of eq. (9) on knots [a, b] for the current h.
    //! False when the system is singular or h is not positive and finite.
    bool solve(std::size_t a, std::size_t b);
    bool solveAll() { return solve(0, m_n); }

    //! Derivatives of q and M along each direction, after solve(a, b) with the same region:
    //! dM[d][j][k - a] and dq[d][j][k - a] for knots k in [a, b] (zero at a and b, and dq is
    //! non-zero only at the virtual knots). One extra banded solve with 6 * directions
    //! right-hand sides.
    struct Sensitivity
    {
        std::vector<std::array<std::vector<double>, kCylinders>> dq, dm;
    };
    void sensitivities(std::size_t a, std::size_t b, const std::vector<Direction> &directions,
                       Sensitivity &out);

private:
    bool isVirtual(std::size_t k) const { return m_virtualOf[k] >= 0; }
    bool isFixed(std::size_t k) const { return m_layout.isFixed(k); }
    //! The virtual knot record of knot k (isVirtual(k) must hold).
    const KnotLayout::Virtual &virtualAt(std::size_t k) const
    {
        return m_layout.virtuals()[static_cast<std::size_t>(m_virtualOf[k])];
    }
    //! q_k = alpha + beta * M_k for the virtual knots (eq. (9)); beta = 0 for real ones.
    void virtualRule(int j, std::size_t k, double &alpha, double &beta) const;
    //! d(alpha + beta M_k)/d h_p at fixed M, for the virtual knot k and the piece p it hangs on.
    double virtualRuleDerivative(int j, std::size_t k) const;
    bool factorize(std::size_t a, std::size_t b);

    KnotLayout m_layout;
    std::size_t m_n = 0;
    std::vector<int> m_virtualOf;         // per knot: index into m_layout.virtuals(), or -1
    std::vector<Boundary> m_moveBoundary; // per move: velocity and acceleration at its ends
    std::vector<double> m_h;
    std::array<std::vector<double>, kCylinders> m_q, m_m;
    // LU factors of the last region's tridiagonal matrix (LAPACK dgttrf).
    std::vector<double> m_dl, m_d, m_du, m_du2;
    std::vector<int> m_ipiv;
    std::size_t m_factorA = 0, m_factorB = 0;
};

// Closed forms on one piece (eq. (12), (17), (18)) with their partial derivatives with respect
// to (q0, q1, m0, m1, h). Each returns the value and writes the five partials to `d`.
double velocityAtStart(const PieceState &p, double d[5]);
double velocityAtEnd(const PieceState &p, double d[5]);
//! Velocity at the interior zero of the acceleration, eq. (17)-(18); only meaningful when
//! m0 * m1 < 0 (otherwise returns the start velocity, which the knot constraints cover).
double velocityExtremum(const PieceState &p, double d[5]);
//! (M_{i+1} - M_i)^2 / h_i, one term of eq. (15).
double jerkTerm(const PieceState &p, double d[5]);

} // namespace bs::planner::detail
