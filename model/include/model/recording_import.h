// A recording becomes a project (issue 13; docs/recording-format.md, "Import"): the centre of
// gravity of eq. (24)-(25), its displacement from the start times a gain as x, y, z, the trunk
// tilt as roll and pitch, clamped to the platform's reachable workspace and sampled every
// `intervalS` seconds into pinned via points (the paper's section 5: one-second intervals).
#pragma once

#include "model/project.h"
#include "model/recording.h"
#include "planner/body_cog.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace bs {

//! The settings' bounds (importRecording refuses a value outside them; the command line too).
inline constexpr double kImportMinIntervalS = 0.05; //!< [s]
inline constexpr double kImportMaxIntervalS = 60.0; //!< [s]
inline constexpr double kImportMaxGain = 10.0;      //!< of translationGain and tiltGain (min 0)
//! A first via point tilted by this much or more (hypot of roll and pitch) [deg] is noted: the
//! platform leans so before the script begins.
inline constexpr double kImportStartTiltNoteDeg = 0.5;
//! How far inside the stroke a clamped via point is put [mm]: the planned spline through a
//! clamped via point then has room to round its corner without leaving the stroke.
inline constexpr double kImportStrokeMarginMm = 1.0;
//! The bisection of a clamp stops when the kept share of the motion is known to this [1].
inline constexpr double kImportClampScaleTolerance = 1e-6;
//! Via points are rounded to this many decimals (mm, deg) and arrivals to 9 (s): far below any
//! motion capture's resolution, and the saved file reads 11.756 rather than 11.756000000000004.
inline constexpr int kImportDecimals = 6;
//! The top-level key of Project::extra that records where an imported project came from
//! (docs/project-format.md, "Imported recordings").
inline constexpr const char *kRecordingImportKey = "recording_import";

struct RecordingImportSettings
{
    double intervalS = 1.0; //!< between via points [s], 0.05 to 60
    planner::SegmentFractions fractions = planner::kPaperFractions; //!< eq. (24)
    planner::LimbWeights weights;                                   //!< eq. (25)
    double translationGain = 1.0; //!< times the displacement, 0 to 10
    double tiltGain = 1.0;        //!< times the trunk tilt, 0 to 10
    bool operator==(const RecordingImportSettings &) const = default;
};

//! A via point the import moved to reach the workspace: how far, and why.
struct ClampedViaPoint
{
    int viaPoint = 0;     //!< from 1
    double time = 0.0;    //!< its arrival [s]
    double scale = 1.0;   //!< the share of the wanted displacement and tilt kept, 0 to 1
    double shiftMm = 0.0; //!< |wanted - kept| translation [mm]
    double tiltDeg = 0.0; //!< |wanted - kept| tilt [deg]
};

struct RecordingImport
{
    Project project;                      //!< workspace via points, pinned, fixed policy
    std::vector<ClampedViaPoint> clamped; //!< in via-point order
    QStringList notes;                    //!< in the user's language: gaps bridged, clamps
};

//! The project of `recording` for `platform`. Fails (nullopt, `error` naming the setting and the
//! value, or the recording) on settings out of range or a recording shorter than one interval.
std::optional<RecordingImport> importRecording(const Recording &recording,
                                               const PlatformSpec &platform,
                                               const RecordingImportSettings &settings,
                                               QString *error);

} // namespace bs
