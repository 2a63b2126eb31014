// Reading project and preset files (internal to the model library).
#pragma once

#include "model/project.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace bs::detail {

inline constexpr const char *kProjectFormat = "balance-studio-project";

//! A number as messages show it: plain digits where they read well (100000, not 1e+05), always
//! the shortest form that reads back exactly; "inf", "-inf", "nan" for the others.
QString formatNumber(double value);

//! Degrees as a file holds them to the radians of the planner's structures, and back: the
//! degrees written are the shortest decimal that reads back as exactly the same radians.
double radiansFromFile(double degrees);
double degreesForFile(double radians);

//! The largest project or preset file read (docs/project-format.md) [bytes].
inline constexpr qint64 kMaxProjectBytes = qint64(64) * 1024 * 1024;

//! A project document; see parseProject().
std::optional<Project> readProject(const QByteArray &json, const QString &source, QString *error);

//! The platform of a preset document (format "balance-studio-preset"); `preset` is left empty.
std::optional<PlatformSpec> readPreset(const QByteArray &json, const QString &source,
                                       QString *error);

} // namespace bs::detail
