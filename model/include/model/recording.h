// An active-mode or assessment recording (issue 13; docs/recording-format.md): a tab- or
// comma-separated text file in the D-Flow style with the six joints' positions and the trunk's
// tilt over time. The reader converts to the platform's base axes (x forward, y left, z up) and to
// mm, reports missing samples and bridges only short gaps.
#pragma once

#include "planner/body_cog.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace bs {

//! Bounds that keep a hostile or mistaken file from exhausting memory or time.
inline constexpr qint64 kRecordingMaxBytes = 512LL * 1024 * 1024;
inline constexpr qsizetype kRecordingMaxLineLength = 1 << 20; //!< [bytes]
inline constexpr qsizetype kRecordingMaxFrames = 2'000'000;
inline constexpr double kRecordingMaxDuration = 4.0 * 3600.0; //!< last - first time [s]
//! The longest run of missing samples the reader bridges by linear interpolation [s]; a longer
//! one is an error naming its lines and times.
inline constexpr double kRecordingMaxGapS = 0.25;
//! The farthest a joint may be from the recording's origin [m], on each axis.
inline constexpr double kRecordingMaxCoordinateM = 10.0;
//! The most the trunk may tilt, roll or pitch [deg].
inline constexpr double kRecordingMaxTiltDeg = 90.0;

//! An event of the recording: a comment line "# EVENT A - COUNT 1" (D-Flow's), at the time of the
//! first sample after it.
struct RecordingEvent
{
    QString name;       //!< "A"
    int count = 0;      //!< 1
    double time = 0.0;  //!< [s]
    qsizetype line = 0; //!< of the comment, from 1
};

//! Samples the reader did not take as they were: a run of missing frames (NaN or empty cells, a
//! repeated frame, a jump in time) that it bridged by linear interpolation, or a duplicated line
//! (the same time and values as the line before) that it dropped (`frames` 0, from == to).
struct RecordingGap
{
    double from = 0.0;       //!< the last good sample before it [s]
    double to = 0.0;         //!< the first good sample after it [s]
    qsizetype firstLine = 0; //!< the first line of the run, from 1
    qsizetype lastLine = 0;  //!< the last line of the run
    int frames = 0;          //!< frames filled in
    QString reason;          //!< in the user's language: "NaN in LKnee.PosY", "repeated frame"
};

struct Recording
{
    QString path;
    //! Evenly or unevenly timed, strictly increasing; gaps filled (see `gaps`).
    std::vector<double> time;               //!< [s], as in the file
    std::vector<planner::BodyFrame> frames; //!< platform axes, mm, rad
    std::vector<RecordingEvent> events;     //!< in file order
    std::vector<RecordingGap> gaps;         //!< what was bridged
    bool millimetres = false;               //!< the file said "# units: mm"
    double rateHz = 0.0;                    //!< the median sampling rate
};

//! Reads `path` (docs/recording-format.md). At least 2 frames. On failure returns nullopt and sets
//! `error` to one line naming the file, the line, the column (by number and header name) and the
//! value.
std::optional<Recording> loadRecording(const QString &path, QString *error);

} // namespace bs
