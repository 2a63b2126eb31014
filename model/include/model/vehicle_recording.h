// A vehicle recording for the washout segments of a session (issue 10; docs/washout.md): a CSV of
// the simulated vehicle's specific force and angular velocity over time.
#pragma once

#include "planner/washout.h"

#include <QString>

#include <optional>
#include <vector>

namespace bs {

//! Bounds that keep a hostile or mistaken file from exhausting memory or time.
inline constexpr qint64 kVehicleRecordingMaxBytes = 64LL * 1024 * 1024;
inline constexpr int kVehicleRecordingMaxSamples = 1000000;
inline constexpr qsizetype kVehicleRecordingMaxLineLength = 4096; //!< [bytes]
inline constexpr double kVehicleRecordingMaxDuration = 3600.0;    //!< last - first time [s]
inline constexpr double kVehicleRecordingMaxTime = 1.0e6;         //!< |time| [s]
inline constexpr double kVehicleRecordingMaxForce = 100.0;        //!< |ax|, |ay|, |az| [m/s^2]
inline constexpr double kVehicleRecordingMaxRate = 3600.0;        //!< |p|, |q|, |r| [deg/s]

//! Reads `path`: one sample a line, `time_s,ax,ay,az,p,q,r` (time [s], specific force in the
//! vehicle's body frame, x forward, y left, z up [m/s^2], +g up at rest; angular velocity
//! [deg/s], converted to rad/s). The header line is optional; the separator is ',', ';' or a
//! tab (the first line's), decimals use '.'; empty lines and lines starting with '#' are
//! skipped; a line longer than kVehicleRecordingMaxLineLength is refused. At least 2 samples,
//! times strictly increasing. Empty on failure, with `error` (when given) naming the file, the
//! line, the column and the value.
std::optional<std::vector<planner::VehicleSample>> loadVehicleRecording(const QString &path,
                                                                        QString *error);

} // namespace bs
