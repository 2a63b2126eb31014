#include "report.h"

#include "model/motion_file.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace bs::app {

namespace {

constexpr int kCurvePoints = 1200; //!< samples per curve: finer than any pixel column

//! Translation context of this file's messages (lupdate reads Q_DECLARE_TR_FUNCTIONS).
struct ReportText
{
    Q_DECLARE_TR_FUNCTIONS(Report)
};

//! Colours that stay distinct in print and for common colour blindness (Okabe-Ito).
const std::array<QColor, planner::kCylinders> kColours{QColor(0, 114, 178),  QColor(230, 159, 0),
                                                       QColor(0, 158, 115),  QColor(204, 121, 167),
                                                       QColor(86, 180, 233), QColor(213, 94, 0)};

//! A "nice" tick step near range / 6.
double tickStep(double range)
{
    const double raw = range / 6.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (raw <= m * magnitude)
            return m * magnitude;
    return 10.0 * magnitude;
}

struct Chart
{
    QString title;
    std::array<std::vector<double>, planner::kCylinders> values;
    std::vector<double> limits; //!< drawn as dashed lines
};

void drawChart(QPainter &p, const QRectF &area, const Chart &chart, const std::vector<double> &t,
               double totalTime)
{
    const QFontMetricsF fm(p.font());
    const QRectF plot = area.adjusted(fm.horizontalAdvance(QStringLiteral("-00000.0")) + 8,
                                      fm.height() * 1.6, -10, -fm.height() * 2.2);
    double lo = 0.0, hi = 0.0;
    bool first = true;
    for (const auto &series : chart.values)
        for (double v : series) {
            lo = first ? v : std::min(lo, v);
            hi = first ? v : std::max(hi, v);
            first = false;
        }
    for (double l : chart.limits) {
        lo = std::min(lo, l);
        hi = std::max(hi, l);
    }
    if (!(hi > lo)) {
        lo -= 1.0;
        hi += 1.0;
    }
    const double margin = 0.05 * (hi - lo);
    lo -= margin;
    hi += margin;
    auto x = [&](double time) { return plot.left() + plot.width() * time / totalTime; };
    auto y = [&](double v) { return plot.bottom() - plot.height() * (v - lo) / (hi - lo); };

    p.setPen(Qt::black);
    p.drawText(QRectF(area.left(), area.top(), area.width(), fm.height() * 1.4),
               Qt::AlignHCenter | Qt::AlignVCenter, chart.title);
    // Grid and tick labels.
    p.setPen(QPen(QColor(225, 225, 225), 1));
    const double yStep = tickStep(hi - lo);
    for (double v = std::ceil(lo / yStep) * yStep; v <= hi; v += yStep) {
        p.setPen(QPen(QColor(225, 225, 225), 1));
        p.drawLine(QPointF(plot.left(), y(v)), QPointF(plot.right(), y(v)));
        p.setPen(Qt::darkGray);
        p.drawText(
            QRectF(area.left(), y(v) - fm.height() / 2, plot.left() - area.left() - 4, fm.height()),
            Qt::AlignRight | Qt::AlignVCenter, QString::number(v, 'g', 6));
    }
    const double xStep = tickStep(totalTime);
    for (double s = 0.0; s <= totalTime + 1e-9; s += xStep) {
        p.setPen(QPen(QColor(225, 225, 225), 1));
        p.drawLine(QPointF(x(s), plot.top()), QPointF(x(s), plot.bottom()));
        p.setPen(Qt::darkGray);
        p.drawText(QRectF(x(s) - 40, plot.bottom() + 2, 80, fm.height()), Qt::AlignCenter,
                   QString::number(s, 'g', 6));
    }
    p.drawText(QRectF(plot.left(), plot.bottom() + fm.height(), plot.width(), fm.height()),
               Qt::AlignCenter, ReportText::tr("time [s]"));
    p.setPen(QPen(Qt::black, 1));
    p.drawRect(plot);
    // Limits.
    p.setPen(QPen(QColor(200, 0, 0), 1.2, Qt::DashLine));
    for (double l : chart.limits)
        p.drawLine(QPointF(plot.left(), y(l)), QPointF(plot.right(), y(l)));
    // Curves.
    p.setRenderHint(QPainter::Antialiasing, true);
    for (int j = 0; j < planner::kCylinders; ++j) {
        QPainterPath path;
        const auto &series = chart.values[std::size_t(j)];
        for (std::size_t k = 0; k < series.size(); ++k) {
            const QPointF point(x(t[k]), y(series[k]));
            if (k == 0)
                path.moveTo(point);
            else
                path.lineTo(point);
        }
        p.setPen(QPen(kColours[std::size_t(j)], 1.6));
        p.drawPath(path);
    }
    p.setRenderHint(QPainter::Antialiasing, false);
}

void paintReport(QPainter &p, const QRectF &page, const Project &project,
                 const planner::PlanResult &result)
{
    const planner::JointSpline &spline = result.spline;
    const double total = spline.totalTime();
    std::vector<double> t;
    std::array<Chart, 4> charts{Chart{ReportText::tr("Position [mm]"), {}, {}},
                                Chart{ReportText::tr("Velocity [mm/s]"), {}, {}},
                                Chart{ReportText::tr("Acceleration [mm/s^2]"), {}, {}},
                                Chart{ReportText::tr("Jerk [mm/s^3]"), {}, {}}};
    for (int k = 0; k <= kCurvePoints; ++k) {
        // The jerk is piecewise constant: evaluate just inside each side of a step.
        const double time = total * k / kCurvePoints;
        t.push_back(time);
        const planner::JointSpline::Sample s = spline.evaluate(time);
        for (int j = 0; j < planner::kCylinders; ++j) {
            charts[0].values[std::size_t(j)].push_back(s.position[j]);
            charts[1].values[std::size_t(j)].push_back(s.velocity[j]);
            charts[2].values[std::size_t(j)].push_back(s.acceleration[j]);
            charts[3].values[std::size_t(j)].push_back(s.jerk[j]);
        }
    }
    const planner::Limits &limits = project.platform.limits;
    const double vMax = *std::max_element(limits.velocity.begin(), limits.velocity.end());
    const double aMax = *std::max_element(limits.acceleration.begin(), limits.acceleration.end());
    charts[0].limits = {limits.strokeMin, limits.strokeMax};
    charts[1].limits = {-vMax, vMax};
    charts[2].limits = {-aMax, aMax};

    p.fillRect(page, Qt::white);
    const QFontMetricsF fm(p.font());
    const double header = fm.height() * 3.2;
    p.setPen(Qt::black);
    const QString title =
        ReportText::tr("%1: %2 policy, total time %3 s, jerk %4 mm^2/s^5 (equal intervals %5)")
            .arg(project.name.isEmpty() ? ReportText::tr("Untitled project") : project.name,
                 QLatin1String(planner::toString(result.policy)),
                 QString::number(result.totalTime, 'f', 3), QString::number(result.jerk, 'e', 3),
                 QString::number(result.baselineJerk, 'e', 3));
    p.drawText(QRectF(page.left(), page.top(), page.width(), fm.height() * 1.5), Qt::AlignCenter,
               title);
    // Legend.
    double lx = page.center().x() - 3 * 110;
    const double ly = page.top() + fm.height() * 1.6;
    for (int j = 0; j < planner::kCylinders; ++j) {
        p.setPen(QPen(kColours[std::size_t(j)], 3));
        p.drawLine(QPointF(lx, ly + fm.height() / 2), QPointF(lx + 24, ly + fm.height() / 2));
        p.setPen(Qt::black);
        p.drawText(QPointF(lx + 30, ly + fm.ascent()), ReportText::tr("cylinder %1").arg(j + 1));
        lx += 110;
    }
    p.setPen(QPen(QColor(200, 0, 0), 1.2, Qt::DashLine));
    p.drawLine(QPointF(lx, ly + fm.height() / 2), QPointF(lx + 24, ly + fm.height() / 2));
    p.setPen(Qt::black);
    p.drawText(QPointF(lx + 30, ly + fm.ascent()), ReportText::tr("limits"));

    const QRectF body = page.adjusted(0, header, 0, 0);
    const double w = body.width() / 2, h = body.height() / 2;
    for (int c = 0; c < 4; ++c) {
        const QRectF area(body.left() + (c % 2) * w, body.top() + (c / 2) * h, w, h);
        drawChart(p, area.adjusted(6, 6, -6, -6), charts[std::size_t(c)], t, total);
    }
}

} // namespace

bool renderReport(const Project &project, const planner::PlanResult &result, const QString &path,
                  QString *error)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    const bool pdf =
        QFileInfo(path).suffix().compare(QStringLiteral("pdf"), Qt::CaseInsensitive) == 0;
    if (pdf) {
        QPdfWriter writer(&buffer);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageOrientation(QPageLayout::Landscape);
        writer.setResolution(150);
        writer.setTitle(project.name);
        writer.setCreator(QStringLiteral("Balance Studio"));
        QPainter painter(&writer);
        if (!painter.isActive()) {
            if (error)
                *error = ReportText::tr("%1: cannot render the PDF").arg(path);
            return false;
        }
        paintReport(painter, QRectF(0, 0, writer.width(), writer.height()), project, result);
    } else {
        QImage image(1800, 1200, QImage::Format_RGB32);
        {
            QPainter painter(&image);
            QFont font = painter.font();
            font.setPixelSize(16);
            painter.setFont(font);
            paintReport(painter, QRectF(image.rect()), project, result);
        }
        if (!image.save(&buffer, "PNG")) {
            if (error)
                *error = ReportText::tr("%1: cannot encode the PNG").arg(path);
            return false;
        }
    }
    buffer.close();
    return writeFileAtomically(path, bytes, error);
}

} // namespace bs::app
