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

bool hasPins(const PlanInput &input)
{
    for (std::size_t v = 1; v < input.timing.size(); ++v)
        if (input.timing[v].pinned())
            return true;
    return false;
}

//! Whether via point `via` can be reached at `time` within the limits, with the pins before it
//! as in `base` and everything after it free: a probe of the weighted policy (no total time,
//! so the motion after the pin can always slow down).
PlanStatus probePin(const PlanInput &base, std::size_t via, double time, ProgressTracker &progress,
                    const std::atomic<bool> *cancel, int &evaluations)
{
    PlanInput probe = base;
    for (std::size_t v = via; v < probe.timing.size(); ++v)
        probe.timing[v].arrival = std::numeric_limits<double>::quiet_NaN();
    probe.timing[via].arrival = time;
    if (probe.policy.kind != PolicyKind::Weighted) {
        probe.policy.kind = PolicyKind::Weighted;
        probe.policy.timeWeight = 1.0;
        probe.policy.jerkWeight = TimePolicy{}.jerkWeight;
    }
    if (checkInput(probe))
        return PlanStatus::InputError;
    const PlanResult r = planImpl(probe, progress, cancel, true);
    evaluations += r.evaluations;
    return r.status;
}

//! For an infeasible plan with pins: in time order, each pin that cannot be met with the ones
//! before it (those met at their times, those not at their earliest), and the earliest arrival
//! that can, found by growing the time from the previous anchor by 1.5 and bisecting to 0.1 %.
std::vector<UnmetPin> findUnmetPins(const PlanInput &input, ProgressTracker &progress,
                                    const std::atomic<bool> *cancel, int &evaluations,
                                    bool &cancelled)
{
    std::vector<UnmetPin> out;
    PlanInput base = input;
    double previous = 0.0;
    for (std::size_t via = 1; via < input.timing.size(); ++via) {
        if (!input.timing[via].pinned())
            continue;
        const double pin = input.timing[via].arrival;
        progress.beginProbe(0.0, 1.0);
        PlanStatus st = probePin(base, via, pin, progress, cancel, evaluations);
        if (st == PlanStatus::Cancelled) {
            cancelled = true;
            return out;
        }
        if (st == PlanStatus::Ok) {
            previous = pin;
            continue;
        }
        UnmetPin miss{static_cast<int>(via), pin, std::numeric_limits<double>::quiet_NaN()};
        double lo = pin, hi = pin;
        bool found = false;
        for (int i = 0; i < 12 && !found; ++i) {
            hi = previous + (hi - previous) * 1.5;
            st = probePin(base, via, hi, progress, cancel, evaluations);
            if (st == PlanStatus::Cancelled) {
                cancelled = true;
                return out;
            }
            if (st == PlanStatus::Ok)
                found = true;
            else
                lo = hi;
        }
        if (found) {
            while (hi - lo > 1e-3 * hi) {
                const double mid = 0.5 * (lo + hi);
                st = probePin(base, via, mid, progress, cancel, evaluations);
                if (st == PlanStatus::Cancelled) {
                    cancelled = true;
                    return out;
                }
                (st == PlanStatus::Ok ? hi : lo) = mid;
            }
            miss.earliest = hi;
            base.timing[via].arrival = hi; // the later pins are judged from here
            previous = hi;
        } else {
            previous = pin;
        }
        out.push_back(miss);
    }
    return out;
}

//! The least total time the timing allows at the velocity limits: the last pin (or the start),
//! the holds from there on and T_min of eq. (23) over the rest of the motion. Below it a fixed
//! total time is an input error; at it, nothing is feasible.
double earliestTotalTime(const PlanInput &input)
{
    std::size_t from = 0;
    double at = 0.0;
    for (std::size_t v = 1; v < input.timing.size(); ++v)
        if (input.timing[v].pinned()) {
            from = v;
            at = input.timing[v].arrival;
        }
    double holds = 0.0;
    for (std::size_t v = from; v < input.timing.size(); ++v)
        holds += input.timing[v].hold;
    const std::vector<CylinderValues> rest(input.viaPoints.begin() + static_cast<long>(from),
                                           input.viaPoints.end());
    return at + holds + (rest.size() >= 2 ? minimumTotalTime(rest, input.limits) : 0.0);
}

//! shortestFeasibleTime() on a shared tracker; `input.policy.totalTime` is taken as infeasible.
ShortestTime searchShortestTime(const PlanInput &input, ProgressTracker &progress,
                                const std::atomic<bool> *cancel)
{
    ShortestTime out;
    PlanInput probe = input;
    if (probe.policy.kind != PolicyKind::Fixed && probe.policy.kind != PolicyKind::Equal)
        probe.policy.kind = PolicyKind::Fixed;
    // The search starts where the timing is consistent: no earlier than the velocity bound of
    // the stretch after the last pin (checkInput words anything else that is wrong).
    probe.policy.totalTime = std::max(probe.policy.totalTime, earliestTotalTime(probe));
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
    // For the fixed policy, where scaling time keeps the limits, the shortest time is found
    // directly, by a barrier from a shape with every piece at a limit, and a plan of any time
    // from there on starts from its shape when it finds none itself (docs/planner.md, "The
    // shortest feasible time"). (Below the time asked for it would contradict that time's
    // plan: then the probes decide.)
    if (probe.policy.kind == PolicyKind::Fixed) {
        // (Its progress is the whole search's; in the rare run where the probes follow, the
        // progress waits at where it got until they pass it.)
        progress.beginProbe(0.0, 1.0);
        detail::Planner shaper(probe, progress, cancel, true);
        const double shortestTotal = shaper.searchedShortestTime();
        out.evaluations += shaper.evaluations();
        if (shaper.isCancelled())
            return cancelled();
        if (shortestTotal >= probe.policy.totalTime) {
            out.status = PlanStatus::Ok;
            out.totalTime = shortestTotal;
            return out;
        }
    }
    // Elsewhere, probes: the search's share of the progress: growing T its first 30 %, the
    // bisection the rest.
    constexpr int kGrowSteps = 12;
    constexpr double kGrowShare = 0.3;
    double lo = probe.policy.totalTime, hi = lo;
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
    // Bisect to 0.1 % of the total time.
    int steps = 1;
    for (double width = hi - lo; width > kShortestTimeTolerance * lo; width *= 0.5)
        ++steps;
    for (int k = 0; hi - lo > kShortestTimeTolerance * hi; ++k) {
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
    result.realIntervals = planner.layout().realIntervals(best->h);
    result.arrivalTimes = result.spline.arrivalTimes();
    result.holds = result.spline.holds();
    result.totalTime = best->spline.totalTime();
    result.jerk = best->spline.jerkIntegral();
    result.algorithm = best->algorithm;
    result.maxVelocity = best->verification.maxVelocity;
    result.maxAcceleration = best->verification.maxAcceleration;
    // The baseline: the paper's ordinary spline with equal intervals and the same total time.
    const double holds = totalHold(input.timing);
    if (auto base = buildSpline(input.viaPoints, planner.equalIntervals(result.totalTime - holds),
                                input.boundary, planner.layout())) {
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
    // Pins the limits do not allow, each with the earliest arrival they do allow.
    if (!probing && input.solver.findUnmetPins && hasPins(input)) {
        bool cancelled = false;
        result.unmetPins = findUnmetPins(input, progress, cancel, result.evaluations, cancelled);
        if (cancelled) {
            result.status = PlanStatus::Cancelled;
            result.message = kCancelled;
            return finish();
        }
        for (const UnmetPin &u : result.unmetPins) {
            std::ostringstream s;
            s << "; via point " << u.viaPoint + 1 << " is pinned at " << u.pinned << " s";
            if (std::isfinite(u.earliest))
                s << ", the earliest arrival within the limits is " << std::setprecision(4)
                  << u.earliest << " s";
            result.message += s.str();
        }
    }
    // For a given T, look for the smallest total time that the planner can plan feasibly (no
    // total time helps a pin that cannot be met).
    if ((kind == PolicyKind::Fixed || kind == PolicyKind::Equal) && !probing &&
        input.solver.searchMinFeasibleTime && result.unmetPins.empty()) {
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
