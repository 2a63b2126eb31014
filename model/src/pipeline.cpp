// The plan-and-export pipeline (model/pipeline.h): one load, one plan, one way to write a file.
#include "model/pipeline.h"

#include "model/session_input.h"

#include "model/gltf_export.h"
#include "model/messages.h"
#include "model/scene_link.h"

#include "input_file.h"
#include "project_reader.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <exception>

namespace bs {

namespace {

struct PipelineText
{
    Q_DECLARE_TR_FUNCTIONS(bs::Pipeline)
};

bool cancelled(const std::atomic<bool> *cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}

//! The overrides applied to `project`; "" or why they cannot mean anything for it.
QString applyOverrides(const PlanRequest &request, Project &project)
{
    using planner::PolicyKind;
    planner::TimePolicy &policy = project.policy;
    if (request.policy)
        policy.kind = *request.policy;
    const bool usesTotalTime = policy.kind == PolicyKind::Fixed || policy.kind == PolicyKind::Equal;
    if (request.totalTime) {
        if (!usesTotalTime)
            return PipelineText::tr("a total time applies to the fixed and equal policies only, "
                                    "but the policy is %1")
                .arg(QLatin1String(planner::toString(policy.kind)));
        policy.totalTime = *request.totalTime;
    } else if (request.policy && usesTotalTime && !(policy.totalTime > 0.0)) {
        return PipelineText::tr("%1: the policy %2 needs a total time, and the project gives none")
            .arg(request.projectPath, QLatin1String(planner::toString(policy.kind)));
    }
    if (request.findShortestTime && policy.kind != PolicyKind::Fixed)
        return PipelineText::tr("the shortest feasible time is searched for the fixed policy "
                                "only, but the policy is %1")
            .arg(QLatin1String(planner::toString(policy.kind)));
    return QString();
}

ExportResult exportFailed(const QString &message)
{
    ExportResult result;
    result.message = message.simplified();
    return result;
}

ExportResult exportCancelled()
{
    ExportResult result;
    result.cancelled = true;
    result.message = PipelineText::tr("The export was cancelled; nothing was written.");
    return result;
}

ExportResult exportUnchecked(const ExportRequest &request)
{
    const ExportTarget &target = request.target;
    const ExportCheck check = request.checked
                                  ? *request.checked
                                  : checkExportTarget(target, request.project, request.projectPath);
    if (!check.error.isEmpty())
        return exportFailed(check.error);
    if (!request.input || !request.result)
        return exportFailed(
            PipelineText::tr("%1: there is no plan to export").arg(target.outputPath));
    const QString source =
        request.projectPath.isEmpty() ? request.project.name : request.projectPath;
    QString error;
    const std::optional<Motion> motion = buildMotion(
        request.project, *request.input, *request.result, request.rateHz, check.scene, source,
        &error, request.segments ? *request.segments : std::vector<planner::SegmentPlan>{});
    if (!motion)
        return exportFailed(error);
    if (cancelled(request.cancel))
        return exportCancelled();
    const QString &path = target.outputPath;
    bool written = false;
    // The motion file and the CSV are written as their samples are formatted, the checksum of
    // the samples computed on the way.
    QString sha256;
    if (request.writer)
        written = request.writer(*motion, &error);
    else
        switch (target.format) {
        case ExportFormat::Motion:
            written = writeFileAtomically(
                path,
                [&](QIODevice &file) {
                    return writeMotion(file, *motion, path, &sha256, request.cancel);
                },
                &error);
            break;
        case ExportFormat::Csv:
            written = writeFileAtomically(
                path,
                [&](QIODevice &file) {
                    return writeMotionCsv(file, *motion, path, &sha256, request.cancel);
                },
                &error);
            break;
        case ExportFormat::Gltf:
            written = exportGltf(*motion, path, &error, request.cancel);
            break;
        }
    if (cancelled(request.cancel) && !written)
        return exportCancelled();
    if (!written)
        return exportFailed(error);
    ExportResult result;
    result.ok = true;
    result.samples = static_cast<qint64>(motion->samples().size());
    result.rateHz = motion->rateHz;
    result.totalTime = motion->totalTime;
    result.samplesSha256 = sha256.isEmpty() ? samplesSha256(*motion) : sha256;
    result.scene = motion->scene;
    return result;
}

} // namespace

ExportFormat exportFormatFromPath(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("csv"))
        return ExportFormat::Csv;
    if (suffix == QLatin1String("glb") || suffix == QLatin1String("gltf"))
        return ExportFormat::Gltf;
    return ExportFormat::Motion;
}

QString checkOutputFile(const QString &path)
{
    const QFileInfo info(path);
    const QFileInfo folder(info.absolutePath());
    if (!folder.isDir())
        return PipelineText::tr("%1: the folder %2 does not exist").arg(path, folder.filePath());
    if (!folder.isWritable())
        return PipelineText::tr("%1: the folder %2 cannot be written").arg(path, folder.filePath());
    if (info.isDir())
        return PipelineText::tr("%1: is a folder, not a file").arg(path);
    return {};
}

ExportCheck checkExportTarget(const ExportTarget &target, const Project &project,
                              const QString &projectPath)
{
    ExportCheck check;
    check.error = checkOutputFile(target.outputPath);
    if (!check.error.isEmpty())
        return check;
    QString error;
    if (!resolveMotionScene(project, projectPath, target.sceneOverride, check.scene, &error)) {
        check.error = error;
        return check;
    }
    // Never write over what the plan is made from: the project, its scene, a session's records
    // and recordings (an export named like its input would replace it).
    const QString out = QFileInfo(target.outputPath).absoluteFilePath();
    auto same = [&](const QString &file) {
        return !file.isEmpty() && QFileInfo(file).absoluteFilePath() == out;
    };
    QStringList inputs{projectPath};
    if (check.scene)
        inputs << check.scene->path;
    const QDir base = QFileInfo(projectPath).dir();
    for (const Segment &segment : project.segments) {
        for (const QString &file : {segment.generator.recordFile, segment.washout.recordingFile})
            if (!file.isEmpty())
                inputs << (QFileInfo(file).isAbsolute() ? file : base.filePath(file));
    }
    for (const QString &file : inputs)
        if (same(file)) {
            check.error = PipelineText::tr("%1: this is a file the plan is made from; the export "
                                           "would replace it, choose another name")
                              .arg(target.outputPath);
            return check;
        }
    if (target.format == ExportFormat::Gltf && !check.scene) {
        const QString source = projectPath.isEmpty() ? project.name : projectPath;
        check.error = PipelineText::tr("%1: a glTF export needs a scene, and the project links "
                                       "none; add a \"scene\" object")
                          .arg(source);
    }
    return check;
}

planner::ShortestTime findShortestFeasibleTime(const planner::PlanInput &input,
                                               const planner::ProgressCallback &progress,
                                               const std::atomic<bool> *cancel)
{
    planner::PlanInput search = input;
    search.policy.kind = planner::PolicyKind::Fixed;
    search.policy.totalTime =
        planner::minimumTotalTime(input.viaPoints, input.limits) + planner::totalHold(input.timing);
    return planner::shortestFeasibleTime(search, progress, cancel);
}

QString describeFailure(const PlannedProject &planned)
{
    if (planned.project.segments.empty())
        return describePlanFailure(planned.result);
    return describeSessionFailure(planned.sessionProblem, planned.segments,
                                  planned.project.segments, planned.result);
}

PlannedProject loadAndPlan(const PlanRequest &request, const std::atomic<bool> *cancel)
{
    PlannedProject planned;
    const QString &path = request.projectPath;
    std::optional<Project> project = loadProject(path, &planned.error);
    if (!project) {
        planned.failure = PlannedProject::Failure::Load;
        if (const QString what = describeNonProjectFile(path); !what.isEmpty())
            planned.error =
                PipelineText::tr("%1: this is %2, not a Balance Studio project").arg(path, what);
        return planned;
    }
    planned.project = std::move(*project);
    if (!planned.project.segments.empty()) {
        // A session: the overrides of a single script's time policy mean nothing for it.
        if (request.policy || request.totalTime || request.findShortestTime) {
            planned.failure = PlannedProject::Failure::Overrides;
            planned.error = PipelineText::tr("%1: this project is a session of %2 segments; a "
                                             "time policy, a total time or a shortest-time "
                                             "search applies to a single script only")
                                .arg(path)
                                .arg(planned.project.segments.size());
            return planned;
        }
    }
    if (const QString problem = applyOverrides(request, planned.project); !problem.isEmpty()) {
        planned.failure = PlannedProject::Failure::Overrides;
        planned.error = problem;
        return planned;
    }
    if (request.exportTarget) {
        ExportCheck check = checkExportTarget(*request.exportTarget, planned.project, path);
        if (!check.error.isEmpty()) {
            planned.failure = PlannedProject::Failure::Target;
            planned.error = check.error;
            return planned;
        }
        planned.exportCheck = std::move(check);
    } else if (const QString warning = sceneLinkWarning(planned.project, path);
               !warning.isEmpty()) {
        // A missing or changed scene does not stop planning; it is said plainly.
        planned.warnings << warning;
    }
    if (!planned.project.segments.empty()) {
        auto session = toSessionInput(planned.project, path, path, &planned.error);
        if (!session) {
            planned.failure = PlannedProject::Failure::Input;
            return planned;
        }
        // A segment's cue switches the scene; with no scene there is nothing to switch.
        if (!planned.project.scene &&
            std::any_of(planned.project.segments.begin(), planned.project.segments.end(),
                        [](const Segment &s) { return s.cue.has_value(); }))
            planned.warnings << PipelineText::tr("%1: the segments' cues are not exported: the "
                                                 "project links no scene")
                                    .arg(path);
        planner::SessionResult r = planner::planSession(*session, {}, cancel);
        planned.input = std::move(r.input);
        planned.result = std::move(r.result);
        planned.segments = std::move(r.segments);
        planned.sessionProblem = r.problem;
        // A lead-in that backs far away from where its neighbours go (a segment that starts
        // or ends moving, with no fade) is allowed by the limits but may surprise a trainee.
        for (std::size_t i = 0; i < planned.segments.size(); ++i)
            if (planned.segments[i].leadInExcursion > kLeadInExcursionWarningMm)
                planned.warnings << PipelineText::tr(
                                        "%1: segment %2 (\"%3\"): its transitions move a "
                                        "cylinder %4 mm beyond the lengths the segments around "
                                        "them reach; a fade (ramp_s) lets it start and end at rest")
                                        .arg(path)
                                        .arg(i + 1)
                                        .arg(planned.project.segments[i].name)
                                        .arg(planned.segments[i].leadInExcursion, 0, 'f', 1);
        planned.failure = PlannedProject::Failure::None;
        planned.error.clear();
        return planned;
    }
    std::optional<planner::PlanInput> input = toPlanInput(planned.project, path, &planned.error);
    if (!input) {
        planned.failure = PlannedProject::Failure::Input;
        return planned;
    }
    planned.input = std::move(*input);
    planned.result = planner::plan(planned.input, {}, cancel);
    if (request.findShortestTime && planned.result.status != planner::PlanStatus::InputError) {
        if (planned.result.status == planner::PlanStatus::Infeasible &&
            std::isfinite(planned.result.minFeasibleTime)) {
            // The plan searched already, from its own total time, as the window's "Find
            // shortest time" does then: one answer, not a second search from T_min that
            // brackets the same time differently (4.9131 s and 4.9108 s on the paper's example).
            planner::ShortestTime found;
            found.status = planner::PlanStatus::Ok;
            found.totalTime = planned.result.minFeasibleTime;
            planned.shortest = found;
        } else {
            planned.shortest = findShortestFeasibleTime(planned.input, {}, cancel);
        }
    }
    planned.failure = PlannedProject::Failure::None;
    planned.error.clear();
    return planned;
}

ExportResult exportPlan(const ExportRequest &request)
{
    // The window runs this on a worker thread: whatever goes wrong becomes a result.
    try {
        if (cancelled(request.cancel))
            return exportCancelled();
        return exportUnchecked(request);
    } catch (const std::exception &e) {
        return exportFailed(PipelineText::tr("%1: the export failed: %2")
                                .arg(request.target.outputPath, QString::fromUtf8(e.what())));
    } catch (...) {
        return exportFailed(
            PipelineText::tr("%1: the export failed").arg(request.target.outputPath));
    }
}

QString describeNonProjectFile(const QString &path)
{
    detail::InputFile file;
    if (!detail::openInputFile(file, path, detail::kMaxProjectBytes, nullptr))
        return {};
    const QByteArray head = file.peek(64);
    if (head.startsWith("glTF"))
        return PipelineText::tr("a binary glTF scene");
    if (head.startsWith("# format: balance-studio-motion-csv"))
        return PipelineText::tr("a motion CSV");
    // A recording of the trainee's joints (docs/recording-format.md): its header names a time
    // column and the joints' positions.
    const QByteArray start = file.peek(4096);
    if ((start.contains("TimeStamp") || start.contains("time_s")) && start.contains(".PosX"))
        return PipelineText::tr("a recording of the trainee's joints (import it to make a "
                                "project)");
    if (!head.trimmed().startsWith('{'))
        return {};
    file.close();
    const auto data = detail::readInputFile(path, detail::kMaxProjectBytes, nullptr);
    const QJsonObject root = data ? QJsonDocument::fromJson(*data).object() : QJsonObject();
    if (root.value(QLatin1String("asset")).isObject())
        return PipelineText::tr("a glTF scene");
    if (root.value(QLatin1String("format")).toString() == QLatin1String(kMotionFormat))
        return PipelineText::tr("a motion file");
    return {};
}

} // namespace bs
