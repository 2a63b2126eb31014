// Building and writing motion files (docs/motion-format.md). The writer keeps the documented key
// order, one knot, piece and sample per line, and writes the samples in the exact text form that
// their SHA-256 covers, so that a reader can check it either from the text or from the numbers.
#include "model/motion_file.h"

#include "model/session_input.h"

#include "model/messages.h"

#include "json_text.h"
#include "model/scene_link.h"
#include "planner/verify.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <numbers>
#include <utility>

namespace bs {

namespace {

using Members = std::vector<std::pair<const char *, QByteArray>>;

using detail::inlineArray;
using detail::jointsText;
using detail::lines;
using detail::number;
using detail::objectText;
using detail::pad;
using detail::string;

std::vector<double> sampleValues(const MotionSample &s)
{
    std::vector<double> values;
    values.reserve(1 + 3 * planner::kCylinders);
    values.push_back(s.time);
    values.insert(values.end(), s.position.begin(), s.position.end());
    values.insert(values.end(), s.velocity.begin(), s.velocity.end());
    values.insert(values.end(), s.acceleration.begin(), s.acceleration.end());
    return values;
}

std::vector<double> csvValues(const MotionSample &s)
{
    std::vector<double> values;
    values.push_back(s.time);
    values.insert(values.end(), s.position.begin(), s.position.end());
    return values;
}

//! The scene file as the motion file records it: relative to the motion file's folder.
QString relativeScenePath(const MotionScene &scene, const QString &motionPath)
{
    return QDir(QFileInfo(motionPath).absolutePath()).relativeFilePath(scene.path);
}

QByteArray utcText(const QDateTime &time)
{
    return time.toUTC().toString(Qt::ISODate).toUtf8();
}

//! Header text on one line (a project name may hold anything).
QByteArray headerText(const QString &text)
{
    return text.simplified().toUtf8();
}

template <typename Container> QByteArray csvList(const Container &values)
{
    QByteArray out;
    for (std::size_t i = 0; i < std::size(values); ++i) {
        if (i > 0)
            out += ',';
        out += number(values[i]);
    }
    return out;
}

} // namespace

std::vector<double> sampleTimes(double totalTime, double rateHz)
{
    std::vector<double> times;
    if (!(totalTime > 0.0) || !(rateHz > 0.0))
        return times;
    const double grid = std::max(1.0, std::ceil(totalTime * rateHz - 0.5));
    const auto count = static_cast<std::size_t>(grid);
    times.reserve(count + 1);
    for (std::size_t k = 0; k < count; ++k)
        times.push_back(static_cast<double>(k) / rateHz);
    times.push_back(totalTime);
    return times;
}

bool resolveMotionScene(const Project &project, const QString &projectPath,
                        const QString &overridePath, std::optional<MotionScene> &out,
                        QString *error)
{
    out.reset();
    if (!project.scene && overridePath.isEmpty())
        return true;
    if (!project.scene) {
        if (error) {
            *error =
                QCoreApplication::translate(
                    "bs::Motion", "%1: scene: the project links no scene, so the scene %2 has no "
                                  "platform node; add a \"scene\" object with a \"platform_node\"")
                    .arg(projectPath, overridePath);
        }
        return false;
    }
    SceneLink link = *project.scene;
    // A session's segment cues name scene nodes too: checked with the scene's own (their times
    // are set when the plan is built).
    for (const Segment &segment : project.segments)
        if (segment.cue)
            link.cues.push_back({segment.cue->name, 0, segment.cue->node, 0.0});
    QString base = projectPath;
    if (!overridePath.isEmpty()) {
        // A scene given on the command line: relative to the working folder, any hash.
        link.file = QFileInfo(overridePath).absoluteFilePath();
        link.sha256.clear();
    }
    const auto scene = checkSceneLink(link, base, error);
    if (!scene)
        return false;
    MotionScene motionScene;
    motionScene.path = scene->path;
    motionScene.sha256 = scene->sha256;
    motionScene.platformNode = link.platformNode;
    for (const SceneCue &cue : link.cues)
        motionScene.cues.push_back(
            {cue.name, cue.time ? 0 : cue.viaPoint, cue.time.value_or(0.0), cue.node});
    out = motionScene;
    return true;
}

QByteArray sampleNumber(double value)
{
    QByteArray text = QByteArray::number(value, 'f', kSampleDecimals);
    if (text.startsWith('-') && text.count('0') == text.size() - 2) // "-0.000000"
        text.remove(0, 1);
    return text;
}

QByteArray canonicalSampleLine(const std::vector<double> &values)
{
    QByteArray line;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0)
            line += ',';
        line += sampleNumber(values[i]);
    }
    return line + '\n';
}

std::optional<Motion> buildMotion(const Project &project, const planner::PlanInput &input,
                                  const planner::PlanResult &result, double rateHz,
                                  const std::optional<MotionScene> &scene, const QString &source,
                                  QString *error, const std::vector<planner::SegmentPlan> &segments)
{
    auto failed = [&](const QString &message) -> std::optional<Motion> {
        if (error)
            *error = QCoreApplication::translate("bs::Motion", "%1: %2").arg(source, message);
        return std::nullopt;
    };
    if (!(rateHz >= kMinSampleRateHz && rateHz <= kMaxSampleRateHz)) {
        return failed(
            QCoreApplication::translate("bs::Motion", "the sample rate must be %1-%2 Hz, got %3 Hz")
                .arg(kMinSampleRateHz)
                .arg(kMaxSampleRateHz)
                .arg(rateHz));
    }
    if (result.status != planner::PlanStatus::Ok) {
        return failed(
            QCoreApplication::translate("bs::Motion", "the plan is %1 and is not exported: %2")
                .arg(QLatin1String(planner::toString(result.status)), describePlanFailure(result)));
    }
    // Never trust a status alone: the independent verification runs again on what is written.
    const planner::Verification check =
        planner::verify(result.spline, input); // the limits, and the pins, holds and bounds
    if (!check.ok) {
        return failed(QCoreApplication::translate(
                          "bs::Motion", "the plan fails verification and is not exported: %1")
                          .arg(describeViolation(check.violations.front())));
    }
    const double total = result.spline.totalTime();
    const double count = std::ceil(total * rateHz) + 2.0;
    if (count > double(kMaxSamples)) {
        return failed(QCoreApplication::translate(
                          "bs::Motion", "%1 s at %2 Hz is more than %3 samples; lower the rate")
                          .arg(total)
                          .arg(rateHz)
                          .arg(kMaxSamples));
    }

    Motion motion;
    motion.writerProgram = QCoreApplication::applicationName().isEmpty()
                               ? QStringLiteral("balance-studio")
                               : QCoreApplication::applicationName();
    motion.writerVersion = QCoreApplication::applicationVersion();
    const QDateTime now = QDateTime::currentDateTimeUtc();
    motion.createdUtc = now.addMSecs(-now.time().msec());
    motion.projectName = project.name;
    motion.platform = project.platform;
    motion.boundary = input.boundary;
    motion.policy = input.policy;
    motion.virtualKnots = input.virtualKnots;
    motion.algorithm = QString::fromStdString(result.algorithm);
    motion.jerk = result.jerk;
    motion.totalTime = total;
    motion.spline = result.spline;
    motion.viaPoints = input.viaPoints;
    motion.startPose = motionStartPose(project);
    motion.rateHz = rateHz;
    for (double t : sampleTimes(total, rateHz)) {
        const planner::JointSpline::Sample s = result.spline.evaluate(t);
        motion.samples.push_back({t, s.position, s.velocity, s.acceleration});
    }
    const bool session = !project.segments.empty();
    if (session) {
        if (segments.size() != project.segments.size())
            return failed(QCoreApplication::translate("bs::Motion",
                                                      "the plan has %1 segments, the project %2")
                              .arg(segments.size())
                              .arg(project.segments.size()));
        for (std::size_t i = 0; i < segments.size(); ++i)
            motion.segments.push_back({project.segments[i].name,
                                       QLatin1String(toString(project.segments[i].kind)),
                                       segments[i].leadInStart, segments[i].start, segments[i].end,
                                       segments[i].fitScale});
    }
    if (scene) {
        MotionScene linked = *scene;
        // A session's cues: its cues at a time and each segment's at the segment's start.
        if (session) {
            linked.cues.clear();
            for (const SceneCue &cue : sessionCues(project, segments))
                linked.cues.push_back({cue.name, 0, cue.time.value_or(0.0), cue.node});
        }
        // A cue on a via point fires on arrival (after a hold it would be late); a cue tied to a
        // time keeps it, and it must lie within the motion.
        const std::vector<double> arrivals = result.spline.arrivalTimes();
        for (MotionCue &cue : linked.cues) {
            if (cue.viaPoint == 0) {
                if (!(cue.time >= 0.0 && cue.time <= total)) {
                    return failed(QCoreApplication::translate(
                                      "bs::Motion", "cue \"%1\" at %2 s is outside the motion, "
                                                    "which lasts %3 s")
                                      .arg(cue.name, QString::fromLatin1(number(cue.time)),
                                           QString::number(total, 'f', 3)));
                }
                continue;
            }
            if (cue.viaPoint < 1 || std::size_t(cue.viaPoint) > arrivals.size()) {
                return failed(QCoreApplication::translate("bs::Motion",
                                                          "cue \"%1\": via point %2 does not exist")
                                  .arg(cue.name)
                                  .arg(cue.viaPoint));
            }
            cue.time = arrivals[std::size_t(cue.viaPoint - 1)];
        }
        motion.scene = linked;
    }
    return motion;
}

QString samplesSha256(const Motion &motion)
{
    QCryptographicHash hash(QCryptographicHash::Sha256);
    for (const MotionSample &sample : motion.samples)
        hash.addData(canonicalSampleLine(sampleValues(sample)));
    return QString::fromLatin1(hash.result().toHex());
}

QByteArray serializeMotion(const Motion &motion, const QString &motionPath)
{
    using planner::kCylinders;
    const planner::Limits &limits = motion.platform.limits;
    const planner::Geometry &g = motion.platform.geometry;
    const auto &knots = motion.spline.knots();

    Members platform{
        {"base_joints_mm", jointsText(g.baseJoints, 2)},
        {"platform_joints_mm", jointsText(g.platformJoints, 2)},
        {"home_height_mm", number(g.homeHeight)},
        {"stroke_mm", inlineArray(std::array<double, 2>{limits.strokeMin, limits.strokeMax})},
        {"velocity_limit_mm_s", inlineArray(limits.velocity)},
        {"acceleration_limit_mm_s2", inlineArray(limits.acceleration)},
        {"limit_use_percent", number(motion.platform.limitUsePercent)},
    };
    Members boundary{
        {"start_velocity_mm_s", inlineArray(motion.boundary.startVelocity)},
        {"end_velocity_mm_s", inlineArray(motion.boundary.endVelocity)},
        {"start_acceleration_mm_s2", inlineArray(motion.boundary.startAcceleration)},
        {"end_acceleration_mm_s2", inlineArray(motion.boundary.endAcceleration)},
    };
    const bool needsTime = motion.policy.kind == planner::PolicyKind::Fixed ||
                           motion.policy.kind == planner::PolicyKind::Equal;
    Members plannerSettings{
        {"time_policy", string(QLatin1String(planner::toString(motion.policy.kind)))},
        {"requested_total_time_s", needsTime ? number(motion.policy.totalTime) : "null"},
        {"time_weight", number(motion.policy.timeWeight)},
        {"jerk_weight", number(motion.policy.jerkWeight)},
        {"min_speed_mm_s", inlineArray(limits.minSpeed)},
        {"virtual_knots", string(QLatin1String(planner::toString(motion.virtualKnots)))},
        {"algorithm", string(motion.algorithm)},
        {"jerk_mm2_s5", number(motion.jerk)},
        {"verified", "true"},
    };

    QByteArray sceneText = "null";
    if (motion.scene) {
        const MotionScene &scene = *motion.scene;
        std::vector<QByteArray> cues;
        for (const MotionCue &cue : scene.cues) {
            QByteArray item = "{\"name\": " + string(cue.name) + ", \"via_point\": " +
                              (cue.viaPoint > 0 ? number(cue.viaPoint) : QByteArray("null")) +
                              ", \"time_s\": " + number(cue.time);
            item += ", \"node\": " + (cue.node.isEmpty() ? QByteArray("null") : string(cue.node));
            cues.push_back(item + "}");
        }
        sceneText = objectText(Members{{"file", string(relativeScenePath(scene, motionPath))},
                                       {"sha256", string(scene.sha256)},
                                       {"platform_node", string(scene.platformNode)},
                                       {"cues", lines(cues, 2)}},
                               1);
    }

    std::vector<QByteArray> segmentLines;
    for (const MotionSegment &seg : motion.segments)
        segmentLines.push_back(
            "{\"name\": " + string(seg.name) + ", \"kind\": " + string(seg.kind) +
            ", \"lead_in_start_s\": " + number(seg.leadInStart) + ", \"start_s\": " +
            number(seg.start) + ", \"end_s\": " + number(seg.end) + ", \"fit_scale\": " +
            (std::isnan(seg.fitScale) ? QByteArray("null") : number(seg.fitScale)) + "}");

    std::vector<QByteArray> knotLines;
    for (std::size_t k = 0; k < knots.size(); ++k) {
        const int via = motion.spline.viaPointOfKnot(k);
        QByteArray item =
            "{\"time_s\": " + number(knots[k]) + ", \"virtual\": " + (via < 0 ? "true" : "false");
        item += ", \"via_point\": " + (via < 0 ? QByteArray("null") : number(via + 1));
        knotLines.push_back(item + "}");
    }
    std::vector<QByteArray> holdLines;
    for (const planner::Hold &hold : motion.spline.holds())
        holdLines.push_back("{\"via_point\": " + number(hold.viaPoint + 1) + ", \"start_s\": " +
                            number(hold.start) + ", \"end_s\": " + number(hold.end) + "}");
    std::vector<QByteArray> viaLines;
    for (const planner::CylinderValues &row : motion.viaPoints)
        viaLines.push_back(inlineArray(row));

    std::vector<QByteArray> cylinders;
    for (int j = 0; j < kCylinders; ++j) {
        std::vector<QByteArray> pieces;
        for (std::size_t i = 0; i < motion.spline.pieceCount(); ++i)
            pieces.push_back(inlineArray(motion.spline.coefficients(j, i)));
        cylinders.push_back(lines(pieces, 3));
    }
    Members pieces{
        {"form", string(QStringLiteral("a*s^3 + b*s^2 + c*s + d with s = t - t_i, for t_i <= t "
                                       "<= t_i+1"))},
        {"units", "[\"mm/s^3\", \"mm/s^2\", \"mm/s\", \"mm\"]"},
        {"cylinders", lines(cylinders, 2)},
    };

    QCryptographicHash hash(QCryptographicHash::Sha256);
    QByteArray data = "[\n";
    for (std::size_t k = 0; k < motion.samples.size(); ++k) {
        const QByteArray line = canonicalSampleLine(sampleValues(motion.samples[k]));
        hash.addData(line);
        data += pad(3) + '[' + line.chopped(1) + ']';
        data += k + 1 < motion.samples.size() ? ",\n" : "\n";
    }
    data += pad(2) + "]";
    QByteArray columns = "[\"t_s\"";
    for (const char *prefix : {"L%1_mm", "v%1_mm_s", "a%1_mm_s2"})
        for (int j = 1; j <= kCylinders; ++j)
            columns += ", \"" + QString::fromLatin1(prefix).arg(j).toLatin1() + '"';
    columns += ']';
    Members samples{
        {"rate_hz", number(motion.rateHz)},
        {"count", number(double(motion.samples.size()))},
        {"decimals", number(kSampleDecimals)},
        {"columns", columns},
        {"sha256", string(QString::fromLatin1(hash.result().toHex()))},
        {"data", data},
    };

    Members root{
        {"format", string(QLatin1String(kMotionFormat))},
        {"version", number(kMotionFormatVersion)},
        {"writer", "{\"program\": " + string(motion.writerProgram) +
                       ", \"version\": " + string(motion.writerVersion) + "}"},
        {"created_utc", string(QString::fromUtf8(utcText(motion.createdUtc)))},
        {"project_name", string(motion.projectName)},
        {"platform", objectText(platform, 1)},
        {"boundary", objectText(boundary, 1)},
        {"planner", objectText(plannerSettings, 1)},
        {"total_time_s", number(motion.totalTime)},
        {"scene", sceneText},
        {"knots", lines(knotLines, 1)},
        {"holds", lines(holdLines, 1)},
        {"via_points_mm", lines(viaLines, 1)},
        {"pieces", objectText(pieces, 1)},
        {"samples", objectText(samples, 1)},
    };
    // A session lists its segments after the holds (a single script's file is unchanged).
    if (!segmentLines.empty())
        root.insert(root.begin() + 13, {"segments", lines(segmentLines, 1)});
    return objectText(root, 0) + "\n";
}

QByteArray serializeMotionCsv(const Motion &motion, const QString &csvPath)
{
    const planner::Limits &limits = motion.platform.limits;
    QByteArray data;
    QCryptographicHash hash(QCryptographicHash::Sha256);
    for (const MotionSample &s : motion.samples) {
        const QByteArray line = canonicalSampleLine(csvValues(s));
        hash.addData(line);
        data += line;
    }
    QByteArray h;
    auto header = [&h](const char *key, const QByteArray &value) {
        h += QByteArray("# ") + key + ": " + value + '\n';
    };
    header("format", kMotionCsvFormat);
    header("version", QByteArray::number(kMotionFormatVersion));
    header("writer", headerText(motion.writerProgram + QLatin1Char(' ') + motion.writerVersion));
    header("created_utc", utcText(motion.createdUtc));
    header("project_name", headerText(motion.projectName));
    header("columns", "t_s,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm");
    header("units", "time in s, cylinder lengths in mm, 6 decimals");
    header("rate_hz", number(motion.rateHz));
    header("samples", QByteArray::number(qint64(motion.samples.size())));
    header("total_time_s", number(motion.totalTime));
    header("stroke_mm", csvList(std::array<double, 2>{limits.strokeMin, limits.strokeMax}));
    header("velocity_limit_mm_s", csvList(limits.velocity));
    header("acceleration_limit_mm_s2", csvList(limits.acceleration));
    header("limit_use_percent", number(motion.platform.limitUsePercent));
    if (motion.scene) {
        header("scene", headerText(relativeScenePath(*motion.scene, csvPath)));
        header("scene_sha256", motion.scene->sha256.toLatin1());
        header("platform_node", headerText(motion.scene->platformNode));
        for (const MotionCue &cue : motion.scene->cues) {
            header("cue",
                   headerText(QStringLiteral("%1; via point %2; %3 s; node %4")
                                  .arg(cue.name,
                                       cue.viaPoint > 0 ? QString::number(cue.viaPoint)
                                                        : QStringLiteral("-"),
                                       QString::fromLatin1(number(cue.time)),
                                       cue.node.isEmpty() ? QStringLiteral("-") : cue.node)));
        }
    } else {
        header("scene", "none");
    }
    header("sha256", hash.result().toHex());
    return h + data;
}

} // namespace bs
