// The drawings of a balance assessment (issue 13; docs/assessment.md) that the Assess dialog and
// the report share: the horizontal path seen from above with its 95 % ellipse, the 3-D path in an
// oblique view, and the measures table; and the report itself, a PDF. Qt GUI only (QPainter), so
// that `--assess --report` renders without widgets.
#pragma once

#include "model/assessment.h"

#include <QColor>
#include <QRectF>
#include <QString>

#include <vector>

class QPainter;

namespace bs::widgets {

//! One recording's path in a drawing.
struct SwayTrace
{
    const AssessmentPhase *phase = nullptr; //!< its prepared path and measures
    QColor colour;
    QString label; //!< the recording's file name
};

//! The colours of the first and the second (compared) recording: Okabe-Ito blue and vermillion.
QColor traceColour(int index);

//! The horizontal path seen from above (forward up, the trainee's right to the right, equal
//! scales) with each trace's 95 % confidence ellipse, axes in mm and a legend.
void paintHorizontalPath(QPainter &painter, const QRectF &area,
                         const std::vector<SwayTrace> &traces);

//! The 3-D path in an oblique view (equal scales), with the x (forward), y (left) and z (up) axes
//! drawn at the origin and a scale bar in mm.
void paint3dPath(QPainter &painter, const QRectF &area, const std::vector<SwayTrace> &traces);

//! The text of a measure's value, in the user's locale with the row's decimals.
QString measureText(const MeasureRow &row);
//! The change from `before` to `after` as a signed percentage ("-12.5 %"); "" when `before` is 0.
QString changeText(double before, double after);

//! Writes the report of `assessment` (and of `compared`, side by side, when given) to `path` as a
//! PDF, atomically: title, recordings and range, the two drawings, the measures of the whole range
//! and of every phase, the preparation and the notes, in the user's language. False with `error`
//! (naming the path) on failure. Safe to call off the GUI thread.
bool renderAssessmentReport(const Assessment &assessment, const Assessment *compared,
                            const QString &path, QString *error);

} // namespace bs::widgets
