// Balance assessment from a recording (issue 13; docs/assessment.md): the centre of gravity of
// eq. (24)-(25) over a time range, prepared as posturography does, its sway measures for the whole
// range and per phase between the recording's events, and their JSON for --assess --json.
#pragma once

#include "model/recording.h"
#include "planner/body_cog.h"
#include "planner/sway.h"

#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace bs {

//! The shortest stretch measured [s]: a range shorter is an error, a phase shorter is noted and
//! skipped. Two seconds hold 50 samples at the 25 Hz of the preparation and a tenth of a
//! typical 20 s trial; below it the spectrum has no resolution to speak of (0.5 Hz).
inline constexpr double kAssessmentMinDurationS = 2.0;

struct AssessmentSettings
{
    planner::SegmentFractions fractions = planner::kPaperFractions;
    planner::LimbWeights weights;
    planner::SwayFilter filter;
    std::optional<double> from; //!< [s], the recording's own times; none: its start
    std::optional<double> to;   //!< [s]; none: its end
};

//! The measures of one stretch of the recording.
struct AssessmentPhase
{
    QString name;      //!< in the user's language: "Whole range", "Before A", "A to B", ...
    QString fromEvent; //!< the event it starts at ("A"), "" at the range's start
    QString toEvent;   //!< the event it ends at, "" at the range's end
    double from = 0.0; //!< [s]
    double to = 0.0;   //!< [s]
    planner::SwayMeasures measures;
    planner::SwayPath path; //!< the prepared path the measures were taken on (for the report)
};

struct Assessment
{
    QString recordingPath;
    double recordingStart = 0.0; //!< the recording's first time [s]
    double recordingEnd = 0.0;   //!< its last [s]
    AssessmentSettings settings;
    AssessmentPhase whole;               //!< the range from .. to
    std::vector<AssessmentPhase> phases; //!< between events inside the range; empty without
    QStringList notes;                   //!< gaps bridged, phases too short to measure
};

//! Assesses `recording`. Fails (nullopt, `error` naming the option and the value) when the range
//! is empty, outside the recording or too short to measure.
std::optional<Assessment> assessRecording(const Recording &recording,
                                          const AssessmentSettings &settings, QString *error);

//! One measure as the window, the report and the command line show it.
struct MeasureRow
{
    QString key;  //!< the JSON key ("path_length_3d_mm"; "rms_mm.x" for an axis)
    QString name; //!< in the user's language: "Path length (3D)"
    QString unit; //!< "mm", "mm/s", "mm²", "mm³", "Hz"
    double value = 0.0;
    int decimals = 1; //!< how many the value is shown with
};

//! The measures in the order they are shown (the and docs/assessment.md's).
std::vector<MeasureRow> measureRows(const planner::SwayMeasures &measures);

//! {"recording", "from_s", "to_s", "filter", "measures": {...}, "phases": [{"name", "from_s",
//! "to_s", "measures"}], "notes"}; measures' keys carry their units (docs/assessment.md).
QJsonObject assessmentJson(const Assessment &assessment);

} // namespace bs
