// The optimal-jerk planner's working parts, shared by the whole-problem solve (solver.cpp), the
// windowed solve for long scripts (windowed.cpp) and plan() (plan.cpp). Internal to the planner.
#pragma once

#include "optimizer.h"
#include "planner/layout.h"
#include "planner/plan.h"
#include "planner/verify.h"
#include "spline_problem.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace bs::planner::detail {

//! Upper bound of every real interval under min_speed (eq. (21)): in each interval the
//! fastest-moving cylinder, relative to its own LC_j, keeps a mean speed of at least LC_j.
std::vector<double> minSpeedCaps(const PlanInput &in);

struct Candidate
{
    std::vector<double> h;
    JointSpline spline;
    Verification verification;
    double objective = std::numeric_limits<double>::infinity();
    std::string algorithm;
};

//! Decision variables before windowing ("base" variables): the real intervals (midpoint virtual
//! knots, eq. (9)) or every moving knot interval (optimised virtual knots), move after move.
//! Hold pieces are no variables: they keep their length.
struct BaseMap
{
    std::vector<Direction> columns;
    std::vector<std::size_t> realInterval; //!< the real interval each variable belongs to
    std::vector<double> holdLengths;       //!< per piece: the hold's length, 0 for moving pieces
    const KnotLayout *layout = nullptr;

    BaseMap(const KnotLayout &knots, bool midpoint)
        : holdLengths(knots.knotIntervals(std::vector<double>(knots.viaCount() - 1, 0.0)))
        , layout(&knots)
    {
        for (const auto &move : knots.moves()) {
            const std::size_t realCount = move.realCount(), p0 = move.firstPiece();
            const std::size_t n = realCount + 2;
            if (midpoint) {
                for (std::size_t k = 0; k < realCount; ++k) {
                    Direction d;
                    if (realCount == 1)
                        d = {{p0, 1.0 / 3.0}, {p0 + 1, 1.0 / 3.0}, {p0 + 2, 1.0 / 3.0}};
                    else if (k == 0)
                        d = {{p0, 0.5}, {p0 + 1, 0.5}};
                    else if (k + 1 == realCount)
                        d = {{p0 + n - 2, 0.5}, {p0 + n - 1, 0.5}};
                    else
                        d = {{p0 + k + 1, 1.0}};
                    columns.push_back(d);
                    realInterval.push_back(move.firstVia + k);
                }
            } else {
                for (std::size_t p = 0; p < n; ++p) {
                    columns.push_back({{p0 + p, 1.0}});
                    realInterval.push_back(static_cast<std::size_t>(knots.intervalOfPiece(p0 + p)));
                }
            }
        }
    }

    std::vector<double> intervals(const std::vector<double> &x, std::size_t /*n*/) const
    {
        std::vector<double> h = holdLengths;
        for (std::size_t v = 0; v < columns.size(); ++v)
            for (const auto &[p, c] : columns[v])
                h[p] += c * x[v];
        return h;
    }
    std::vector<double> variables(const std::vector<double> &realIntervals) const
    {
        if (columns.size() == realIntervals.size())
            return realIntervals;
        const std::vector<double> h = layout->knotIntervals(realIntervals);
        std::vector<double> x;
        for (const auto &col : columns)
            x.push_back(h[col.front().first]);
        return x;
    }
    //! Smallest value of variable v that keeps each of its knot intervals >= hMin.
    double lowerBound(std::size_t v, double hMin) const
    {
        double lo = 0.0;
        for (const auto &[p, c] : columns[v])
            lo = std::max(lo, hMin / c);
        return lo;
    }
    double columnSum(std::size_t v) const
    {
        double s = 0.0;
        for (const auto &[p, c] : columns[v])
            s += c;
        return s;
    }
    //! True when each variable is a whole real interval (midpoint knots).
    bool perInterval() const { return columns.size() + 1 == layout->viaCount(); }
};

//! A stretch of the motion whose moving time is given: between two consecutive anchors (the
//! start, a pinned arrival, the end of a fixed total time), the real intervals [first, last)
//! take `budget` seconds (the anchors' distance less the holds between them).
struct Stretch
{
    std::size_t first = 0, last = 0;
    double budget = 0.0;
};

//! The progress of one plan() or shortestFeasibleTime() call, shared by the planners of its
//! probes, so that what the caller sees never goes back: the evaluation count and the fraction
//! only grow, and the stage only advances (Progress).
class ProgressTracker
{
public:
    //! `searchFrom`: the share of the run before the shortest-time search (0 for a search alone).
    ProgressTracker(const ProgressCallback &callback, double searchFrom)
        : m_callback(callback)
        , m_searchFrom(searchFrom)
    {}

    //! One objective evaluation of a planner in `stage`, `local` (0..1) through that stage.
    void report(PlanStage stage, double local, double objective, double worst,
                const std::function<JointSpline()> &iterate);
    //! The probes that follow plan total times other than the one asked for; `from`..`to` is
    //! their share (0..1) of the search.
    void beginProbe(double from, double to);

private:
    const ProgressCallback &m_callback;
    double m_searchFrom;
    bool m_probing = false;
    double m_probeFrom = 0.0, m_probeTo = 0.0;
    PlanStage m_stage = PlanStage::FirstSolve;
    int m_evaluations = 0;
    double m_fraction = 0.0;
};

//! One planning run of one policy and total time: the first solve and its refinements.
class Planner
{
public:
    Planner(const PlanInput &in, ProgressTracker &progress, const std::atomic<bool> *cancel,
            bool probing);
    Planner(const Planner &) = delete;
    Planner &operator=(const Planner &) = delete;

    int evaluations() const { return m_evaluations; }
    bool windowed() const { return m_windowed; }
    //! True once cancelled; reads the flag, so that a cancel after the last evaluation counts.
    bool isCancelled();

    //! The best plan found for `kind` (and, for Fixed and Equal, the total time `total`).
    std::optional<Candidate> solve(PolicyKind kind, double total);
    //! Equal real intervals taking `moving` seconds (holds keep theirs): the paper's ordinary
    //! cubic spline.
    std::vector<double> equalIntervals(double moving) const;
    const KnotLayout &layout() const { return m_layout; }
    //! The shortest-time shape of the fixed policy (at one second of moving time) where time
    //! scaling applies: min T subject to every limit, by a logarithmic barrier from
    //! limitShape(). `shortestTotal`: its total time, from which on it keeps every limit
    //! kLimitMargin inside; NaN and nullopt where it does not apply or no shape keeps the
    //! stroke. Independent of the total time asked for. `converged`: whether the barrier's last
    //! centre converged (its time is then within the gap of the shortest).
    std::optional<std::vector<double>> shortestShape(double &shortestTotal,
                                                     bool *converged = nullptr);
    //! For the search: shortestShape()'s time where its barrier converged and the plan of that
    //! time from its shape passes verify(); NaN otherwise (the probes then decide).
    double searchedShortestTime();

private:
    double weightOfTime(PolicyKind kind) const
    {
        return kind == PolicyKind::Weighted ? m_in.policy.timeWeight : 0.0;
    }
    double weightOfJerk(PolicyKind kind) const
    {
        return kind == PolicyKind::Weighted ? m_in.policy.jerkWeight : 1.0;
    }
    Candidate candidate(const std::vector<double> &h, PolicyKind kind, std::string algorithm);
    static bool better(const Candidate &a, const std::optional<Candidate> &b);
    //! A feasible-looking start for the policies without a given T: the equal spline scaled in
    //! time. With zero boundary conditions scaling time by s divides velocities by s and
    //! accelerations by s^2 and multiplies J by s^-5, so this is exact; otherwise it is a start.
    double startingTotalTime(PolicyKind kind);
    //! The solver hooks: cancel flag and progress (in the current stage).
    detail::Hooks hooks();
    //! From here on the run refines (PlanStage::Refining).
    void startRefining();
    //! The current iterate, for a fixed total time scaled in time onto T (Progress::iterate).
    JointSpline currentIterate() const;
    //! The subproblem over all knots for the base variables.
    detail::Subproblem fullProblem(PolicyKind kind, const std::vector<double> &x0);
    //! Shortest knot interval the optimiser may choose: 1e-4 of the mean, and at least 1 ms.
    double minimumInterval(double total) const
    {
        return std::max(1e-3, 1e-4 * total / static_cast<double>(m_n));
    }
    //! The terms of real interval k (sum_v columnSum(v) x_v over its variables) in `out`, with
    //! the problem's indices; false when some of its variables lie outside [begin, end).
    template <class Index>
    bool intervalTerms(std::size_t k, std::size_t begin, std::size_t end, Index localIndex,
                       detail::LinearConstraint &out) const;
    //! Adds the min_speed caps of the real intervals whose variables are all in [begin, end).
    template <class Index>
    void addCaps(detail::Subproblem &sp, std::size_t begin, std::size_t end, Index localIndex);
    std::vector<double> initialVariables(PolicyKind kind, double moving);
    //! Real intervals moved into the interval bounds and scaled onto the stretches' budgets.
    void fitTiming(std::vector<double> &real) const;
    //! One SLSQP attempt (with its fallbacks) on the whole problem.
    std::optional<Candidate> solveFull(PolicyKind kind, const std::vector<double> &x0);
    //! Real intervals in proportion to max_j |dL_j| / VC_j, scaled to the start's total.
    std::vector<double> travelProportional(PolicyKind kind, const std::vector<double> &x0) const;
    //! Per real interval, max_j |dL_j| / VC_j: the time its busiest cylinder needs at full speed.
    std::vector<double> travelAtFullSpeed() const;
    std::vector<double> baseFromIntervals(const std::vector<double> &h) const;

    //! The largest normalised limit value g (<= 0 within) of piece i of m_sys: its velocity and
    //! stroke limits and the acceleration limit of knot i (knots 1..n-1), so that pieces 0..n-1
    //! cover every limit of the spline once.
    double pieceWorst(std::size_t i) const;

    // newton.cpp
    //! Newton's method on the whole problem from x: the Hessian of the objective in the
    //! variables by differences of adjoint gradients, kept to a band, and the stretches as
    //! equalities; then, for the limits its optimum breaks, an augmented Lagrangian solved the
    //! same way. Whether its plan keeps the limits is its verification's question.
    //! `settled`: whether it converged (for a probe of the search: found a plan that keeps
    //! every limit); when it did not, the plan returned, if any, is the best one it met that
    //! keeps them.
    //! `run`: Plain from x; FromFeasible from an x that keeps every limit and is near most of
    //! them (the shortest-time shape scaled), holding those near from the start instead of
    //! first solving the problem without them; ShortestTime: the shortest total time that keeps
    //! the limits, from a feasible x, by a logarithmic barrier, its intervals in `shortest`.
    enum class NewtonRun
    {
        Plain,
        FromFeasible,
        ShortestTime
    };
    std::optional<Candidate> solveNewton(PolicyKind kind, double total, std::vector<double> x,
                                         bool &settled, NewtonRun run = NewtonRun::Plain,
                                         std::vector<double> *shortest = nullptr);
    //! Whether solveNewton() applies: the fixed and weighted policies, no interval bounds, not
    //! too many stretches (at most 500, and 4e6 for their number times the variables').
    bool newtonApplies(PolicyKind kind, std::size_t variables) const;

    // time_scaling.cpp
    //! Whether scaling the moving time keeps a plan's path and scales its limits: the fixed
    //! policy, ends at rest, no pins and no interval bounds.
    bool timeScalingApplies(PolicyKind kind) const;
    //! For m_sys: per variable, the factor its time must grow by for the limits of its own
    //! pieces (velocity |v| / VC, acceleration sqrt(|M| / AC)); returns the largest.
    //! `strokeKept`: whether every stroke limit holds kLimitMargin inside (it does not scale).
    double timeScalingRatios(std::vector<double> &perVariable, bool &strokeKept) const;
    //! A shape of the variables (at one second of moving time) with every piece at a limit, by
    //! local time scaling, and in `shortestMoving` the least moving time at which it keeps every
    //! limit kLimitMargin inside. Independent of the total time asked for; nullopt where no
    //! shape keeps the stroke.
    std::optional<std::vector<double>> limitShape(double &shortestMoving);

    // windowed.cpp
    //! Windowed optimisation for long scripts: alternately (1) scale whole blocks of intervals
    //! to move time between distant parts of the motion and (2) optimise overlapping windows of
    //! intervals with the accelerations a margin beyond them re-solved and those further out
    //! held. Every step is re-solved over the whole spline and kept only if the whole plan got
    //! better without breaking a limit, so the seams stay C2 and the result never gets worse.
    std::optional<Candidate> solveWindowed(PolicyKind kind, double total, std::vector<double> x);

    //! The stretches with a given moving time, for `kind` with total time `total`.
    std::vector<Stretch> stretchesFor(PolicyKind kind, double total) const;
    //! Adds one equality per stretch that has variables in [begin, end): its budget when all
    //! its variables are in the range, else the current sum of those that are (the others are
    //! held), so that every anchor stays where it is.
    template <class Index>
    void addStretches(detail::Subproblem &sp, std::size_t begin, std::size_t end,
                      const std::vector<double> &x, Index localIndex) const;
    //! Interval bounds of the timing, aimed 1e-7 inside so that the exact projection onto the
    //! anchors (candidate()) never carries an interval past its bound.
    double intervalMin(std::size_t k) const;
    double intervalMax(std::size_t k) const;
    //! Adds the timing's interval bounds to a problem over variables [begin, end): box bounds
    //! when each variable is a real interval, else linear constraints on their sums.
    template <class Index>
    void addIntervalBounds(detail::Subproblem &sp, std::size_t begin, std::size_t end,
                           Index localIndex) const;

    const PlanInput &m_in;
    KnotLayout m_layout;
    std::vector<Stretch> m_stretches;
    bool m_probing; //!< a probe of the min-time search: SLSQP only, no fallbacks
    ProgressTracker &m_progress;
    const std::atomic<bool> *m_cancel;
    SplineSystem m_sys;
    std::size_t m_realCount, m_n;
    BaseMap m_base;
    std::vector<double> m_caps;
    int m_evaluations = 0;
    bool m_cancelled = false;
    bool m_windowed = false;
    bool m_newton = false; //!< solveNewton() is running: its progress is m_sweepShare
    PlanStage m_stage = PlanStage::FirstSolve;
    int m_stageEvaluations = 0; //!< evaluations since the stage began
    double m_sweepShare = 0.0;  //!< share of the first windowed sweep (or Newton run) done (0..1)
};

template <class Index>
bool Planner::intervalTerms(std::size_t k, std::size_t begin, std::size_t end, Index localIndex,
                            detail::LinearConstraint &out) const
{
    for (std::size_t v = 0; v < m_base.columns.size(); ++v) {
        if (m_base.realInterval[v] != k)
            continue;
        if (v < begin || v >= end)
            return false;
        out.terms.push_back({localIndex(v), m_base.columnSum(v)});
    }
    return !out.terms.empty();
}

template <class Index>
void Planner::addCaps(detail::Subproblem &sp, std::size_t begin, std::size_t end, Index localIndex)
{
    for (std::size_t k = 0; k < m_caps.size(); ++k) {
        detail::LinearConstraint cap;
        if (!intervalTerms(k, begin, end, localIndex, cap))
            continue;
        // Real interval k is the sum of its knot intervals: sum_v columnSum(v) x_v.
        cap.bound = m_caps[k];
        sp.upperBounds.push_back(cap);
    }
}

template <class Index>
void Planner::addStretches(detail::Subproblem &sp, std::size_t begin, std::size_t end,
                           const std::vector<double> &x, Index localIndex) const
{
    for (const Stretch &st : m_stretches) {
        detail::LinearConstraint eq;
        bool complete = true;
        double sum = 0.0;
        for (std::size_t v = 0; v < m_base.columns.size(); ++v) {
            const std::size_t k = m_base.realInterval[v];
            if (k < st.first || k >= st.last)
                continue;
            if (v < begin || v >= end) {
                complete = false;
                continue;
            }
            eq.terms.push_back({localIndex(v), m_base.columnSum(v)});
            sum += m_base.columnSum(v) * x[v];
        }
        if (eq.terms.empty())
            continue;
        eq.bound = complete ? st.budget : sum;
        sp.equalities.push_back(eq);
    }
}

template <class Index>
void Planner::addIntervalBounds(detail::Subproblem &sp, std::size_t begin, std::size_t end,
                                Index localIndex) const
{
    if (m_in.timing.empty())
        return;
    for (std::size_t k = 0; k + 1 < m_in.viaPoints.size(); ++k) {
        const double lo = intervalMin(k), hi = intervalMax(k);
        if (!(lo > 0.0) && std::isinf(hi))
            continue;
        detail::LinearConstraint sum;
        if (!intervalTerms(k, begin, end, localIndex, sum))
            continue;
        if (m_base.perInterval()) {
            const std::size_t v = sum.terms.front().first;
            sp.lower[v] = std::max(sp.lower[v], lo);
            sp.upper[v] = std::min(sp.upper[v], hi);
            continue;
        }
        if (lo > 0.0) {
            sum.bound = lo;
            sp.lowerBounds.push_back(sum);
        }
        if (!std::isinf(hi)) {
            sum.bound = hi;
            sp.upperBounds.push_back(sum);
        }
    }
}

} // namespace bs::planner::detail
