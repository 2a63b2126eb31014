// The spline of eq. (8)-(14) as a function of the knot intervals h, with its derivatives.
// Internal to the planner.
#pragma once

#include "planner/layout.h"
#include "planner/types.h"

#include <algorithm>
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

    //! Puts back the positions and accelerations of cylinder j at knots first, first + 1, ...
    //! (a state saved before a step that was not kept).
    void restoreKnots(int j, std::size_t first, const std::vector<double> &q,
                      const std::vector<double> &m)
    {
        std::copy(q.begin(), q.end(), m_q[j].begin() + static_cast<long>(first));
        std::copy(m.begin(), m.end(), m_m[j].begin() + static_cast<long>(first));
    }

    //! Solves eq. (13) with the virtual positions of eq. (9) on knots [a, b] for the current h.
    //! False when the system is singular or h is not positive and finite.
    bool solve(std::size_t a, std::size_t b);
    bool solveAll() { return solve(0, m_n); }

    //! How far a change of intervals reaches. In a row h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i +
    //! h_i M_{i+1} of eq. (13) the neighbours weigh at most half the diagonal whatever the
    //! intervals, so the effect of a change on M falls by at least a half per knot (by
    //! 2 - sqrt(3) = 0.27 for equal intervals): 64 knots leave at most 0.5^64 = 5e-20 of it, below
    //! the rounding of M itself (tst_gradient, localSolveMatchesWholeSolve).
    static constexpr std::size_t kReach = 64;

    //! Derivatives of q and M along each direction, after solve(a, b) with the same region.
    //! Each direction's are solved on its own knots [from, to]: its pieces and kReach knots on
    //! each side, within [a, b]; outside them, and at from and to themselves (held), they are
    //! zero.
    //! dM[d][j][k - from[d]] and dq[d][j][k - from[d]] for knots k in [from[d], to[d]] (dq is
    //! non-zero only at the virtual knots). The directions that reach the whole region share one
    //! banded solve with 6 right-hand sides each; the others have one of their own.
    struct Sensitivity
    {
        std::vector<std::size_t> from, to;
        std::vector<std::array<std::vector<double>, kCylinders>> dq, dm;
    };
    void sensitivities(std::size_t a, std::size_t b, const std::vector<Direction> &directions,
                       Sensitivity &out);

    //! Partial derivatives of a function of the whole spline at fixed q and M: over every knot's
    //! position and acceleration per cylinder, and over every piece's interval.
    struct Partials
    {
        std::array<std::vector<double>, kCylinders> q, m;
        std::vector<double> h;
    };
    //! The gradient of that function along each column (d/dx_v with h = sum_v x_v column_v),
    //! with M following h through eq. (13): one adjoint solve per cylinder, after solveAll()
    //! with the same h. False when the system is singular.
    bool adjointGradient(const Partials &f, const std::vector<Direction> &columns,
                         std::vector<double> &gradient);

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
    //! Calls add(i, value) with the entries of -(dr/dh . direction) at fixed M for cylinder j,
    //! row by knot i in (a, b), where r is eq. (13)'s residual on the region [a, b].
    template <class Add>
    void residualDerivative(std::size_t a, std::size_t b, const Direction &direction, int j,
                            Add add) const;
    //! LU factors of the tridiagonal matrix of eq. (13) on a region of knots (LAPACK dgttrf).
    struct Factors
    {
        std::vector<double> dl, d, du, du2;
        std::vector<int> ipiv;
    };
    bool factorize(std::size_t a, std::size_t b, Factors &f) const;
    bool factorize(std::size_t a, std::size_t b);
    //! Derivatives along the directions `which` on the knots [a, b] with the factors f of that
    //! region, into out (whose from and to are set).
    void solveSensitivities(std::size_t a, std::size_t b, const Factors &f,
                            const std::vector<Direction> &directions,
                            const std::vector<std::size_t> &which, Sensitivity &out);

    KnotLayout m_layout;
    std::size_t m_n = 0;
    std::vector<int> m_virtualOf;         // per knot: index into m_layout.virtuals(), or -1
    std::vector<Boundary> m_moveBoundary; // per move: velocity and acceleration at its ends
    std::vector<double> m_h;
    std::array<std::vector<double>, kCylinders> m_q, m_m;
    Factors m_factors; // of the last solve()'s region
    Factors m_localFactors;
    std::vector<double> m_rhs; // right-hand sides of the sensitivities, kept for their memory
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
