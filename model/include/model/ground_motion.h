// Ground acceleration records for the earthquake generator (issue 10): a CSV of time and
// acceleration, or the PEER NGA AT2 text format. docs/generators.md describes both.
#pragma once

#include "planner/generators.h"

#include <QString>

#include <optional>

namespace bs {

//! Standard gravity [m/s^2]: records in g are multiplied by it.
inline constexpr double kStandardGravity = 9.80665;
//! The most samples a record may hold, and the longest line a record file may have [bytes].
inline constexpr qsizetype kGroundMotionMaxSamples = 10'000'000;
inline constexpr qsizetype kGroundMotionMaxLineLength = 4096;
//! The largest record file read [bytes].
inline constexpr qint64 kGroundMotionMaxBytes = 512LL * 1024 * 1024;

//! Reads a ground acceleration record: a file ending in ".at2" (any case) as PEER NGA AT2 (four
//! header lines, the fourth with NPTS and DT, then the NPTS values in g, several to a line), any
//! other as CSV: an optional header line, then "time [s], acceleration" rows separated by ",",
//! ";" or a tab with '.' decimals, evenly sampled; the acceleration in g when `csvInG`, in m/s^2
//! otherwise. Returns the acceleration in m/s^2, or nullopt and, in `error`, a message naming the
//! file, the line and the value.
std::optional<planner::GroundMotion> loadGroundMotion(const QString &path, bool csvInG,
                                                      QString *error);

} // namespace bs
