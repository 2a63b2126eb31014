// One NLopt run of the optimal-jerk problem (section 4) on a region of the spline.
// Internal to the planner.
#pragma once

#include "spline_problem.h"

#include <nlopt.hpp>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace bs::planner::detail {

//! The optimiser aims this far inside every limit (relative), so that the solver's own constraint
//! tolerance (1e-8 on the normalised constraints) never carries a plan past a limit.
inline constexpr double kLimitMargin = 1e-6;

//! A linear constraint sum_v coef_v x_v (<= or ==) bound on the decision variables.
struct LinearConstraint
{
    std::vector<std::pair<std::size_t, double>> terms;
    double bound = 0.0;
};

//! The decision variables map linearly onto knot intervals: every piece touched by a variable has
//! h_p = sum_v coef_{v,p} x_v; all other pieces keep their interval.
struct Subproblem
{
    std::size_t first = 0, last = 0; //!< knot region [first, last] re-solved per evaluation
    std::vector<Direction> columns;  //!< per variable: the pieces it sets and with which weight
    std::vector<double> x0, lower, upper;
    double timeWeight = 0.0; //!< objective = timeWeight * sum h + jerkWeight * J
    double jerkWeight = 1.0;
    std::vector<LinearConstraint> equalities;  //!< normalised by their bound
    std::vector<LinearConstraint> upperBounds; //!< sum <= bound, normalised by their bound
    std::vector<LinearConstraint> lowerBounds; //!< sum >= bound, normalised by their bound
    Limits limits;
    //! When > 0, the solver is first given only this many limits of each kind per variable,
    //! those nearest their limit, and each later round adds only the ones found broken (see
    //! optimize()). For variables that each move many pieces alike, such as the windowed solve's
    //! block factors, whose nearest limit stands for the others of its block.
    std::size_t screenPerVariable = 0;
};

//! What a limit constraint refers to: the acceleration at a knot, the largest |velocity| on a
//! piece (its ends and its interior extremum, eq. (17)-(18)), or the position on a piece that is
//! farthest from the middle of the stroke (its ends and the zeros of its velocity).
struct LimitConstraint
{
    enum Kind
    {
        Acceleration,
        Velocity,
        Position
    } kind;
    int cylinder;
    std::size_t index; //!< knot (Acceleration) or piece (Velocity, Position)
};

struct Outcome
{
    std::vector<double> x;    //!< where the solver stopped
    std::vector<double> best; //!< the best iterate that met every screened constraint
    bool haveBest = false;
    double bestObjective = 0.0;
    int evaluations = 0;
    bool cancelled = false;
    nlopt::result code = nlopt::FAILURE;
    std::string failure; //!< what went wrong, when the solver stopped abnormally
};

struct Hooks
{
    const std::atomic<bool> *cancel = nullptr;
    //! After every objective evaluation: objective (unscaled) and worst relative violation.
    std::function<void(double, double)> onEvaluation;
};

//! Normalised limit constraint value g = (value / limit)^2 - 1 (<= 0 when within) and its
//! partial derivatives with respect to the piece's (q0, q1, m0, m1, h) or the knot's M.
double limitValue(const SplineSystem &system, const LimitConstraint &c, const Limits &limits,
                  double margin, double d[5]);

//! The stroke constraint of one piece: ((Q - mid) / half)^2 - 1 for the position Q on the piece
//! farthest from the middle of the stroke, with its partials over (q0, q1, m0, m1, h).
double positionValue(const PieceState &piece, const Limits &limits, double margin, double d[5]);
//! An upper bound of positionValue() without its extremum: the chord's farther end, plus
//! h^2 max(|M0|, |M1|) / 8, the most a piece whose acceleration is linear strays from its chord.
double positionBound(const PieceState &piece, const Limits &limits, double margin);

//! All limit constraints of knots/pieces inside [first, last].
std::vector<LimitConstraint> limitConstraints(std::size_t first, std::size_t last, std::size_t n);

//! Objective and limit constraints at x (unscaled decision variables) with their gradients with
//! respect to x: the exact function the optimiser sees (its scaling aside).
struct Evaluation
{
    bool ok = false;              //!< false when the spline system is singular
    double objective = 0.0;       //!< timeWeight * sum h + jerkWeight * J over the region
    std::vector<double> gradient; //!< d objective / d x
    std::vector<double> values;   //!< g per constraint (normalised, <= 0 within the limit)
    std::vector<double> jacobian; //!< d g / d x, row-major: constraint-major
    //! Which variables reach each piece, and which set its interval (evaluate()'s chain rule);
    //! kept here between calls for their memory.
    std::vector<std::size_t> reachStart, reach, termStart, fill;
    std::vector<std::pair<std::size_t, double>> terms;
};
bool evaluate(SplineSystem &system, const Subproblem &problem,
              const std::vector<LimitConstraint> &constraints, const double *x, bool withGradient,
              Evaluation &out, SplineSystem::Sensitivity &scratch);

//! Runs `algorithm` on the subproblem starting at x0. `system` holds the whole spline; the region's
//! intervals and accelerations are overwritten by the last evaluation (callers re-solve).
Outcome optimize(SplineSystem &system, const Subproblem &problem, const Hooks &hooks,
                 nlopt::algorithm algorithm, int maxEvaluations, double tolerance);

} // namespace bs::planner::detail
