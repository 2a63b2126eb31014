// What the command line prints about a plan or a verified motion file: the human summary (one
// table of facts, one of the cylinders, the violations) and the JSON objects (README.md).
#pragma once

#include "model/motion_verify.h"
#include "model/pipeline.h"
#include "planner/plan.h"

#include <QJsonObject>
#include <QString>

class QTextStream;

namespace bs::app {

//! The text summary of a plan of the project file `projectPath`: limit use against the true
//! limits, and against the planning limits too when the project keeps a margin.
QString planSummary(const PlannedProject &planned, const QString &projectPath);

//! The JSON object of a plan (README, "--json"): status, message and every figure.
QJsonObject planJson(const PlannedProject &planned, const QString &projectPath);

//! The JSON object of a --verify run.
QJsonObject verifyJson(const MotionCheck &check, const QString &path);

//! The one line of a --verify run that passed.
QString verifyLine(const MotionCheck &check, const QString &path);

//! The one way the command line writes JSON: indented, on `out`.
void writeJson(QTextStream &out, const QJsonObject &object);

} // namespace bs::app
