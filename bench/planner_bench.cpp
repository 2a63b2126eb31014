// planner_bench: solve time, evaluations and jerk for 6 to 5000 via points under the fixed and
// weighted policies, without and with pins and holds, and summed over six scripts per size.
// Run: build/bin/planner_bench [--benchmark_repetitions=5]
#include "paper_data.h"
#include "planner/plan.h"
#include "random_script.h"

#include <benchmark/benchmark.h>

#include <string>

using namespace bs::planner;

namespace {

PlanInput input(int viaPoints, PolicyKind kind, VirtualKnots knots, bool timed = false)
{
    PlanInput in;
    // 6 via points: the paper's own example; more: a seeded random recording (0.6 s apart).
    in.viaPoints = viaPoints == 6 ? paper::kTable3 : testing_support::randomScript(viaPoints, 42);
    in.policy.kind = kind;
    in.policy.totalTime = viaPoints == 6 ? paper::kTotalTime : 0.6 * (viaPoints - 1);
    in.virtualKnots = knots;
    if (timed) {
        // A scene-synchronised script: a hold of 1 s every 20 via points, and a pin every 10 at
        // the time the ordinary spline with those holds arrives (a plan meeting them exists).
        in.timing.assign(in.viaPoints.size(), ViaPointTiming{});
        for (std::size_t v = 20; v + 1 < in.viaPoints.size(); v += 20)
            in.timing[v].hold = 1.0;
        in.policy.totalTime += totalHold(in.timing);
        PlanInput equal = in;
        equal.policy.kind = PolicyKind::Equal;
        equal.policy.totalTime = in.policy.totalTime * 1.5;
        const PlanResult r = bs::planner::plan(equal);
        for (std::size_t v = 10; v + 1 < in.viaPoints.size() && !r.arrivalTimes.empty(); v += 20)
            in.timing[v].arrival = r.arrivalTimes[v];
        in.policy.totalTime = equal.policy.totalTime;
    }
    return in;
}

void plan(benchmark::State &state)
{
    const auto in = input(static_cast<int>(state.range(0)), static_cast<PolicyKind>(state.range(1)),
                          static_cast<VirtualKnots>(state.range(2)), state.range(3) != 0);
    PlanResult r;
    for (auto _ : state) {
        r = bs::planner::plan(in);
        benchmark::DoNotOptimize(r.spline.knots().data());
    }
    if (r.status != PlanStatus::Ok)
        state.SkipWithError(r.message.c_str());
    state.counters["evaluations"] = r.evaluations;
    state.counters["jerk"] = r.jerk;
    state.counters["baseline_jerk"] = r.baselineJerk;
    state.counters["total_time_s"] = r.totalTime;
    state.counters["windowed"] = r.windowed ? 1 : 0;
}

void arguments(benchmark::internal::Benchmark *b)
{
    for (int kind : {int(PolicyKind::Fixed), int(PolicyKind::Weighted)})
        for (int m : {6, 100, 1000, 2000, 5000})
            b->Args({m, kind, int(VirtualKnots::Midpoint), 0});
    b->Args({6, int(PolicyKind::Fixed), int(VirtualKnots::Optimized), 0});
    // With pins and holds (issue 9).
    for (int kind : {int(PolicyKind::Fixed), int(PolicyKind::Weighted)})
        for (int m : {100, 1000})
            b->Args({m, kind, int(VirtualKnots::Midpoint), 1});
    b->ArgNames({"via", "policy", "knots", "timed"});
    b->Unit(benchmark::kMillisecond);
}

//! The smallest feasible total time of a random script (fixed policy), searched from T_min of
//! eq. (23) as the window's "Find shortest time" does.
void shortestTime(benchmark::State &state)
{
    PlanInput in =
        input(static_cast<int>(state.range(0)), PolicyKind::Fixed, VirtualKnots::Midpoint);
    in.policy.totalTime = minimumTotalTime(in.viaPoints, in.limits);
    ShortestTime r;
    for (auto _ : state) {
        r = bs::planner::shortestFeasibleTime(in);
        // Not DoNotOptimize(r.totalTime): its "+m,r" operand passes a double through an integer
        // register, and GCC 12 then stores garbage in it (the counter read 1.4e-312).
        benchmark::DoNotOptimize(r.evaluations);
    }
    if (r.status != PlanStatus::Ok)
        state.SkipWithError(r.message.c_str());
    state.counters["evaluations"] = r.evaluations;
    state.counters["total_time_s"] = r.totalTime;
}

//! Six random scripts of one size (seeds 42 and 1 to 5, 0.6 s per interval, or under `fixed`
//! 0.45 s, where hundreds of limits bind): the evaluations, which do not depend on the
//! machine, summed over them. One script per size (the plan rows) says little about how the
//! number of Newton steps grows with the size: it moves by 2x from one script to the next.
void scripts(benchmark::State &state)
{
    const int viaPoints = static_cast<int>(state.range(0));
    const double perInterval = 1e-3 * static_cast<double>(state.range(2));
    std::vector<PlanInput> inputs;
    for (unsigned seed : {42u, 1u, 2u, 3u, 4u, 5u}) {
        PlanInput in =
            input(viaPoints, static_cast<PolicyKind>(state.range(1)), VirtualKnots::Midpoint);
        in.viaPoints = testing_support::randomScript(viaPoints, seed);
        in.policy.totalTime = perInterval * (viaPoints - 1);
        inputs.push_back(std::move(in));
    }
    int evaluations = 0, windowed = 0;
    std::string failure;
    for (auto _ : state) {
        evaluations = windowed = 0;
        for (const PlanInput &in : inputs) {
            const PlanResult r = bs::planner::plan(in);
            if (r.status != PlanStatus::Ok && failure.empty())
                failure = r.message;
            evaluations += r.evaluations;
            windowed += r.windowed ? 1 : 0;
            benchmark::DoNotOptimize(r.spline.knots().data());
        }
    }
    if (!failure.empty())
        state.SkipWithError(failure.c_str());
    state.counters["evaluations"] = evaluations;
    state.counters["windowed"] = windowed;
}

} // namespace

BENCHMARK(plan)->Apply(arguments);
BENCHMARK(scripts)
    ->Apply([](benchmark::internal::Benchmark *b) {
        for (int via : {1000, 2000, 5000})
            for (PolicyKind kind : {PolicyKind::Fixed, PolicyKind::Weighted})
                b->Args({via, int(kind), 600});
        for (int via : {1000, 2000})
            b->Args({via, int(PolicyKind::Fixed), 450});
    })
    ->ArgNames({"via", "policy", "ms_per_interval"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(shortestTime)->Arg(100)->Arg(1000)->ArgName("via")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
