// export_bench: writing and verifying the motion file of a long script (issue 12). The script is
// a seeded random joint-space recording (tests/planner/random_script.h, seed 42), 1.6 s per
// interval; 376 via points make 10 minutes. Planned once; then each iteration exports it at
// 1000 Hz (bs::exportPlan, as --export does after planning) or verifies the file written
// (bs::verifyMotionFile, as --verify). Run:
//   build/bin/export_bench --benchmark_repetitions=5
//   build/bin/export_bench --write-project=P.json   (the project, for timing the command line)
#include "model/document.h"
#include "model/motion_verify.h"
#include "model/pipeline.h"
#include "model/project.h"
#include "random_script.h"

#include <QCoreApplication>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <memory>

namespace {

constexpr double kIntervalS = 1.6;
constexpr double kRateHz = 1000.0;

bs::Project longProject(int viaPoints)
{
    QString error;
    bs::Project project = *bs::Document::newProject(QStringLiteral("g-balance"), &error);
    project.name = QStringLiteral("Export benchmark, %1 via points").arg(viaPoints);
    project.space = bs::ViaPointSpace::Joint;
    project.viaPoints.clear();
    for (const auto &lengths : testing_support::randomScript(viaPoints, 42))
        project.viaPoints.push_back(lengths);
    project.policy.kind = bs::planner::PolicyKind::Fixed;
    project.policy.totalTime = kIntervalS * (viaPoints - 1);
    return project;
}

//! One planned script and the folder its exports go to.
struct Planned
{
    bs::ExportRequest request;
    QTemporaryDir dir;
};

std::unique_ptr<Planned> planned(int viaPoints, bs::ExportFormat format, const char *name)
{
    auto p = std::make_unique<Planned>();
    p->request.project = longProject(viaPoints);
    QString error;
    const auto input = bs::toPlanInput(p->request.project, QStringLiteral("bench"), &error);
    if (!input)
        return nullptr;
    p->request.input = std::make_shared<bs::planner::PlanInput>(*input);
    p->request.result =
        std::make_shared<bs::planner::PlanResult>(bs::planner::plan(*p->request.input));
    p->request.target.outputPath = p->dir.filePath(QLatin1String(name));
    p->request.target.format = format;
    p->request.rateHz = kRateHz;
    return p;
}

void exportMotion(benchmark::State &state, bs::ExportFormat format, const char *name)
{
    const auto p = planned(int(state.range(0)), format, name);
    if (!p) {
        state.SkipWithError("the script cannot be planned");
        return;
    }
    bs::ExportResult r;
    for (auto _ : state) {
        r = bs::exportPlan(p->request);
        if (!r.ok) {
            state.SkipWithError(qPrintable(r.message));
            return;
        }
    }
    state.counters["samples"] = double(r.samples);
    state.counters["length_s"] = r.totalTime;
}

void verifyMotion(benchmark::State &state, bs::ExportFormat format, const char *name)
{
    const auto p = planned(int(state.range(0)), format, name);
    const bs::ExportResult written = p ? bs::exportPlan(p->request) : bs::ExportResult{};
    if (!written.ok) {
        state.SkipWithError("the script cannot be exported");
        return;
    }
    bs::MotionCheck check;
    for (auto _ : state) {
        check = bs::verifyMotionFile(p->request.target.outputPath);
        if (!check.ok) {
            state.SkipWithError(qPrintable(check.message));
            return;
        }
    }
    state.counters["samples"] = double(check.samples);
}

void exportJson(benchmark::State &state)
{
    exportMotion(state, bs::ExportFormat::Motion, "m.motion.json");
}
void verifyJson(benchmark::State &state)
{
    verifyMotion(state, bs::ExportFormat::Motion, "m.motion.json");
}
void exportCsv(benchmark::State &state)
{
    exportMotion(state, bs::ExportFormat::Csv, "m.csv");
}
void verifyCsv(benchmark::State &state)
{
    verifyMotion(state, bs::ExportFormat::Csv, "m.csv");
}

void lengths(benchmark::internal::Benchmark *b)
{
    // 1 and 10 minutes at 1000 Hz.
    b->Arg(39)->Arg(376)->ArgName("via")->Unit(benchmark::kMillisecond)->UseRealTime();
}

} // namespace

BENCHMARK(exportJson)->Apply(lengths);
BENCHMARK(verifyJson)->Apply(lengths);
BENCHMARK(exportCsv)->Apply(lengths);
BENCHMARK(verifyCsv)->Apply(lengths);

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("balance-studio"));
    for (int i = 1; i < argc; ++i) {
        constexpr const char *kWrite = "--write-project=";
        if (std::strncmp(argv[i], kWrite, std::strlen(kWrite)) != 0)
            continue;
        QString error;
        if (!bs::saveProject(longProject(376),
                             QString::fromLocal8Bit(argv[i] + std::strlen(kWrite)), &error)) {
            std::fprintf(stderr, "%s\n", qPrintable(error));
            return 1;
        }
        return 0;
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
