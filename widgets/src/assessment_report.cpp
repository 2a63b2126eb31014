// The drawings and the report of a balance assessment (widgets/assessment_report.h).
#include "widgets/assessment_report.h"

#include "model/atomic_file.h"
#include "widgets/chart_style.h"

#include <Eigen/Geometry>

#include <QBuffer>
#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QLocale>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bs::widgets {

namespace {

struct ReportText
{
    Q_DECLARE_TR_FUNCTIONS(bs::AssessmentReport)
};

//! Points on the ellipse's outline in (x, y) [mm].
std::vector<Eigen::Vector2d> ellipseOutline(const planner::ConfidenceEllipse &e)
{
    constexpr int kSteps = 120;
    std::vector<Eigen::Vector2d> points;
    const Eigen::Vector2d u(std::cos(e.angle), std::sin(e.angle));
    const Eigen::Vector2d v(-u.y(), u.x());
    for (int k = 0; k <= kSteps; ++k) {
        const double t = 2.0 * std::numbers::pi * k / kSteps;
        points.push_back(e.centre + e.major * std::cos(t) * u + e.minor * std::sin(t) * v);
    }
    return points;
}

//! Axis ticks over [lo, hi] with a round step.
std::vector<double> ticks(double lo, double hi, double count)
{
    const double step = chart_style::tickStep(hi - lo, count);
    std::vector<double> values;
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
        values.push_back(std::abs(v) < 1e-9 * step ? 0.0 : v);
    return values;
}

void drawLegend(QPainter &p, const QRectF &plot, const std::vector<SwayTrace> &traces)
{
    const QFontMetricsF fm(p.font());
    double y = plot.top() + 4;
    for (const SwayTrace &t : traces) {
        p.setPen(QPen(t.colour, 2));
        p.drawLine(QPointF(plot.left() + 6, y + fm.height() / 2),
                   QPointF(plot.left() + 24, y + fm.height() / 2));
        p.setPen(Qt::black);
        p.drawText(QPointF(plot.left() + 28, y + fm.ascent()), t.label);
        y += fm.height() * 1.1;
    }
}

//! In the user's locale (its decimal separator), without group separators: "1657.1" reads
//! unambiguously in a table, whatever the locale's grouping.
QString number(double value, int decimals)
{
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale.toString(value, 'f', decimals);
}

//! Starts a drawing: saves the painter, turns antialiasing on and writes `title` above it.
void beginDrawing(QPainter &p, const QRectF &area, const QString &title)
{
    p.save();
    p.setRenderHint(QPainter::Antialiasing);
    const QFontMetricsF fm(p.font());
    p.setPen(Qt::black);
    p.drawText(QRectF(area.left(), area.top(), area.width(), fm.height() * 1.4),
               Qt::AlignHCenter | Qt::AlignVCenter, title);
}

//! A trace's path through `toScreen`, in its colour, a little transparent.
template <typename ToScreen>
void drawTrace(QPainter &p, const SwayTrace &trace, int alpha, const ToScreen &toScreen)
{
    QPainterPath path;
    const auto &points = trace.phase->path.points;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const QPointF s = toScreen(points[i]);
        i == 0 ? path.moveTo(s) : path.lineTo(s);
    }
    QColor line = trace.colour;
    line.setAlpha(alpha);
    p.setPen(QPen(line, 0.8));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
}

} // namespace

QColor traceColour(int index)
{
    return index == 0 ? QColor(0x00, 0x72, 0xB2) : QColor(0xD5, 0x5E, 0x00);
}

void paintHorizontalPath(QPainter &p, const QRectF &area, const std::vector<SwayTrace> &traces)
{
    beginDrawing(p, area, ReportText::tr("Horizontal path, seen from above"));
    const QFontMetricsF fm(p.font());
    const QRectF frame = area.adjusted(fm.horizontalAdvance(QStringLiteral("-000")) + 10,
                                       fm.height() * 1.6, -6, -fm.height() * 2.4);
    // Screen right is the trainee's right (-y), screen up is forward (+x).
    double extent = 1.0; // [mm], half the side of the square shown
    for (const SwayTrace &t : traces) {
        for (const Eigen::Vector3d &q : t.phase->path.points)
            extent = std::max({extent, std::abs(q.x()), std::abs(q.y())});
        for (const Eigen::Vector2d &q : ellipseOutline(t.phase->measures.ellipse))
            extent = std::max({extent, std::abs(q.x()), std::abs(q.y())});
    }
    extent *= 1.08;
    const double side = std::min(frame.width(), frame.height());
    const QRectF plot(frame.center().x() - side / 2, frame.center().y() - side / 2, side, side);
    const auto toScreen = [&](double x, double y) {
        return QPointF(plot.center().x() + (-y) / extent * side / 2,
                       plot.center().y() - x / extent * side / 2);
    };
    p.setPen(QPen(QColor(0, 0, 0, 40), 0.5));
    for (double v : ticks(-extent, extent, 4)) {
        p.drawLine(toScreen(-extent, -v), toScreen(extent, -v));
        p.drawLine(toScreen(v, extent), toScreen(v, -extent));
    }
    p.setPen(Qt::black);
    p.drawRect(plot);
    for (double v : ticks(-extent, extent, 4)) {
        const QPointF bottom = toScreen(-extent, -v);
        p.drawText(QRectF(bottom.x() - 40, plot.bottom() + 2, 80, fm.height()), Qt::AlignHCenter,
                   number(v, 0));
        const QPointF left = toScreen(v, extent);
        p.drawText(QRectF(area.left(), left.y() - fm.height() / 2, plot.left() - area.left() - 4,
                          fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, number(v, 0));
    }
    p.drawText(QRectF(plot.left(), plot.bottom() + fm.height() + 2, plot.width(), fm.height()),
               Qt::AlignHCenter, ReportText::tr("to the right [mm]"));
    p.save();
    p.translate(area.left() + fm.height() * 0.1, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-plot.height() / 2, -fm.height() * 0.1, plot.height(), fm.height()),
               Qt::AlignHCenter, ReportText::tr("forward [mm]"));
    p.restore();

    p.setClipRect(plot);
    for (const SwayTrace &t : traces) {
        drawTrace(p, t, 170, [&](const Eigen::Vector3d &q) { return toScreen(q.x(), q.y()); });
        QPainterPath outline;
        const auto ellipse = ellipseOutline(t.phase->measures.ellipse);
        for (std::size_t i = 0; i < ellipse.size(); ++i) {
            const QPointF s = toScreen(ellipse[i].x(), ellipse[i].y());
            i == 0 ? outline.moveTo(s) : outline.lineTo(s);
        }
        p.setPen(QPen(t.colour, 2, Qt::DashLine));
        p.drawPath(outline);
    }
    p.setClipping(false);
    drawLegend(p, plot, traces);
    p.restore();
}

void paint3dPath(QPainter &p, const QRectF &area, const std::vector<SwayTrace> &traces)
{
    beginDrawing(p, area, ReportText::tr("3D path, oblique view"));
    const QFontMetricsF fm(p.font());
    const QRectF plot = area.adjusted(6, fm.height() * 1.6, -6, -fm.height() * 1.6);
    // The viewer stands in front and to the right of the trainee, a little above: azimuth
    // 30 degrees from straight ahead, elevation 20 degrees (an orthographic projection).
    const double az = 30.0 * std::numbers::pi / 180.0, el = 20.0 * std::numbers::pi / 180.0;
    const Eigen::Vector3d forwardView(std::cos(az) * std::cos(el), -std::sin(az) * std::cos(el),
                                      std::sin(el)); // towards the viewer
    const Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(forwardView).normalized();
    const Eigen::Vector3d up = forwardView.cross(right);
    double extent = 1.0;
    for (const SwayTrace &t : traces)
        for (const Eigen::Vector3d &q : t.phase->path.points)
            extent = std::max(extent, q.cwiseAbs().maxCoeff());
    extent *= 1.1;
    const double scale = std::min(plot.width(), plot.height()) / 2.0 / (extent * 1.2);
    const auto toScreen = [&](const Eigen::Vector3d &q) {
        return QPointF(plot.center().x() + q.dot(right) * scale,
                       plot.center().y() - q.dot(up) * scale);
    };
    // The axes through the path's mean, each `extent` long, labelled.
    const char *names[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(k) * extent;
        p.setPen(QPen(QColor(0, 0, 0, 120), 1));
        p.drawLine(toScreen(-axis), toScreen(axis));
        p.setPen(Qt::black);
        const QPointF end = toScreen(axis * 1.08);
        p.drawText(QRectF(end.x() - 10, end.y() - fm.height() / 2, 20, fm.height()),
                   Qt::AlignCenter, QLatin1String(names[k]));
    }
    p.setClipRect(plot);
    for (const SwayTrace &t : traces) {
        drawTrace(p, t, 190, toScreen);
    }
    p.setClipping(false);
    // A scale bar of a round length.
    const double bar = chart_style::tickStep(extent, 1.5);
    const QPointF start(plot.left() + 8, plot.bottom() - 6);
    p.setPen(QPen(Qt::black, 1.5));
    p.drawLine(start, start + QPointF(bar * scale, 0));
    p.drawText(QPointF(start.x(), start.y() - 4), ReportText::tr("%1 mm").arg(number(bar, 0)));
    drawLegend(p, plot, traces);
    p.restore();
}

QString measureText(const MeasureRow &row)
{
    // A frequency of a path with no power in the spectrum's band is not a number: a dash.
    if (!std::isfinite(row.value))
        return QStringLiteral("\u2014");
    return number(row.value, row.decimals);
}

QString changeText(double before, double after)
{
    if (!(std::abs(before) > 0.0) || !std::isfinite(after))
        return {};
    double percent = 100.0 * (after - before) / std::abs(before);
    if (std::abs(percent) < 0.05)
        percent = 0.0; // no "-0.0 %"
    return ReportText::tr("%1 %").arg((percent > 0 ? QStringLiteral("+") : QString()) +
                                      number(percent, 1));
}

namespace {

//! One table of measures: a header row, then the measures of each assessment side by side.
double drawTable(QPainter &p, double top, double left, double width, const QString &title,
                 const std::vector<const AssessmentPhase *> &phases,
                 const std::vector<QString> &headers)
{
    const QFontMetricsF fm(p.font());
    const double rowHeight = fm.height() * 1.25;
    QFont bold = p.font();
    bold.setBold(true);
    p.save();
    p.setFont(bold);
    p.drawText(QPointF(left, top + fm.ascent()), title);
    p.restore();
    top += rowHeight * 1.2;
    const bool compare = phases.size() == 2 && phases[1];
    const double nameWidth = width * (compare ? 0.40 : 0.55);
    const double valueWidth = (width - nameWidth) / (compare ? 3.0 : 1.0);
    const auto cell = [&](int column, double y, const QString &text, bool right) {
        const double x = column == 0 ? left : left + nameWidth + (column - 1) * valueWidth;
        const double w = column == 0 ? nameWidth : valueWidth - 6;
        p.drawText(QRectF(x, y, w, rowHeight),
                   (right ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter, text);
    };
    p.save();
    p.setFont(bold);
    cell(0, top, ReportText::tr("Measure"), false);
    for (std::size_t k = 0; k < headers.size() && k < (compare ? 2u : 1u); ++k)
        cell(int(k) + 1, top, headers[k], true);
    if (compare)
        cell(3, top, ReportText::tr("Change"), true);
    p.restore();
    top += rowHeight;
    p.drawLine(QPointF(left, top), QPointF(left + width, top));
    const auto first = measureRows(phases[0]->measures);
    const auto second = compare ? measureRows(phases[1]->measures) : std::vector<MeasureRow>{};
    for (std::size_t r = 0; r < first.size(); ++r) {
        if (r % 2 == 1)
            p.fillRect(QRectF(left, top, width, rowHeight), QColor(0, 0, 0, 12));
        cell(0, top, QStringLiteral("%1 [%2]").arg(first[r].name, first[r].unit), false);
        cell(1, top, measureText(first[r]), true);
        if (compare) {
            cell(2, top, measureText(second[r]), true);
            cell(3, top, changeText(first[r].value, second[r].value), true);
        }
        top += rowHeight;
    }
    return top + rowHeight * 0.6;
}

QString rangeText(const Assessment &a)
{
    return ReportText::tr("%1 s to %2 s (%3 s)")
        .arg(number(a.whole.from, 2), number(a.whole.to, 2), number(a.whole.to - a.whole.from, 2));
}

} // namespace

bool renderAssessmentReport(const Assessment &assessment, const Assessment *compared,
                            const QString &path, QString *error)
{
    QByteArray bytes;
    {
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        QPdfWriter writer(&buffer);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setResolution(144);
        writer.setTitle(ReportText::tr("Balance assessment"));
        writer.setCreator(QStringLiteral("Balance Studio"));
        QPainter p(&writer);
        const QRectF page(0, 0, writer.width(), writer.height());
        const double margin = 36;
        const QRectF body = page.adjusted(margin, margin, -margin, -margin);
        QFont font = p.font();
        font.setPointSizeF(9);
        p.setFont(font);
        const QFontMetricsF fm(font);
        double y = body.top();
        {
            QFont title = font;
            title.setPointSizeF(15);
            title.setBold(true);
            p.save();
            p.setFont(title);
            p.drawText(QPointF(body.left(), y + QFontMetricsF(title).ascent()),
                       ReportText::tr("Balance assessment"));
            y += QFontMetricsF(title).height() * 1.3;
            p.restore();
        }
        const auto line = [&](const QString &text) {
            p.drawText(QRectF(body.left(), y, body.width(), fm.height() * 3),
                       Qt::AlignLeft | Qt::TextWordWrap, text);
            y += p.boundingRect(QRectF(body.left(), y, body.width(), fm.height() * 3),
                                Qt::AlignLeft | Qt::TextWordWrap, text)
                     .height() +
                 2;
        };
        const QString first = QFileInfo(assessment.recordingPath).fileName();
        line(ReportText::tr("Recording: %1, %2").arg(first, rangeText(assessment)));
        QString second;
        if (compared) {
            second = QFileInfo(compared->recordingPath).fileName();
            line(ReportText::tr("Compared with: %1, %2").arg(second, rangeText(*compared)));
        }
        const AssessmentSettings &s = assessment.settings;
        line(ReportText::tr("Centre of gravity from eq. (24)-(25) with the segment fractions %1 "
                            "(thigh) and %2 (calf); resampled at %3 Hz, Butterworth low-pass of "
                            "order %4 at %5 Hz run forwards and backwards, centred. Axes: x "
                            "forward, y left, z up.")
                 .arg(number(s.fractions.thigh, 4), number(s.fractions.calf, 4),
                      number(s.filter.resampleHz, 0), QString::number(s.filter.order),
                      number(s.filter.cutoffHz, 1)));
        line(ReportText::tr("Created %1 by Balance Studio.")
                 .arg(QLocale().toString(QDateTime::currentDateTime(), QLocale::ShortFormat)));
        y += fm.height() * 0.5;

        std::vector<SwayTrace> traces{{&assessment.whole, traceColour(0), first}};
        if (compared)
            traces.push_back({&compared->whole, traceColour(1), second});
        const double drawing = std::min(body.width() / 2.0, body.height() * 0.36);
        paintHorizontalPath(p, QRectF(body.left(), y, body.width() / 2.0, drawing), traces);
        paint3dPath(p, QRectF(body.left() + body.width() / 2.0, y, body.width() / 2.0, drawing),
                    traces);
        y += drawing + fm.height();

        std::vector<QString> headers{first};
        if (compared)
            headers.push_back(second);
        const double tableHeight = fm.height() * 1.25 * 17;
        const auto table = [&](const QString &title, const AssessmentPhase *a,
                               const AssessmentPhase *b) {
            if (y + tableHeight > body.bottom()) {
                writer.newPage();
                y = body.top();
            }
            y = drawTable(p, y, body.left(), body.width(), title, {a, b}, headers);
        };
        table(assessment.whole.name, &assessment.whole, compared ? &compared->whole : nullptr);
        for (const AssessmentPhase &phase : assessment.phases) {
            const AssessmentPhase *other = nullptr;
            if (compared)
                for (const AssessmentPhase &c : compared->phases)
                    if (c.fromEvent == phase.fromEvent && c.toEvent == phase.toEvent)
                        other = &c;
            table(ReportText::tr("%1 (%2 s to %3 s)")
                      .arg(phase.name, number(phase.from, 2), number(phase.to, 2)),
                  &phase, other);
        }
        // With two recordings each note says whose it is.
        QStringList notes;
        for (const QString &n : assessment.notes)
            notes.push_back(compared ? QStringLiteral("%1: %2").arg(first, n) : n);
        if (compared)
            for (const QString &n : compared->notes)
                notes.push_back(QStringLiteral("%1: %2").arg(second, n));
        if (!notes.isEmpty()) {
            if (y + fm.height() * double(notes.size() + 2) > body.bottom()) {
                writer.newPage();
                y = body.top();
            }
            line(ReportText::tr("Notes:"));
            for (const QString &n : notes)
                line(QStringLiteral("• ") + n);
        }
        if (!p.end()) {
            if (error)
                *error = ReportText::tr("%1: the report could not be drawn").arg(path);
            return false;
        }
    }
    return writeFileAtomically(path, bytes, error);
}

} // namespace bs::widgets
