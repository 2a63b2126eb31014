// --report: the four charts of a plan (position, velocity, acceleration and jerk of the six
// cylinders) rendered with QPainter to a PNG or a PDF, with no window. Needs a QGuiApplication
// (fonts); main() makes one on the offscreen platform for --report.
#pragma once

#include "model/project.h"
#include "planner/plan.h"

#include <QString>

namespace bs::app {

//! Renders the report to `path` (.png or .pdf), atomically. False with `error` on failure.
bool renderReport(const Project &project, const planner::PlanResult &result, const QString &path,
                  QString *error);

} // namespace bs::app
