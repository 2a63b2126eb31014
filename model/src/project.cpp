// The project document's public functions: presets from the Qt resources, loading, and the
// conversion to the planner's input. Reading is in project_reader.cpp, writing in
// project_writer.cpp; docs/project-format.md describes the format: keep them in step.
#include "model/project.h"

#include "input_file.h"
#include "model/messages.h"
#include "planner/plan.h"
#include "project_reader.h"

#include <QCoreApplication>
#include <QDir>
#include <QtMath>

#include <cmath>
#include <limits>

namespace bs {

namespace {

QString presetPath(const QString &name)
{
    return QStringLiteral(":/presets/%1.json").arg(name);
}

} // namespace

planner::Pose poseFromRow(const Row &row)
{
    return {row[0],
            row[1],
            row[2],
            qDegreesToRadians(row[3]),
            qDegreesToRadians(row[4]),
            qDegreesToRadians(row[5])};
}

planner::Pose motionStartPose(const Project &project)
{
    if (project.segments.empty() && project.space == ViaPointSpace::Workspace &&
        !project.viaPoints.empty())
        return poseFromRow(project.viaPoints.front());
    return {};
}

QStringList presetNames()
{
    QStringList names;
    const QStringList files = QDir(QStringLiteral(":/presets"))
                                  .entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    for (const QString &file : files)
        names << file.chopped(5); // ".json"
    return names;
}

std::optional<PlatformSpec> loadPreset(const QString &name, QString *error)
{
    const QStringList known = presetNames();
    if (!known.contains(name)) {
        if (error) {
            *error = QCoreApplication::translate("bs::Project",
                                                 "unknown preset \"%1\"; known presets: %2")
                         .arg(name, known.join(QStringLiteral(", ")));
        }
        return std::nullopt;
    }
    const QString path = presetPath(name);
    const auto data = detail::readInputFile(path, detail::kMaxProjectBytes, error);
    if (!data)
        return std::nullopt;
    auto spec = detail::readPreset(*data, path, error);
    if (spec)
        spec->preset = name;
    return spec;
}

std::optional<Project> parseProject(const QByteArray &json, const QString &source, QString *error)
{
    return detail::readProject(json, source, error);
}

std::optional<Project> loadProject(const QString &path, QString *error)
{
    const auto data = detail::readInputFile(path, detail::kMaxProjectBytes, error);
    if (!data)
        return std::nullopt;
    return parseProject(*data, path, error);
}

planner::CylinderValues strokeExcess(const planner::CylinderValues &lengths,
                                     const planner::Limits &limits)
{
    planner::CylinderValues excess{};
    for (int j = 0; j < planner::kCylinders; ++j) {
        const double length = lengths[j];
        if (!std::isfinite(length))
            excess[j] = std::numeric_limits<double>::infinity();
        else if (length > limits.strokeMax)
            excess[j] = length - limits.strokeMax;
        else if (length < limits.strokeMin)
            excess[j] = length - limits.strokeMin;
    }
    return excess;
}

int worstCylinder(const planner::CylinderValues &excess)
{
    int worst = -1;
    for (int j = 0; j < planner::kCylinders; ++j)
        if (excess[j] != 0.0 && (worst < 0 || std::abs(excess[j]) > std::abs(excess[worst])))
            worst = j;
    return worst;
}

planner::Limits planningLimits(const PlatformSpec &platform)
{
    planner::Limits limits = platform.limits;
    const double share = platform.limitUsePercent / 100.0;
    for (int j = 0; j < planner::kCylinders; ++j) {
        limits.velocity[j] *= share;
        limits.acceleration[j] *= share;
    }
    return limits;
}

std::optional<planner::PlanInput> toPlanInput(const Project &project, const QString &source,
                                              QString *error)
{
    auto failed = [&](const QString &message) -> std::optional<planner::PlanInput> {
        if (error)
            *error = QCoreApplication::translate("bs::Project", "%1: %2").arg(source, message);
        return std::nullopt;
    };
    const planner::Geometry &geometry = project.platform.geometry;
    const planner::Limits &limits = project.platform.limits;
    if (project.space == ViaPointSpace::Workspace) {
        const std::string problem = geometry.validate();
        if (!problem.empty())
            return failed(QStringLiteral("platform: ") + QString::fromStdString(problem));
    }

    planner::PlanInput input;
    input.limits = planningLimits(project.platform);
    input.timing = project.timing;
    input.boundary = project.boundary;
    input.policy = project.policy;
    input.virtualKnots = project.virtualKnots;
    input.viaPoints.reserve(project.viaPoints.size());
    for (std::size_t i = 0; i < project.viaPoints.size(); ++i) {
        const Row &row = project.viaPoints[i];
        planner::CylinderValues lengths = row;
        if (project.space == ViaPointSpace::Workspace) {
            const planner::Pose pose = poseFromRow(row);
            lengths = planner::legLengths(geometry, pose);
        }
        if (const int j = worstCylinder(strokeExcess(lengths, limits)); j >= 0) {
            planner::InputError outside;
            outside.code = planner::InputError::ViaPointOutsideStroke;
            outside.viaPoint = static_cast<int>(i + 1);
            outside.cylinder = j + 1;
            outside.value = lengths[j];
            outside.limit = limits.strokeMin;
            outside.other = limits.strokeMax;
            return failed(describeInputError(outside));
        }
        input.viaPoints.push_back(lengths);
    }

    // The planner's own checks (T < T_min, a dwell under min_speed, ...) surface here too, so that
    // every input error is found before planning starts.
    if (const planner::InputError problem = planner::checkInput(input))
        return failed(describeInputError(problem));
    return input;
}

} // namespace bs
