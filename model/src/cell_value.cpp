#include "model/cell_value.h"

#include <QCoreApplication>
#include <QLocale>
#include <QRegularExpression>

#include <cmath>
#include <limits>

namespace bs {

namespace {

//! A bound as the user may type it back: the locale's decimal separator, no group separators.
QString bound(double value)
{
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(value, 'g', 10);
}

QString rangeText(const CellRange &range, const QString &unit)
{
    if (!range.minIncluded) {
        return QCoreApplication::translate("bs::CellValue", "above %1 and at most %2 %3")
            .arg(bound(range.min), bound(range.max), unit);
    }
    return QCoreApplication::translate("bs::CellValue", "from %1 to %2 %3")
        .arg(bound(range.min), bound(range.max), unit);
}

} // namespace

QString cellUnit(ViaPointSpace space, int column)
{
    return space == ViaPointSpace::Workspace && column >= 3
               ? QCoreApplication::translate("bs::ViaPointModel", "deg")
               : QCoreApplication::translate("bs::ViaPointModel", "mm");
}

bool CellRange::contains(double value) const
{
    return std::isfinite(value) && value <= max && (minIncluded ? value >= min : value > min);
}

CellRange cellRange(ViaPointSpace space, int column)
{
    if (space == ViaPointSpace::Joint)
        return {0.0, kMaxLengthMm, false};
    if (column >= 3)
        return {-kMaxAngleDeg, kMaxAngleDeg, true};
    return {-kMaxCoordinateMm, kMaxCoordinateMm, true};
}

std::optional<double> parseNumber(const QString &input)
{
    const QString text = input.trimmed();
    const QString point = QLocale().decimalPoint();
    // The decimal separators read: "." and the locale's (one character in every locale Qt has).
    QString separators = QStringLiteral("\\.");
    if (point != QStringLiteral("."))
        separators += QRegularExpression::escape(point);
    const QRegularExpression number(
        QStringLiteral("^([+\\-\u2212]?)(\\d+(?:[%1]\\d*)?|[%1]\\d+)([eE][+\\-]?\\d+)?$")
            .arg(separators));
    const QRegularExpressionMatch match = number.match(text);
    if (!match.hasMatch())
        return std::nullopt;
    QString digits = match.captured(2);
    if (point != QStringLiteral("."))
        digits.replace(point, QStringLiteral("."));
    const QString sign = match.captured(1).isEmpty() || match.captured(1) == QStringLiteral("+")
                             ? QString()
                             : QStringLiteral("-");
    bool ok = false;
    const double value = (sign + digits + match.captured(3)).toDouble(&ok);
    if (!ok || !std::isfinite(value))
        return std::nullopt;
    return value;
}

namespace {

QString rangeProblem(double value, const CellRange &range, const QString &unit)
{
    if (range.contains(value))
        return {};
    return QCoreApplication::translate("bs::CellValue", "%1 %2 is outside the allowed range, %3.")
        .arg(bound(value), unit, rangeText(range, unit));
}

//! parseNumber() within `range`, with the sentences of parseCellValue().
std::optional<double> parseInRange(const QString &text, const CellRange &range, const QString &unit,
                                   QString *error)
{
    const auto value = parseNumber(text);
    if (!value) {
        if (error) {
            const QString allowed = rangeText(range, unit);
            const QString point = QLocale().decimalPoint();
            *error =
                point == QStringLiteral(".")
                    ? QCoreApplication::translate(
                          "bs::CellValue", "\u201c%1\u201d is not a number. Type a number %2, with "
                                           "\u201c.\u201d as the decimal separator.")
                          .arg(text.trimmed().left(40), allowed)
                    : QCoreApplication::translate(
                          "bs::CellValue",
                          "\u201c%1\u201d is not a number. Type a number %2, with "
                          "\u201c%3\u201d or \u201c.\u201d as the decimal separator.")
                          .arg(text.trimmed().left(40), allowed, point);
        }
        return std::nullopt;
    }
    if (const QString problem = rangeProblem(*value, range, unit); !problem.isEmpty()) {
        if (error)
            *error = problem;
        return std::nullopt;
    }
    return value;
}

} // namespace

QString cellRangeProblem(double value, ViaPointSpace space, int column)
{
    return rangeProblem(value, cellRange(space, column), cellUnit(space, column));
}

std::optional<double> parseCellValue(const QString &text, ViaPointSpace space, int column,
                                     QString *error)
{
    return parseInRange(text, cellRange(space, column), cellUnit(space, column), error);
}

QString timingUnit()
{
    return QCoreApplication::translate("bs::ViaPointModel", "s");
}

CellRange timingRange(TimingField field)
{
    return {0.0, kMaxTimingS, field != TimingField::MaxInterval};
}

QString timingRangeProblem(double value, TimingField field)
{
    return rangeProblem(value, timingRange(field), timingUnit());
}

QString timingRangeText(TimingField field)
{
    return rangeText(timingRange(field), timingUnit());
}

std::optional<double> parseTimingValue(const QString &text, TimingField field, QString *error)
{
    return parseInRange(text, timingRange(field), timingUnit(), error);
}

bool timingInRange(const planner::ViaPointTiming &timing)
{
    const bool maxOk = timing.maxInterval == std::numeric_limits<double>::infinity() ||
                       timingRange(TimingField::MaxInterval).contains(timing.maxInterval);
    return (!timing.pinned() || timingRange(TimingField::Arrival).contains(timing.arrival)) &&
           timingRange(TimingField::Hold).contains(timing.hold) &&
           timingRange(TimingField::MinInterval).contains(timing.minInterval) && maxOk;
}

} // namespace bs
