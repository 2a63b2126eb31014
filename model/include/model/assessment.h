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
    QString name;       //!< in the user's language: "Whole recording", "Before A", "A to B", ...
    double from = 0.0;  //!< [s]
    double to = 0.0;    //!< [s]
    planner::SwayMeasures measures;
    planner::SwayPath path; //!< the prepared path the measures were taken on (for the report)
};

struct Assessment
{
    QString recordingPath;
    AssessmentSettings settings;
    AssessmentPhase whole;               //!< the range from .. to
    std::vector<AssessmentPhase> phases; //!< between events inside the range; empty without
    QStringList notes;                   //!< gaps bridged, phases too short to measure
};

//! Assesses `recording`. Fails (nullopt, `error` naming the option and the value) when the range
//! is empty, outside the recording or too short to measure.
std::optional<Assessment> assessRecording(const Recording &recording,
                                          const AssessmentSettings &settings, QString *error);

//! {"recording", "from_s", "to_s", "filter", "measures": {...}, "phases": [{"name", "from_s",
//! "to_s", "measures"}], "notes"}; measures' keys carry their units (docs/assessment.md).
QJsonObject assessmentJson(const Assessment &assessment);

} // namespace bs
