// plan(): checks the input, runs the planner for the policy, verifies the result, compares it
// with the equal baseline and, for an infeasible fixed T, searches the smallest feasible T.
// The parts: input_check.cpp (checkInput), solver.cpp (the whole-problem solve), windowed.cpp
// (the windowed solve for long scripts).
#include "planner/plan.h"

#include "solver.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace bs::planner {

using detail::Planner;
using detail::ProgressTracker;

double minimumTotalTime(const std::vector<CylinderValues> &viaPoints, const Limits &limits,
                        int *cylinder)
{
    double best = 0.0;
    int arg = 0;
    for (int j = 0; j < kCylinders; ++j) {
        double travel = 0.0;
        for (std::size_t i = 0; i + 1 < viaPoints.size(); ++i)
            travel += std::abs(viaPoints[i + 1][j] - viaPoints[i][j]);
        const double t = travel / limits.velocity[j]; // eq. (23)
        if (t > best) {
            best = t;
            arg = j;
        }
    }
    if (cylinder)
        *cylinder = arg;
    return best;
}

namespace {

using Clock = std::chrono::steady_clock;

constexpr const char *kCancelled = "planning was cancelled";

std::string describe(const Violation &v)
{
    std::ostringstream s;
    s << "cylinder " << v.cylinder + 1 << " at t = " << std::fixed << std::setprecision(3) << v.time
      << " s: " << toString(v.quantity) << " " << std::setprecision(1) << v.value;
    switch (v.quantity) {
    case Quantity::Velocity:
        s << " mm/s exceeds the limit " << v.limit << " mm/s";
        break;
    case Quantity::Acceleration:
        s << " mm/s^2 exceeds the limit " << v.limit << " mm/s^2";
        break;
    case Quantity::Position:
        s << " mm is outside the stroke (limit " << v.limit << " mm)";
        break;
    default:
        s << " (expected " << v.limit << ")";
        break;
    }
    return s.str();
}

PlanResult planImpl(const PlanInput &input, ProgressTracker &progress,
                    const std::atomic<bool> *cancel, bool probing);

//! shortestFeasibleTime() on a shared tracker; `input.policy.totalTime` is taken as infeasible.
ShortestTime searchShortestTime(const PlanInput &input, ProgressTracker &progress,
                                const std::atomic<bool> *cancel)
{
    ShortestTime out;
    PlanInput probe = input;
    if (probe.policy.kind != PolicyKind::Fixed && probe.policy.kind != PolicyKind::Equal)
        probe.policy.kind = PolicyKind::Fixed;
    if (InputError error = checkInput(probe)) {
        out.status = PlanStatus::InputError;
        out.message = error.message;
        out.inputError = std::move(error);
        return out;
    }
    auto cancelled = [&out] {
        out.status = PlanStatus::Cancelled;
        out.message = kCancelled;
        out.totalTime = std::numeric_limits<double>::quiet_NaN();
        return out;
    };
    // The search's share of the progress: growing T its first 30 %, the bisection the rest.
    constexpr int kGrowSteps = 12;
    constexpr double kGrowShare = 0.3;
    double lo = input.policy.totalTime, hi = lo;
    bool found = false;
    for (int i = 0; i < kGrowSteps && !found; ++i) {
        hi *= 1.5;
        probe.policy.totalTime = hi;
        progress.beginProbe(kGrowShare * i / kGrowSteps, kGrowShare * (i + 1) / kGrowSteps);
        const auto r = planImpl(probe, progress, cancel, true);
        out.evaluations += r.evaluations;
        if (r.status == PlanStatus::Cancelled)
            return cancelled();
        if (r.status == PlanStatus::Ok)
            found = true;
        else
            lo = hi;
    }
    if (!found) {
        out.status = PlanStatus::Infeasible;
        out.message = "no total time up to " + std::to_string(hi) + " s was found feasible";
        return out;
    }
    // Bisect to 1 % of the total time.
    int steps = 1;
    for (double width = hi - lo; width > 0.01 * lo; width *= 0.5)
        ++steps;
    for (int k = 0; hi - lo > 0.01 * hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        probe.policy.totalTime = mid;
        const double at = std::min(k, steps - 1);
        progress.beginProbe(kGrowShare + (1.0 - kGrowShare) * at / steps,
                            kGrowShare + (1.0 - kGrowShare) * (at + 1) / steps);
        const auto r = planImpl(probe, progress, cancel, true);
        out.evaluations += r.evaluations;
        // A cancelled probe decides nothing: the bracket found so far is not the answer.
        if (r.status == PlanStatus::Cancelled)
            return cancelled();
        (r.status == PlanStatus::Ok ? hi : lo) = mid;
    }
    out.status = PlanStatus::Ok;
    out.totalTime = hi;
    return out;
}

PlanResult planImpl(const PlanInput &input, ProgressTracker &progress,
                    const std::atomic<bool> *cancel, bool probing)
{
    const auto started = Clock::now();
    PlanResult result;
    result.policy = input.policy.kind;
    auto finish = [&]() -> PlanResult {
        result.solveMs = std::chrono::duration<double, std::milli>(Clock::now() - started).count();
        return std::move(result);
    };
    if (InputError error = checkInput(input)) {
        result.status = PlanStatus::InputError;
        result.message = error.message;
        result.inputError = std::move(error);
        return finish();
    }
    result.tMin = minimumTotalTime(input.viaPoints, input.limits, &result.tMinCylinder);

    Planner planner(input, progress, cancel, probing);
    const PolicyKind kind = input.policy.kind;
    auto best = planner.solve(kind, input.policy.totalTime);
    result.evaluations = planner.evaluations();
    result.windowed = planner.windowed();
    // Read the flag once more: a cancel after the last evaluation still ends the run as
    // cancelled, never as a verdict on a half-finished solve.
    if (planner.isCancelled()) {
        result.status = PlanStatus::Cancelled;
        result.message = kCancelled;
        return finish();
    }
    if (!best || best->spline.empty()) {
        result.status = PlanStatus::Infeasible;
        result.message = "the spline system could not be solved for these intervals";
        return finish();
    }
    result.spline = best->spline;
    result.realIntervals = realIntervalsOf(best->h);
    result.arrivalTimes = result.spline.arrivalTimes();
    result.holds = result.spline.holds();
    result.totalTime = best->spline.totalTime();
    result.jerk = best->spline.jerkIntegral();
    result.algorithm = best->algorithm;
    result.maxVelocity = best->verification.maxVelocity;
    result.maxAcceleration = best->verification.maxAcceleration;
    // The baseline: the paper's ordinary spline with equal intervals and the same total time.
    if (auto base = buildSpline(input.viaPoints, planner.equalIntervals(result.totalTime),
                                input.boundary)) {
        result.baseline = *base;
        result.baselineJerk = base->jerkIntegral();
        result.baselineFeasible = verify(*base, input.viaPoints, input.limits, input.boundary).ok;
    }
    if (best->verification.ok) {
        result.status = PlanStatus::Ok;
        return finish();
    }
    result.status = PlanStatus::Infeasible;
    result.violations = best->verification.violations;
    result.message = "no plan within the limits: " + describe(result.violations.front());
    // For a given T, look for the smallest total time that the planner can plan feasibly.
    if ((kind == PolicyKind::Fixed || kind == PolicyKind::Equal) && !probing &&
        input.solver.searchMinFeasibleTime) {
        PlanInput from = input;
        from.policy.totalTime = result.totalTime;
        const ShortestTime found = searchShortestTime(from, progress, cancel);
        result.evaluations += found.evaluations;
        if (found.status == PlanStatus::Cancelled) {
            result.status = PlanStatus::Cancelled;
            result.message = kCancelled;
            return finish();
        }
        if (found.status == PlanStatus::Ok) {
            result.minFeasibleTime = found.totalTime;
            std::ostringstream s;
            s << "; the smallest total time found feasible is " << std::setprecision(4)
              << found.totalTime << " s";
            result.message += s.str();
        }
    }
    return finish();
}

} // namespace

ShortestTime shortestFeasibleTime(const PlanInput &input, const ProgressCallback &progress,
                                  const std::atomic<bool> *cancel)
{
    ProgressTracker tracker(progress, 0.0);
    return searchShortestTime(input, tracker, cancel);
}

PlanResult plan(const PlanInput &input, const ProgressCallback &progress,
                const std::atomic<bool> *cancel)
{
    // The plan's own stages take the first 70 % of the progress, a search the rest.
    ProgressTracker tracker(progress, 0.7);
    return planImpl(input, tracker, cancel, false);
}

} // namespace bs::planner
