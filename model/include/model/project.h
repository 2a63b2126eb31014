// The project document: what a therapist edits and what a project file holds.
// Units here are the file's and the screen's: mm, s and degrees (the planner's are mm, s, rad).
#pragma once

#include "model/messages.h" // describeInputError, for the callers of toPlanInput
#include "model/session.h"
#include "planner/kinematics.h"
#include "planner/plan.h"
#include "planner/types.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <array>
#include <optional>
#include <vector>

namespace bs {

//! The platform a project is planned for: a preset name plus the full, resolved geometry/limits.
struct PlatformSpec
{
    QString preset;             //!< preset it started from ("" for a full custom geometry)
    planner::Geometry geometry; //!< hinge points and home height [mm]
    planner::Limits limits;     //!< stroke [mm], VC [mm/s], AC [mm/s^2], LC [mm/s]
    //! Share of every velocity and acceleration limit a plan may use ("limit_use_percent",
    //! 0 < p <= 100): the planner plans against limits * p / 100, to keep headroom for the
    //! controller; the summary shows use against both.
    double limitUsePercent = 100.0;

    bool operator==(const PlatformSpec &) const = default;
};

enum class ViaPointSpace
{
    Workspace, //!< rows are x, y, z [mm], roll, pitch, yaw [deg]; inverse kinematics gives lengths
    Joint,     //!< rows are the six cylinder lengths L1..L6 [mm]
};

//! A cue: a scene event tied to a via point (it fires on arrival, and moves when the timing
//! changes) or to a time of the plan.
struct SceneCue
{
    QString name;
    int viaPoint = 1; //!< the via point it fires at, 1-based as the user counts; 0 with `time`
    QString node;     //!< the scene node it refers to ("" for none)
    std::optional<double> time =
        std::nullopt; //!< [s] after the start, for a cue tied to a time instead

    bool operator==(const SceneCue &) const = default;
};

//! The VR scene the trainee sees while the platform moves (docs/project-format.md, "Scene").
struct SceneLink
{
    QString file;         //!< the scene file, relative to the project file's folder (or absolute)
    QString platformNode; //!< the scene node that stands for the platform
    //! Lower-case hex SHA-256 of the file when it was linked; "" when not recorded.
    QString sha256;
    std::vector<SceneCue> cues;

    bool operator==(const SceneLink &) const = default;
};

struct Project
{
    QString name;
    PlatformSpec platform;
    ViaPointSpace space = ViaPointSpace::Workspace;
    std::vector<Row> viaPoints;
    //! Empty, or one per via point, in the planner's units (s): "via_point_timing" in the file.
    std::vector<planner::ViaPointTiming> timing;
    planner::Boundary boundary; //!< [mm/s], [mm/s^2]
    planner::TimePolicy policy; //!< total time [s], weights
    planner::VirtualKnots virtualKnots = planner::VirtualKnots::Midpoint;
    std::optional<SceneLink> scene; //!< the linked VR scene, when there is one
    //! A session (issue 10): segments played in order; empty for a single script (the fields
    //! above). With segments, the top-level via points, timing and time policy are unused (a
    //! via_points segment has its own Script), `policy`'s weights time the transitions without
    //! a `transition_s`, and the scene's cues are the segments' cues and cues at a time.
    std::vector<Segment> segments;
    //! Top-level keys this version does not know (a later version's), kept for the next save.
    QJsonObject extra;
};

//! The newest project file format this build reads and writes ("format":
//! "balance-studio-project"); it reads every version from 1. Version 2 adds the timing (pins,
//! holds, interval bounds, cues at a time, the limit margin), version 3 the session's segments;
//! a project is written with the oldest version that holds what it uses, so that older builds
//! keep opening it (docs/project-format.md).
inline constexpr int kProjectFormatVersion = 3;

//! A workspace row (x, y, z [mm], roll, pitch, yaw [deg]) as the planner's pose (mm, rad).
planner::Pose poseFromRow(const Row &row);

//! Where the forward kinematics of a planned motion starts: the pose of the first via point of a
//! workspace script, else home (a joint-space script, a session).
planner::Pose motionStartPose(const Project &project);

//! A named platform preset, read from the Qt resources (":/presets/<name>.json").
QStringList presetNames();
std::optional<PlatformSpec> loadPreset(const QString &name, QString *error = nullptr);

//! Parses a project from JSON text. `source` names the file in messages. On failure returns
//! nullopt and sets `error` to one line: "<source>: <field>: <what is wrong>, got <value>".
std::optional<Project> parseProject(const QByteArray &json, const QString &source, QString *error);
//! Reads and parses a project file; a missing or unreadable file is an error naming the path.
std::optional<Project> loadProject(const QString &path, QString *error);

//! Serialises a project (format "balance-studio-project", version 1).
QByteArray serializeProject(const Project &project);
//! Writes atomically (QSaveFile): on failure nothing is left behind and `error` says why.
bool saveProject(const Project &project, const QString &path, QString *error);

//! How far each cylinder length is outside the stroke [mm]: > 0 too long, < 0 too short, 0 within,
//! infinity for a length that is not a number.
planner::CylinderValues strokeExcess(const planner::CylinderValues &lengths,
                                     const planner::Limits &limits);
//! The cylinder (0-5) furthest outside the stroke, -1 when every one is within: the one the
//! via-point table and every message about an unreachable via point name.
int worstCylinder(const planner::CylinderValues &excess);

//! The limits a plan is made against: velocity and acceleration scaled by limitUsePercent / 100;
//! the stroke and the minimum speed of the min_speed policy are not scaled (the one is geometry,
//! the other a floor, which a margin must not raise or lower).
planner::Limits planningLimits(const PlatformSpec &platform);

//! Converts the document into the planner's input (limits from planningLimits(), the timing as
//! it is): inverse kinematics for workspace rows and the
//! stroke check for every via point, naming its worstCylinder() ("via point 3, cylinder 2: length
//! 812.4 mm is outside the stroke 500-800 mm"). `source` prefixes messages.
std::optional<planner::PlanInput> toPlanInput(const Project &project, const QString &source,
                                              QString *error);

} // namespace bs
