// planner_bench: solve time, evaluations and jerk for 6, 100 and 1000 via points under the
// fixed and weighted policies. Run: build/bin/planner_bench [--benchmark_repetitions=5]
#include "paper_data.h"
#include "planner/plan.h"
#include "random_script.h"

#include <benchmark/benchmark.h>

using namespace bs::planner;

namespace {

PlanInput input(int viaPoints, PolicyKind kind, VirtualKnots knots)
{
    PlanInput in;
    // 6 via points: the paper's own example; more: a seeded random recording (0.6 s apart).
    in.viaPoints = viaPoints == 6 ? paper::kTable3 : testing_support::randomScript(viaPoints, 42);
    in.policy.kind = kind;
    in.policy.totalTime = viaPoints == 6 ? paper::kTotalTime : 0.6 * (viaPoints - 1);
    in.virtualKnots = knots;
    return in;
}

void plan(benchmark::State &state)
{
    const auto in = input(static_cast<int>(state.range(0)), static_cast<PolicyKind>(state.range(1)),
                          static_cast<VirtualKnots>(state.range(2)));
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
        for (int m : {6, 100, 1000})
            b->Args({m, kind, int(VirtualKnots::Midpoint)});
    b->Args({6, int(PolicyKind::Fixed), int(VirtualKnots::Optimized)});
    b->ArgNames({"via", "policy", "knots"});
    b->Unit(benchmark::kMillisecond);
}

} // namespace

BENCHMARK(plan)->Apply(arguments);
BENCHMARK_MAIN();
