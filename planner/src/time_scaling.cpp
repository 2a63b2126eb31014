// The shape the limits give a motion, for the shortest-time search (docs/planner.md, "The
// shortest feasible time"). With the motion's ends (and every join of its moves) at rest, running
// the moving pieces c times slower keeps the path and divides every velocity by c and every knot
// acceleration by c^2 (eq. (11)-(13) are homogeneous in h that way; Hollerbach, "Dynamic scaling
// of manipulator trajectories", 1984). So each shape of the intervals has its own shortest time in
// closed form, and a shape whose every piece is at a limit is a good one.
#include "solver.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bs::planner::detail {

namespace {

//! Iterations of the local time scaling, and the relative gain of the shortest time over the
//! last kSettleWindow of them below which it has settled.
constexpr int kShapeIterations = 100;
constexpr int kSettleWindow = 10;
constexpr double kSettleGain = 1e-6;
//! How far inside the stroke a shape must keep (it does not scale), so that the barrier, which
//! aims every limit kLimitMargin inside, starts strictly within it.
constexpr double kStrokeRoom = 10.0 * kLimitMargin;
//! How much slower than the shape's own shortest time the barrier starts: every velocity and
//! acceleration limit then has room (g <= about -0.06), where the barrier's Newton steps are
//! well conditioned. With 1e-5 of room, the 1000-point benchmark script took 2.5 times the
//! evaluations for the same answer.
constexpr double kStartRoom = 3e-2;

} // namespace

bool Planner::timeScalingApplies(PolicyKind kind) const
{
    // A pin fixes when a via point is reached and an interval bound a length: neither scales.
    // Non-zero boundary velocities or accelerations would not scale with the motion either.
    // (The first via point's arrival is the start, 0, whether or not it is pinned there.)
    const auto &timing = m_in.timing;
    return kind == PolicyKind::Fixed && m_in.boundary == Boundary{} &&
           std::none_of(timing.begin(), timing.end(),
                        [](const ViaPointTiming &t) { return t.bounded(); }) &&
           std::none_of(timing.begin() + std::min<std::ptrdiff_t>(1, std::ssize(timing)),
                        timing.end(), [](const ViaPointTiming &t) { return t.pinned(); });
}

double Planner::timeScalingRatios(std::vector<double> &perVariable, bool &strokeKept) const
{
    // Per piece: the factor its time must grow by for its own limits, |v| / VC (eq. (18)) and
    // sqrt(|M| / AC) at its knots (eq. (19)); the stroke does not scale.
    std::vector<double> perPiece(m_n, 0.0);
    double d[5];
    strokeKept = true;
    for (std::size_t i = 0; i < m_n; ++i)
        for (int j = 0; j < kCylinders; ++j) {
            const double gv =
                limitValue(m_sys, {LimitConstraint::Velocity, j, i}, m_in.limits, 0.0, d);
            perPiece[i] = std::max(perPiece[i], std::sqrt(std::max(gv + 1.0, 0.0)));
            for (const std::size_t k : {i, i + 1}) {
                if (k == 0 || k == m_n)
                    continue; // the motion's ends: at rest
                const double ga =
                    limitValue(m_sys, {LimitConstraint::Acceleration, j, k}, m_in.limits, 0.0, d);
                perPiece[i] = std::max(perPiece[i], std::sqrt(std::sqrt(std::max(ga + 1.0, 0.0))));
            }
            if (positionBound(m_sys.piece(j, i), m_in.limits, 0.0) > -kStrokeRoom &&
                limitValue(m_sys, {LimitConstraint::Position, j, i}, m_in.limits, 0.0, d) >
                    -kStrokeRoom)
                strokeKept = false;
        }
    double largest = 0.0;
    perVariable.assign(m_base.columns.size(), 0.0);
    for (std::size_t v = 0; v < m_base.columns.size(); ++v) {
        for (const auto &[p, c] : m_base.columns[v])
            perVariable[v] = std::max(perVariable[v], perPiece[p]);
        largest = std::max(largest, perVariable[v]);
    }
    return largest;
}

std::optional<std::vector<double>> Planner::limitShape(double &shortestMoving)
{
    shortestMoving = std::numeric_limits<double>::infinity();
    // From intervals in proportion to the busiest cylinder's travel at full speed, half-way to
    // equal, over the velocity bound of eq. (23) (nothing here depends on the T asked for, so the
    // search and a plan of the time it found compute the same shape, bit for bit).
    std::vector<double> real = travelAtFullSpeed();
    const double sum = std::accumulate(real.begin(), real.end(), 0.0);
    if (!(sum > 0.0))
        return std::nullopt;
    const double mean = sum / static_cast<double>(m_realCount);
    for (double &r : real)
        r = 0.5 * r + 0.5 * mean;
    std::vector<double> x = m_base.variables(real), ratios, best;
    std::vector<double> history;
    // Each variable's time grows or shrinks by the square root of what its own pieces ask
    // (a factor between 1/2 and 2 a step): the pieces that break a limit get time, those with
    // room give it up, until every piece is at a limit. Every iterate's shape, scaled by its
    // largest ratio, keeps the limits: the best one is kept.
    for (int it = 0; it < kShapeIterations; ++it) {
        if (isCancelled())
            return std::nullopt;
        m_sys.h() = m_base.intervals(x, m_n);
        if (!m_sys.solveAll())
            return std::nullopt;
        bool strokeKept = false;
        const double largest = timeScalingRatios(ratios, strokeKept);
        double moving = 0.0;
        for (std::size_t v = 0; v < x.size(); ++v)
            moving += m_base.columnSum(v) * x[v];
        const double shortest = moving * largest;
        if (strokeKept && largest > 0.0 && shortest < shortestMoving) {
            shortestMoving = shortest;
            best = x;
            for (double &b : best)
                b /= moving; // the shape at one second of moving time
        }
        history.push_back(shortestMoving);
        if (it >= kSettleWindow &&
            history[it - kSettleWindow] - shortestMoving <= kSettleGain * shortestMoving)
            break;
        // Never below twice the shortest interval Newton's method allows (minimumInterval()),
        // which scales with the moving time as the shape does: the barrier starts inside it.
        const double hMin = 2.0 * minimumInterval(totalHold(m_in.timing) + moving);
        for (std::size_t v = 0; v < x.size(); ++v)
            if (ratios[v] > 0.0)
                x[v] = std::max(m_base.lowerBound(v, hMin),
                                x[v] * std::clamp(std::sqrt(ratios[v]), 0.5, 2.0));
    }
    if (best.empty())
        return std::nullopt;
    // 2 kLimitMargin further, so that every limit is kept kLimitMargin inside (eq. (18): the
    // velocities scale as 1/c, the accelerations as 1/c^2; 1 / (1 + 2e) < 1 - e).
    shortestMoving *= 1.0 + 2.0 * kLimitMargin;
    return best;
}

std::optional<std::vector<double>> Planner::shortestShape(double &shortestTotal, bool *converged)
{
    if (converged)
        *converged = false;
    shortestTotal = std::numeric_limits<double>::quiet_NaN();
    if (!timeScalingApplies(PolicyKind::Fixed) ||
        !newtonApplies(PolicyKind::Fixed, m_base.columns.size()))
        return std::nullopt;
    double shapeMoving = 0.0;
    auto shape = limitShape(shapeMoving);
    if (!shape)
        return std::nullopt;
    const double holds = totalHold(m_in.timing);
    // From the shape at its own time (every limit kept kLimitMargin inside), the logarithmic
    // barrier of min T subject to the limits.
    std::vector<double> start = *shape, shortest;
    for (double &v : start)
        v *= shapeMoving * (1.0 + kStartRoom);
    bool settled = false;
    m_newton = true;
    solveNewton(PolicyKind::Fixed, holds + shapeMoving, start, settled, NewtonRun::ShortestTime,
                &shortest);
    m_newton = false;
    if (m_cancelled)
        return std::nullopt;
    if (shortest.empty()) { // the shape itself, then
        shortestTotal = holds + shapeMoving;
        return shape;
    }
    if (converged)
        *converged = settled;
    double moving = 0.0;
    for (std::size_t v = 0; v < shortest.size(); ++v)
        moving += m_base.columnSum(v) * shortest[v];
    for (double &v : shortest)
        v /= moving;
    shortestTotal = holds + moving;
    return shortest;
}

double Planner::searchedShortestTime()
{
    double shortestTotal = 0.0;
    bool converged = false;
    const auto shape = shortestShape(shortestTotal, &converged);
    if (!shape || !converged)
        return std::numeric_limits<double>::quiet_NaN();
    // Not taken on trust: the plan of that time from the shape, through the independent check.
    std::vector<double> x = *shape;
    for (double &v : x)
        v *= shortestTotal - totalHold(m_in.timing);
    const auto spline =
        buildSpline(m_in.viaPoints, m_base.intervals(x, m_n), m_in.boundary, m_layout);
    if (!spline || !verify(*spline, m_in.viaPoints, m_in.limits, m_in.boundary).ok)
        return std::numeric_limits<double>::quiet_NaN();
    return shortestTotal;
}

} // namespace bs::planner::detail
