// Writing project files. QJsonDocument sorts keys and puts every number of a via point on its own
// line; this writer keeps the documented key order and one via point per line. Scalars are still
// formatted by Qt (the shortest form that reads back exactly), so load -> save -> load is exact.
#include "model/project.h"

#include "json_text.h"
#include "model/atomic_file.h"
#include "project_reader.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>

#include <utility>

namespace bs {

namespace {

using Members = std::vector<std::pair<QString, QByteArray>>;

using detail::inlineArray;
using detail::jointsText;
using detail::number;
using detail::objectText;
using detail::pad;
using detail::scalar;

//! Any JSON value (an unknown key kept from loading), indented to `level`.
QByteArray anyValue(const QJsonValue &value, int level)
{
    QByteArray text;
    if (value.isObject())
        text = QJsonDocument(value.toObject()).toJson(QJsonDocument::Indented);
    else if (value.isArray())
        text = QJsonDocument(value.toArray()).toJson(QJsonDocument::Indented);
    else
        return scalar(value);
    text = text.trimmed();
    return text.replace('\n', QByteArray("\n") + pad(level));
}

QByteArray perCylinderText(const planner::CylinderValues &values)
{
    for (double v : values) {
        if (!(v == values[0]))
            return inlineArray(values);
    }
    return number(values[0]);
}

QByteArray platformText(const PlatformSpec &spec, int level)
{
    // With a known preset only what differs from it is written, so the file follows the preset.
    std::optional<PlatformSpec> base;
    if (!spec.preset.isEmpty() && presetNames().contains(spec.preset))
        base = loadPreset(spec.preset);
    const planner::Geometry &g = spec.geometry;
    const planner::Limits &l = spec.limits;
    Members m;
    if (!spec.preset.isEmpty())
        m.emplace_back(QStringLiteral("preset"), scalar(QJsonValue(spec.preset)));
    if (!base || g.baseJoints != base->geometry.baseJoints)
        m.emplace_back(QStringLiteral("base_joints_mm"), jointsText(g.baseJoints, level + 1));
    if (!base || g.platformJoints != base->geometry.platformJoints)
        m.emplace_back(QStringLiteral("platform_joints_mm"),
                       jointsText(g.platformJoints, level + 1));
    if (!base || g.homeHeight != base->geometry.homeHeight)
        m.emplace_back(QStringLiteral("home_height_mm"), number(g.homeHeight));
    if (!base || l.strokeMin != base->limits.strokeMin || l.strokeMax != base->limits.strokeMax)
        m.emplace_back(QStringLiteral("stroke_mm"),
                       inlineArray(std::array<double, 2>{l.strokeMin, l.strokeMax}));
    if (!base || l.velocity != base->limits.velocity)
        m.emplace_back(QStringLiteral("velocity_limit_mm_s"), perCylinderText(l.velocity));
    if (!base || l.acceleration != base->limits.acceleration)
        m.emplace_back(QStringLiteral("acceleration_limit_mm_s2"), perCylinderText(l.acceleration));
    if (!base || l.minSpeed != base->limits.minSpeed)
        m.emplace_back(QStringLiteral("min_speed_mm_s"), perCylinderText(l.minSpeed));
    if (spec.limitUsePercent != (base ? base->limitUsePercent : PlatformSpec().limitUsePercent))
        m.emplace_back(QStringLiteral("limit_use_percent"), number(spec.limitUsePercent));
    return objectText(m, level);
}

QByteArray timePolicyText(const planner::TimePolicy &policy, int level)
{
    const planner::TimePolicy defaults;
    const bool needsTime =
        policy.kind == planner::PolicyKind::Fixed || policy.kind == planner::PolicyKind::Equal;
    const bool weighted = policy.kind == planner::PolicyKind::Weighted;
    Members m;
    m.emplace_back(QStringLiteral("kind"),
                   scalar(QJsonValue(QLatin1String(planner::toString(policy.kind)))));
    if (needsTime || policy.totalTime != defaults.totalTime)
        m.emplace_back(QStringLiteral("total_time_s"), number(policy.totalTime));
    if (weighted || policy.timeWeight != defaults.timeWeight)
        m.emplace_back(QStringLiteral("time_weight"), number(policy.timeWeight));
    if (weighted || policy.jerkWeight != defaults.jerkWeight)
        m.emplace_back(QStringLiteral("jerk_weight"), number(policy.jerkWeight));
    return objectText(m, level);
}

QByteArray boundaryText(const planner::Boundary &b, int level)
{
    Members m;
    m.emplace_back(QStringLiteral("start_velocity_mm_s"), perCylinderText(b.startVelocity));
    m.emplace_back(QStringLiteral("end_velocity_mm_s"), perCylinderText(b.endVelocity));
    m.emplace_back(QStringLiteral("start_acceleration_mm_s2"),
                   perCylinderText(b.startAcceleration));
    m.emplace_back(QStringLiteral("end_acceleration_mm_s2"), perCylinderText(b.endAcceleration));
    return objectText(m, level);
}

QByteArray viaPointsText(const std::vector<Row> &rows, int level)
{
    if (rows.empty())
        return "[]";
    QByteArray out = "[\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        out += pad(level + 1) + inlineArray(rows[i]);
        out += i + 1 < rows.size() ? ",\n" : "\n";
    }
    return out + pad(level) + "]";
}

//! "via_point_timing": one line per via point that says anything about time, only the keys it
//! sets; "" when none does.
QByteArray timingText(const std::vector<planner::ViaPointTiming> &timing, int level)
{
    const planner::ViaPointTiming free;
    std::vector<QByteArray> entries;
    for (std::size_t i = 0; i < timing.size(); ++i) {
        const planner::ViaPointTiming &t = timing[i];
        if (t.isFree())
            continue;
        QByteArray item = "{\"via_point\": " + number(double(i + 1));
        if (t.pinned())
            item += ", \"arrival_s\": " + number(t.arrival);
        if (t.hold != free.hold)
            item += ", \"hold_s\": " + number(t.hold);
        if (t.minInterval != free.minInterval)
            item += ", \"min_interval_s\": " + number(t.minInterval);
        if (t.maxInterval != free.maxInterval)
            item += ", \"max_interval_s\": " + number(t.maxInterval);
        entries.push_back(item + "}");
    }
    return entries.empty() ? QByteArray() : detail::lines(entries, level);
}

//! Version 2 only for what version 1 cannot hold, so that older builds keep opening the rest.
int formatVersion(const Project &project, const QByteArray &timing)
{
    bool timedCue = false;
    if (project.scene)
        for (const SceneCue &cue : project.scene->cues)
            timedCue = timedCue || cue.time.has_value();
    const bool margin = project.platform.limitUsePercent != PlatformSpec().limitUsePercent;
    return timing.isEmpty() && !timedCue && !margin ? 1 : kProjectFormatVersion;
}

QByteArray sceneText(const SceneLink &scene, int level)
{
    Members m;
    m.emplace_back(QStringLiteral("file"), scalar(QJsonValue(scene.file)));
    m.emplace_back(QStringLiteral("platform_node"), scalar(QJsonValue(scene.platformNode)));
    if (!scene.sha256.isEmpty())
        m.emplace_back(QStringLiteral("sha256"), scalar(QJsonValue(scene.sha256)));
    if (!scene.cues.empty()) {
        // One cue per line, keys in the documented order.
        QByteArray cues = "[\n";
        for (std::size_t i = 0; i < scene.cues.size(); ++i) {
            const SceneCue &cue = scene.cues[i];
            cues += pad(level + 2) + "{\"name\": " + scalar(QJsonValue(cue.name));
            cues += cue.time ? ", \"time_s\": " + number(*cue.time)
                             : ", \"via_point\": " + scalar(QJsonValue(cue.viaPoint));
            if (!cue.node.isEmpty())
                cues += ", \"node\": " + scalar(QJsonValue(cue.node));
            cues += i + 1 < scene.cues.size() ? "},\n" : "}\n";
        }
        m.emplace_back(QStringLiteral("cues"), cues + pad(level + 1) + "]");
    }
    return objectText(m, level);
}

} // namespace

QByteArray serializeProject(const Project &project)
{
    const QByteArray timing = timingText(project.timing, 1);
    Members m;
    m.emplace_back(QStringLiteral("format"),
                   scalar(QJsonValue(QLatin1String(detail::kProjectFormat))));
    m.emplace_back(QStringLiteral("version"), scalar(QJsonValue(formatVersion(project, timing))));
    m.emplace_back(QStringLiteral("name"), scalar(QJsonValue(project.name)));
    m.emplace_back(QStringLiteral("platform"), platformText(project.platform, 1));
    m.emplace_back(project.space == ViaPointSpace::Workspace
                       ? QStringLiteral("via_points")
                       : QStringLiteral("joint_via_points_mm"),
                   viaPointsText(project.viaPoints, 1));
    if (!timing.isEmpty())
        m.emplace_back(QStringLiteral("via_point_timing"), timing);
    m.emplace_back(QStringLiteral("boundary"), boundaryText(project.boundary, 1));
    m.emplace_back(QStringLiteral("time_policy"), timePolicyText(project.policy, 1));
    m.emplace_back(QStringLiteral("virtual_knots"),
                   scalar(QJsonValue(QLatin1String(planner::toString(project.virtualKnots)))));
    if (project.scene)
        m.emplace_back(QStringLiteral("scene"), sceneText(*project.scene, 1));
    for (auto it = project.extra.begin(); it != project.extra.end(); ++it)
        m.emplace_back(it.key(), anyValue(it.value(), 1));
    return objectText(m, 0) + "\n";
}

bool saveProject(const Project &project, const QString &path, QString *error)
{
    // Nothing saved may fail to load: a project the reader would refuse is not written at all.
    const QByteArray data = serializeProject(project);
    QString problem;
    if (!parseProject(data, path, &problem)) {
        if (error) {
            *error = QCoreApplication::translate("bs::Project",
                                                 "%1 was not saved: it could not be opened again "
                                                 "(%2)")
                         .arg(path, problem);
        }
        return false;
    }
    return writeFileAtomically(path, data, error);
}

} // namespace bs
