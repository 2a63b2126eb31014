#include "cli_actions.h"

#include "cli_summary.h"
#include "model/assessment.h"
#include "model/messages.h"
#include "model/motion_verify.h"
#include "model/pipeline.h"
#include "model/recording.h"
#include "model/recording_import.h"
#include "report.h"
#include "widgets/assessment_report.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

using namespace Qt::StringLiterals;

namespace bs::app {

namespace {

using Action = CommandLineRequest::Action;
using Failure = PlannedProject::Failure;

int exitCode(ExitCode code)
{
    return static_cast<int>(code);
}

QString fixed(double value, int decimals)
{
    return QString::number(value, 'f', decimals);
}

//! Messages from the model are one line already; this keeps it so.
QString oneLine(const QString &text)
{
    return text.simplified();
}

PlanRequest planRequest(const CommandLineRequest &request)
{
    PlanRequest plan;
    plan.projectPath = request.projectPath;
    plan.policy = request.policy;
    plan.totalTime = request.totalTime;
    plan.findShortestTime = request.findShortestTime;
    return plan;
}

//! The command line's wording of overrides that do not fit the project (it names the options).
QString overridesLine(const CommandLineRequest &request, const PlannedProject &planned)
{
    // The checks of the pipeline's overrides, in its order, worded with the options.
    if (!planned.project.segments.empty())
        return CommandLine::tr("--policy, --total-time and --find-shortest-time apply to a single "
                               "script, but %1 is a session of %n segments, each timed by its "
                               "own policy",
                               nullptr, int(planned.project.segments.size()))
            .arg(request.projectPath);
    const planner::TimePolicy &policy = planned.project.policy;
    const planner::PolicyKind kind = policy.kind;
    const bool usesTotalTime =
        kind == planner::PolicyKind::Fixed || kind == planner::PolicyKind::Equal;
    if (request.totalTime && !usesTotalTime)
        return CommandLine::tr(
                   "--total-time applies to the fixed and equal policies only, but the policy "
                   "is %1")
            .arg(QLatin1String(planner::toString(kind)));
    if (request.findShortestTime && !(request.policy && usesTotalTime && !(policy.totalTime > 0)))
        return CommandLine::tr("--find-shortest-time searches the total time of the fixed "
                               "policy, but the policy is %1; add --policy fixed")
            .arg(QLatin1String(planner::toString(kind)));
    return CommandLine::tr("--policy %1 needs --total-time SECONDS: %2 gives no total time")
        .arg(QLatin1String(planner::toString(kind)), request.projectPath);
}

//! A project that could not be planned: the exit status, with its one line on `err`. nullopt
//! when the plan ran.
std::optional<int> planFailure(const CommandLineRequest &request, const PlannedProject &planned,
                               QTextStream &out, QTextStream &err)
{
    switch (planned.failure) {
    case Failure::None:
        return std::nullopt;
    case Failure::Overrides:
        err << usageErrorLine(overridesLine(request, planned)) << Qt::endl;
        return exitCode(ExitCode::BadUsage);
    case Failure::Load:
    case Failure::Target:
    case Failure::Input:
        break;
    }
    const QString line = oneLine(planned.error);
    err << line << Qt::endl;
    if (request.json) {
        QJsonObject object;
        object[u"status"_s] = u"error"_s;
        object[u"message"_s] = line;
        object[u"project_file"_s] = request.projectPath;
        writeJson(out, object);
    }
    return exitCode(ExitCode::BadInput);
}

int plan(const CommandLineRequest &request, QTextStream &out, QTextStream &err)
{
    const PlannedProject planned = loadAndPlan(planRequest(request));
    for (const QString &warning : planned.warnings)
        err << oneLine(CommandLine::tr("warning: %1").arg(warning)) << Qt::endl;
    if (const auto code = planFailure(request, planned, out, err))
        return *code;
    const planner::PlanResult &result = planned.result;
    const bool shown = result.status == planner::PlanStatus::Ok ||
                       result.status == planner::PlanStatus::Infeasible;
    if (shown) {
        if (request.json)
            writeJson(out, planJson(planned, request.projectPath));
        else
            out << planSummary(planned, request.projectPath);
    }
    const QString reason =
        oneLine(CommandLine::tr("%1: %2").arg(request.projectPath, describeFailure(planned)));
    switch (result.status) {
    case planner::PlanStatus::Ok:
        return exitCode(ExitCode::Ok);
    case planner::PlanStatus::Infeasible:
        err << reason << Qt::endl;
        return exitCode(ExitCode::Infeasible);
    case planner::PlanStatus::InputError:
    case planner::PlanStatus::Cancelled: // no cancel flag is passed; kept as an error for safety
        break;
    }
    err << reason << Qt::endl;
    if (request.json) {
        QJsonObject object = planJson(planned, request.projectPath);
        object[u"status"_s] = u"error"_s;
        object[u"message"_s] = reason;
        writeJson(out, object);
    }
    return exitCode(ExitCode::BadInput);
}

//! --export and --report: nullopt when the plan is feasible, else the exit status (printed).
std::optional<int> feasiblePlan(const CommandLineRequest &request, const PlannedProject &planned,
                                QTextStream &out, QTextStream &err)
{
    if (const auto code = planFailure(request, planned, out, err))
        return code;
    const planner::PlanResult &result = planned.result;
    if (result.status == planner::PlanStatus::Ok)
        return std::nullopt;
    const QString reason = describeFailure(planned);
    if (result.status == planner::PlanStatus::Infeasible) {
        err << oneLine(CommandLine::tr("%1: nothing written: %2").arg(request.projectPath, reason))
            << Qt::endl;
        return exitCode(ExitCode::Infeasible);
    }
    err << oneLine(CommandLine::tr("%1: %2").arg(request.projectPath, reason)) << Qt::endl;
    return exitCode(ExitCode::BadInput);
}

QString exportedWhat(ExportFormat format)
{
    switch (format) {
    case ExportFormat::Motion:
        return CommandLine::tr("motion file");
    case ExportFormat::Csv:
        return CommandLine::tr("CSV");
    case ExportFormat::Gltf:
        break;
    }
    return CommandLine::tr("glTF scene with the platform animation");
}

//! --export: the pipeline plans, builds the motion (re-verified) and writes one file atomically.
int exportMotion(const CommandLineRequest &request, QTextStream &out, QTextStream &err)
{
    PlanRequest planning = planRequest(request);
    planning.exportTarget = ExportTarget{request.outputPath, request.format, request.scenePath};
    const PlannedProject planned = loadAndPlan(planning);
    if (const auto code = feasiblePlan(request, planned, out, err))
        return *code;
    ExportRequest exporting;
    exporting.project = planned.project;
    exporting.projectPath = request.projectPath;
    exporting.input = std::make_shared<const planner::PlanInput>(planned.input);
    exporting.result = std::make_shared<const planner::PlanResult>(planned.result);
    exporting.segments =
        std::make_shared<const std::vector<planner::SegmentPlan>>(planned.segments);
    exporting.target = *planning.exportTarget;
    exporting.rateHz = request.rateHz;
    exporting.checked = planned.exportCheck;
    const ExportResult written = exportPlan(exporting);
    if (!written.ok) {
        err << oneLine(written.message) << Qt::endl;
        return exitCode(ExitCode::BadInput);
    }
    const QString &path = request.outputPath;
    QString line = CommandLine::tr("Wrote the %1 %2: %n samples at %3 Hz over %4 s", nullptr,
                                   static_cast<int>(written.samples))
                       .arg(exportedWhat(request.format), path, QString::number(written.rateHz),
                            fixed(written.totalTime, 3));
    if (written.scene) {
        line += CommandLine::tr(", scene %1 (platform node \"%2\", %n cues)", nullptr,
                                static_cast<int>(written.scene->cues.size()))
                    .arg(QDir(QFileInfo(path).absolutePath()).relativeFilePath(written.scene->path),
                         written.scene->platformNode);
    }
    line += CommandLine::tr(", checksum %1").arg(written.samplesSha256);
    out << line << Qt::endl;
    return exitCode(ExitCode::Ok);
}

//! --report: plan and render the four charts.
int report(const CommandLineRequest &request, QTextStream &out, QTextStream &err)
{
    const QString &path = request.outputPath;
    if (const QString problem = checkOutputFile(path); !problem.isEmpty()) {
        err << oneLine(problem) << Qt::endl;
        return exitCode(ExitCode::BadInput);
    }
    const PlannedProject planned = loadAndPlan(planRequest(request));
    // An infeasible plan is drawn too, marked infeasible; the exit status says so, as --plan's.
    const bool infeasible = planned.result.status == planner::PlanStatus::Infeasible;
    if (const auto code = infeasible ? planFailure(request, planned, out, err)
                                     : feasiblePlan(request, planned, out, err))
        return *code;
    QString error;
    if (!renderReport(planned.project, planned.result, path, &error)) {
        err << oneLine(error) << Qt::endl;
        return exitCode(ExitCode::BadInput);
    }
    out << CommandLine::tr(
               "Wrote the report %1: position, velocity, acceleration and jerk of the six "
               "cylinders over %2 s")
               .arg(path, fixed(planned.result.totalTime, 3))
        << Qt::endl;
    if (infeasible) {
        err << oneLine(CommandLine::tr("%1: the plan is infeasible, the report marks it: %2")
                           .arg(request.projectPath, describeFailure(planned)))
            << Qt::endl;
        return exitCode(ExitCode::Infeasible);
    }
    return exitCode(ExitCode::Ok);
}

//! --verify: exit 0 when the file passes, 1 with the first violation.
int verify(const CommandLineRequest &request, QTextStream &out, QTextStream &err)
{
    const MotionCheck check = verifyMotionFile(request.motionPath);
    if (request.json)
        writeJson(out, verifyJson(check, request.motionPath));
    if (!check.ok) {
        err << oneLine(check.message) << Qt::endl;
        return exitCode(ExitCode::BadInput);
    }
    if (!request.json)
        out << verifyLine(check, request.motionPath) << Qt::endl;
    return exitCode(ExitCode::Ok);
}

//! --import-recording or --assess stopped by `line`: on `err` (and as JSON with --json, naming
//! the recording), exit status 1.
int recordingFailure(const CommandLineRequest &request, const QString &line, QTextStream &out,
                     QTextStream &err)
{
    err << oneLine(line) << Qt::endl;
    if (request.json) {
        QJsonObject object;
        object[u"status"_s] = u"error"_s;
        object[u"message"_s] = oneLine(line);
        object[u"recording_file"_s] = request.recordingPath;
        writeJson(out, object);
    }
    return exitCode(ExitCode::BadInput);
}

QJsonObject importJson(const CommandLineRequest &request, const Recording &recording,
                       const RecordingImport &imported)
{
    const Project &project = imported.project;
    QJsonArray clamped;
    for (const ClampedViaPoint &c : imported.clamped)
        clamped.append(QJsonObject{{u"via_point"_s, c.viaPoint},
                                   {u"time_s"_s, c.time},
                                   {u"scale"_s, c.scale},
                                   {u"shift_mm"_s, c.shiftMm},
                                   {u"tilt_deg"_s, c.tiltDeg}});
    QJsonArray gaps;
    for (const RecordingGap &g : recording.gaps)
        gaps.append(QJsonObject{{u"from_s"_s, g.from},
                                {u"to_s"_s, g.to},
                                {u"first_line"_s, g.firstLine},
                                {u"last_line"_s, g.lastLine},
                                {u"frames"_s, g.frames},
                                {u"reason"_s, g.reason}});
    QJsonObject object;
    object[u"status"_s] = u"ok"_s;
    object[u"recording_file"_s] = request.recordingPath;
    object[u"project_file"_s] = request.outputPath;
    object[u"preset"_s] = project.platform.preset;
    object[u"via_points"_s] = int(project.viaPoints.size());
    object[u"interval_s"_s] = request.importSettings.intervalS;
    object[u"total_time_s"_s] = project.policy.totalTime;
    object[u"recording_duration_s"_s] = recording.time.back() - recording.time.front();
    object[u"clamped"_s] = clamped;
    object[u"gaps"_s] = gaps;
    object[u"notes"_s] = QJsonArray::fromStringList(imported.notes);
    return object;
}

//! --import-recording: read, import and save atomically, then say what was written.
int importRecordingAction(const CommandLineRequest &request, QTextStream &out, QTextStream &err)
{
    // A wrong --out costs no reading.
    if (const QString problem = checkOutputFile(request.outputPath); !problem.isEmpty())
        return recordingFailure(request, problem, out, err);
    QString error;
    const std::optional<PlatformSpec> platform = loadPreset(request.presetName, &error);
    if (!platform)
        return recordingFailure(request, error, out, err);
    const std::optional<Recording> recording = loadRecording(request.recordingPath, &error);
    if (!recording)
        return recordingFailure(request, error, out, err);
    const std::optional<RecordingImport> imported =
        importRecording(*recording, *platform, request.importSettings, &error);
    if (!imported)
        return recordingFailure(request, error, out, err);
    if (!saveProject(imported->project, request.outputPath, &error))
        return recordingFailure(request, error, out, err);

    if (request.json) {
        writeJson(out, importJson(request, *recording, *imported));
        return exitCode(ExitCode::Ok);
    }
    const Project &project = imported->project;
    out << CommandLine::tr("Wrote the project %1 from the recording %2: %n via points, one "
                           "every %3 s, pinned, over %4 s",
                           nullptr, int(project.viaPoints.size()))
               .arg(request.outputPath, request.recordingPath,
                    QString::number(request.importSettings.intervalS),
                    fixed(project.policy.totalTime, 3))
        << Qt::endl;
    if (imported->clamped.empty()) {
        out << CommandLine::tr("Clamped: none, every via point is within the stroke") << Qt::endl;
    } else {
        QStringList numbers;
        for (const ClampedViaPoint &c : imported->clamped)
            numbers << QString::number(c.viaPoint);
        out << CommandLine::tr("Clamped into the stroke: %n via points (%1)", nullptr,
                               int(imported->clamped.size()))
                   .arg(numbers.join(u", "_s))
            << Qt::endl;
    }
    out << CommandLine::tr("Gaps bridged by the reader: %n", nullptr, int(recording->gaps.size()))
        << Qt::endl;
    for (const QString &note : imported->notes)
        out << u"  "_s << oneLine(note) << Qt::endl;
    return exitCode(ExitCode::Ok);
}

//! One table of measures: one column per recording, and the change when there are two.
void printMeasures(QTextStream &out, const planner::SwayMeasures &first,
                   const planner::SwayMeasures *second)
{
    const std::vector<MeasureRow> rows = measureRows(first);
    const std::vector<MeasureRow> others =
        second ? measureRows(*second) : std::vector<MeasureRow>{};
    int width = 0;
    for (const MeasureRow &row : rows)
        width = std::max(width, int(QStringLiteral("%1 [%2]").arg(row.name, row.unit).size()));
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const MeasureRow &row = rows[r];
        out << u"  "_s << QStringLiteral("%1 [%2]").arg(row.name, row.unit).leftJustified(width)
            << u"  "_s << widgets::measureText(row).rightJustified(12);
        if (second)
            out << u"  "_s << widgets::measureText(others[r]).rightJustified(12) << u"  "_s
                << widgets::changeText(row.value, others[r].value).rightJustified(10);
        out << Qt::endl;
    }
}

//! --assess: read, assess (and the second recording), print or write the JSON, and the report.
int assessAction(const CommandLineRequest &request, QTextStream &out, QTextStream &err)
{
    if (!request.outputPath.isEmpty())
        if (const QString problem = checkOutputFile(request.outputPath); !problem.isEmpty())
            return recordingFailure(request, problem, out, err);
    AssessmentSettings settings;
    settings.fractions = request.importSettings.fractions;
    settings.from = request.fromSeconds;
    settings.to = request.toSeconds;
    QString error;
    const auto assessFile = [&](const QString &path) -> std::optional<Assessment> {
        const std::optional<Recording> recording = loadRecording(path, &error);
        if (!recording)
            return std::nullopt;
        return assessRecording(*recording, settings, &error);
    };
    const std::optional<Assessment> first = assessFile(request.recordingPath);
    if (!first)
        return recordingFailure(request, error, out, err);
    std::optional<Assessment> second;
    if (!request.comparedPath.isEmpty()) {
        second = assessFile(request.comparedPath);
        if (!second)
            return recordingFailure(request, error, out, err);
    }
    if (!request.outputPath.isEmpty() &&
        !widgets::renderAssessmentReport(*first, second ? &*second : nullptr, request.outputPath,
                                         &error))
        return recordingFailure(request, error, out, err);

    if (request.json) {
        QJsonObject object = assessmentJson(*first);
        object[u"status"_s] = u"ok"_s;
        if (second)
            object[u"compared"_s] = assessmentJson(*second);
        if (!request.outputPath.isEmpty())
            object[u"report_file"_s] = request.outputPath;
        writeJson(out, object);
        return exitCode(ExitCode::Ok);
    }
    const auto header = [&](const Assessment &a) {
        return CommandLine::tr("%1: %2 s to %3 s, %4 samples at %5 Hz after preparation")
            .arg(a.recordingPath, fixed(a.whole.from, 2), fixed(a.whole.to, 2))
            .arg(a.whole.measures.samples)
            .arg(a.settings.filter.resampleHz);
    };
    out << CommandLine::tr("Balance assessment of %1").arg(request.recordingPath) << Qt::endl;
    out << header(*first) << Qt::endl;
    if (second)
        out << CommandLine::tr("Compared with %1").arg(header(*second)) << Qt::endl;
    out << Qt::endl << first->whole.name << Qt::endl;
    printMeasures(out, first->whole.measures, second ? &second->whole.measures : nullptr);
    for (const AssessmentPhase &phase : first->phases) {
        const AssessmentPhase *other = nullptr;
        if (second)
            for (const AssessmentPhase &c : second->phases)
                if (c.fromEvent == phase.fromEvent && c.toEvent == phase.toEvent)
                    other = &c;
        out << Qt::endl
            << CommandLine::tr("%1, %2 s to %3 s")
                   .arg(phase.name, fixed(phase.from, 2), fixed(phase.to, 2))
            << Qt::endl;
        printMeasures(out, phase.measures, other ? &other->measures : nullptr);
    }
    QStringList notes;
    for (const QString &n : first->notes)
        notes << (second ? QStringLiteral("%1: %2").arg(request.recordingPath, n) : n);
    if (second)
        for (const QString &n : second->notes)
            notes << QStringLiteral("%1: %2").arg(request.comparedPath, n);
    if (!notes.isEmpty()) {
        out << Qt::endl;
        for (const QString &note : notes)
            out << u"  "_s << oneLine(note) << Qt::endl;
    }
    if (!request.outputPath.isEmpty())
        out << CommandLine::tr("Wrote the report %1").arg(request.outputPath) << Qt::endl;
    return exitCode(ExitCode::Ok);
}

} // namespace

QString noDisplayLine()
{
    return CommandLine::tr(
               "%1: the window needs a display, and none is set (DISPLAY, WAYLAND_DISPLAY); "
               "without one use --plan, --export or --screenshot (see --help)")
        .arg(programName());
}

int runCommandLine(const CommandLineRequest &request, QTextStream &out, QTextStream &err)
{
    switch (request.action) {
    case Action::Help:
        out << request.helpText;
        return exitCode(ExitCode::Ok);
    case Action::Version:
        out << programName() << QLatin1Char(' ') << QCoreApplication::applicationVersion()
            << Qt::endl;
        return exitCode(ExitCode::Ok);
    case Action::UsageError:
        err << usageErrorLine(request.error) << Qt::endl;
        return exitCode(ExitCode::BadUsage);
    case Action::Window:
    case Action::Screenshot:
        // main() opens the window before the command line runs.
        err << noDisplayLine() << Qt::endl;
        return exitCode(ExitCode::BadUsage);
    case Action::Plan:
        return plan(request, out, err);
    case Action::Export:
        return exportMotion(request, out, err);
    case Action::Verify:
        return verify(request, out, err);
    case Action::Report:
        return report(request, out, err);
    case Action::ImportRecording:
        return importRecordingAction(request, out, err);
    case Action::Assess:
        return assessAction(request, out, err);
    }
    return exitCode(ExitCode::BadUsage);
}

} // namespace bs::app
