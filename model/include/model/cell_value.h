// A value of the via-point table as a user types or pastes it: one number parser for the cell
// editor and for pasted or imported rows, and the bounds a value must keep so that the project
// file reads it back (docs/project-format.md, the "absurd" bounds).
#pragma once

#include "model/project.h"

#include <QString>

#include <optional>

namespace bs {

// Far beyond any platform, small enough that the planner's arithmetic stays well inside double
// precision. The project reader enforces them; the table refuses values beyond them.
inline constexpr double kMaxCoordinateMm = 1e5; //!< translations, hinge points, radii, height [mm]
inline constexpr double kMaxAngleDeg = 180.0;   //!< roll, pitch, yaw [deg]
inline constexpr double kMaxLengthMm = 1e6;     //!< cylinder lengths and strokes [mm]
inline constexpr double kMaxTimingS = 1e5;      //!< pinned arrivals, holds, interval bounds [s]
//! Cylinder velocity and acceleration limits, boundary values [mm/s], [mm/s^2]; --verify holds a
//! motion file's declared limits to them too.
inline constexpr double kMaxRate = 1e6;
//! A plan's total time, total_time_s [s] (above 0): the project file, --total-time, --verify.
inline constexpr double kMaxTotalTimeS = 1e5;

//! The values column `column` (0-5) of a via point may hold.
struct CellRange
{
    double min = 0.0;        //!< in the column's unit (mm or deg)
    double max = 0.0;        //!< in the column's unit, included
    bool minIncluded = true; //!< false for lengths: they must be above 0
    bool contains(double value) const;
};

CellRange cellRange(ViaPointSpace space, int column);
//! The column's unit in the user's language: "mm" or "deg".
QString cellUnit(ViaPointSpace space, int column);

//! Reads a number as typed or pasted: an optional sign, digits with at most one decimal
//! separator (the locale's, QLocale(), or "."), an optional exponent ("1e-3"). Anything else
//! (group separators, units, words) gives nullopt: nothing is guessed or silently changed.
std::optional<double> parseNumber(const QString &text);

//! Reads a value for column `column`: parseNumber() within cellRange(). On failure returns
//! nullopt and sets `error` to one sentence that names the allowed range.
std::optional<double> parseCellValue(const QString &text, ViaPointSpace space, int column,
                                     QString *error);

//! Empty when `value` fits column `column`, else the sentence parseCellValue() gives.
QString cellRangeProblem(double value, ViaPointSpace space, int column);

//! What a via point may say about time, one column of the table each (planner/timing.h).
enum class TimingField
{
    Arrival,     //!< the pinned arrival [s]
    Hold,        //!< the hold [s]
    MinInterval, //!< the least interval to the next via point [s]
    MaxInterval, //!< the largest interval to the next via point [s]
};

//! The values a timing field may hold [s]: 0 to kMaxTimingS, the largest interval above 0.
CellRange timingRange(TimingField field);
//! Empty when `value` fits `field`, else one sentence naming the allowed range.
QString timingRangeProblem(double value, TimingField field);
//! The unit of the timing fields in the user's language: "s".
QString timingUnit();
//! The allowed range in words ("from 0 to 100000 s"), for tooltips.
QString timingRangeText(TimingField field);
//! Reads a timing value: parseNumber() within timingRange(). On failure returns nullopt and sets
//! `error` as parseCellValue() does. An empty text is for the caller (it clears the field).
std::optional<double> parseTimingValue(const QString &text, TimingField field, QString *error);
//! True when every value of `timing` is within timingRange() (NaN: no pin, infinity: no bound).
bool timingInRange(const planner::ViaPointTiming &timing);

} // namespace bs
