// recovery_bench: what an autosave costs (issue 14). A recording imported at a short interval
// makes the largest projects: a seeded random joint-space script (tests/planner/random_script.h,
// seed 7) with every via point pinned, as --import-recording writes them; 72 000 via points are an
// hour at 0.05 s. serializeProject runs on the GUI thread (the document is read there); the
// atomic write of its bytes (writeFileAtomically, QSaveFile) runs on the window's autosave thread.
//   build/bin/recovery_bench --benchmark_repetitions=5
#include "model/atomic_file.h"
#include "model/document.h"
#include "model/project.h"
#include "model/recovery.h"
#include "random_script.h"

#include <QCoreApplication>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

namespace {

constexpr double kIntervalS = 0.05;

bs::Project importedProject(int viaPoints)
{
    QString error;
    bs::Project project = *bs::Document::newProject(QStringLiteral("g-balance"), &error);
    project.name = QStringLiteral("Recovery benchmark, %1 via points").arg(viaPoints);
    project.space = bs::ViaPointSpace::Joint;
    project.viaPoints.clear();
    for (const auto &lengths : testing_support::randomScript(viaPoints, 7))
        project.viaPoints.push_back(lengths);
    for (int i = 0; i < viaPoints; ++i) {
        bs::planner::ViaPointTiming timing;
        timing.arrival = kIntervalS * i;
        project.timing.push_back(timing);
    }
    project.policy.kind = bs::planner::PolicyKind::Fixed;
    project.policy.totalTime = kIntervalS * (viaPoints - 1);
    return project;
}

void BM_SerializeProject(benchmark::State &state)
{
    const bs::Project project = importedProject(static_cast<int>(state.range(0)));
    qint64 bytes = 0;
    for (auto _ : state) {
        const QByteArray text = bs::serializeProject(project);
        bytes = text.size();
        benchmark::DoNotOptimize(text.data());
    }
    state.counters["MB"] = double(bytes) / 1e6;
}

void BM_CopyProject(benchmark::State &state)
{
    const bs::Project project = importedProject(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        bs::Project copy = project;
        benchmark::DoNotOptimize(copy.viaPoints.data());
    }
}

void BM_WriteRecoveryFile(benchmark::State &state)
{
    const bs::Project project = importedProject(static_cast<int>(state.range(0)));
    const QByteArray contents = bs::recoveryFileContents({QStringLiteral("/tmp/p.json"),
                                                          QStringLiteral("p.json"),
                                                          QDateTime::currentDateTimeUtc(),
                                                          {}},
                                                         bs::serializeProject(project));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("1-1.recovery"));
    for (auto _ : state) {
        QString error;
        if (!bs::writeFileAtomically(path, contents, &error))
            state.SkipWithError(error.toUtf8().constData());
    }
    state.counters["MB"] = double(contents.size()) / 1e6;
}

BENCHMARK(BM_SerializeProject)->Arg(1000)->Arg(72000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CopyProject)->Arg(1000)->Arg(72000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteRecoveryFile)->Arg(1000)->Arg(72000)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication application(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
