#include "plan_chart_view.h"

#include "widgets/chart_style.h"

#include <QChart>
#include <QGraphicsLayout>
#include <QKeyEvent>
#include <QLegend>
#include <QMouseEvent>
#include <QPainter>
#include <QValueAxis>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <utility>

namespace bs::widgets {

namespace {

QValueAxis *timeAxis(QChart *chart)
{
    const auto axes = chart->axes(Qt::Horizontal);
    return axes.isEmpty() ? nullptr : qobject_cast<QValueAxis *>(axes.constFirst());
}

} // namespace

PlanChartView::PlanChartView(QChart *chart, QWidget *parent)
    : QChartView(chart, parent)
{
    setRenderHint(QPainter::Antialiasing, true);
    setRubberBand(QChartView::HorizontalRubberBand);
    setMouseTracking(true);
    // Tab reaches every chart: arrows pan, +/- zoom, Home shows everything (keyPressEvent).
    setFocusPolicy(Qt::StrongFocus);
    // Four of them, the page tabs above them and the rest of the window fit a 700 px screen.
    setMinimumHeight(96);
    // With a fixed plot area (layoutPlotArea) Qt Charts no longer resizes the chart's background:
    // the view paints it instead, so that a window made larger than at its first layout shows no
    // grey band on the right.
    setBackgroundBrush(chart->backgroundBrush());
    chart->setBackgroundVisible(false);
    // The overlays of drawForeground follow the time axis: after a zoom the whole viewport is
    // repainted, or parts of the old markers would stay where only the series were redrawn.
    if (QValueAxis *axis = timeAxis(chart))
        connect(axis, &QValueAxis::rangeChanged, viewport(), qOverload<>(&QWidget::update));
}

void PlanChartView::setVerticalMargins(int top, int bottom)
{
    m_top = top;
    m_bottom = bottom;
    layoutPlotArea();
}

void PlanChartView::setMarkers(std::vector<double> viaPoints, std::vector<double> virtualKnots)
{
    m_viaPoints = std::move(viaPoints);
    m_virtualKnots = std::move(virtualKnots);
    viewport()->update();
}

void PlanChartView::setHighlights(std::vector<Highlight> highlights)
{
    m_highlights = std::move(highlights);
    viewport()->update();
}

void PlanChartView::setCursorTime(std::optional<double> t)
{
    if (m_cursor == t)
        return;
    m_cursor = t;
    viewport()->update();
}

void PlanChartView::setPlayhead(std::optional<double> t)
{
    if (m_playhead == t)
        return;
    m_playhead = t;
    viewport()->update();
}

void PlanChartView::setTimingMarks(std::vector<Span> holds, std::vector<double> pins,
                                   std::vector<Cue> cues, bool muted)
{
    m_holds = std::move(holds);
    m_pins = std::move(pins);
    m_cues = std::move(cues);
    m_timingMuted = muted;
    viewport()->update();
}

void PlanChartView::setSegmentBands(std::vector<SegmentBand> bands)
{
    if (bands == m_bands)
        return;
    m_bands = std::move(bands);
    viewport()->update();
}

void PlanChartView::setSelection(std::optional<Span> span)
{
    if (m_selection == span)
        return;
    m_selection = span;
    viewport()->update();
}

int PlanChartView::viewportX(double t) const
{
    const QRectF area = chart()->mapRectToScene(chart()->plotArea());
    const double offset = area.left() - chart()->plotArea().left();
    return mapFromScene(QPointF(xAt(t) + offset, area.center().y())).x();
}

void PlanChartView::setTimeLimits(double from, double to)
{
    m_limitFrom = from;
    m_limitTo = std::max(to, from + 1e-9);
}

void PlanChartView::setTimeRange(double from, double to)
{
    if (QValueAxis *axis = timeAxis(chart()))
        axis->setRange(from, to);
}

double PlanChartView::visibleFrom() const
{
    QValueAxis *axis = timeAxis(chart());
    return axis ? axis->min() : 0.0;
}

double PlanChartView::visibleTo() const
{
    QValueAxis *axis = timeAxis(chart());
    return axis ? axis->max() : 1.0;
}

void PlanChartView::resizeEvent(QResizeEvent *event)
{
    QChartView::resizeEvent(event);
    layoutPlotArea();
}

void PlanChartView::layoutPlotArea()
{
    // A fixed plot area instead of Qt Charts' automatic one: the four charts have y labels of
    // different widths, and their time axes must line up exactly.
    const QRectF r = chart()->rect();
    if (r.width() <= kLeftMargin + kRightMargin + 10 || r.height() <= m_top + m_bottom + 10)
        return;
    const QRectF area(kLeftMargin, m_top, r.width() - kLeftMargin - kRightMargin,
                      r.height() - m_top - m_bottom);
    const bool resized = area.size() != chart()->plotArea().size();
    chart()->setPlotArea(area);
    // A legend of its own (detached) goes above the plot, as wide as it: attached, Qt Charts kept
    // the width of a larger window and cut off the last cylinders when the window shrank.
    if (QLegend *legend = chart()->legend(); !legend->isAttachedToChart())
        legend->setGeometry(QRectF(area.left(), 0, area.width(), m_top));
    chart()->layout()->invalidate();
    if (resized)
        emit plotAreaResized();
}

double PlanChartView::timeAt(double x) const
{
    const QRectF area = chart()->plotArea();
    const double from = visibleFrom(), to = visibleTo();
    return from + (x - area.left()) / std::max(area.width(), 1.0) * (to - from);
}

double PlanChartView::timeAtViewport(const QPointF &pos) const
{
    return timeAt(chart()->mapFromScene(mapToScene(pos.toPoint())).x());
}

bool PlanChartView::nearPlayhead(const QPointF &pos) const
{
    if (!m_playhead)
        return false;
    const QRectF area = chart()->plotArea();
    const QPointF inChart = chart()->mapFromScene(mapToScene(pos.toPoint()));
    return inChart.y() >= area.top() && inChart.y() <= area.bottom() &&
           std::abs(inChart.x() - xAt(*m_playhead)) <= kPlayheadGrab;
}

double PlanChartView::xAt(double t) const
{
    const QRectF area = chart()->plotArea();
    const double from = visibleFrom(), to = visibleTo();
    return area.left() + (t - from) / std::max(to - from, 1e-12) * area.width();
}

void PlanChartView::requestRange(double from, double to)
{
    const double span = std::min(to - from, m_limitTo - m_limitFrom);
    if (from < m_limitFrom) {
        from = m_limitFrom;
        to = from + span;
    }
    if (to > m_limitTo) {
        to = m_limitTo;
        from = to - span;
    }
    emit timeRangeRequested(from, to);
}

void PlanChartView::wheelEvent(QWheelEvent *event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0) {
        event->ignore();
        return;
    }
    // Zoom in time about the point under the cursor; 1.25x per wheel step.
    const double factor = std::pow(1.25, -steps);
    const double anchor = timeAt(event->position().x());
    const double from = visibleFrom(), to = visibleTo();
    const double minSpan = (m_limitTo - m_limitFrom) * 1e-4;
    const double span = std::max((to - from) * factor, minSpan);
    const double share = (anchor - from) / std::max(to - from, 1e-12);
    requestRange(anchor - share * span, anchor - share * span + span);
    event->accept();
}

void PlanChartView::mousePressEvent(QMouseEvent *event)
{
    // Pan: middle button, or Shift with the left button; the left button alone zooms (rubber band).
    if (event->button() == Qt::MiddleButton ||
        (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier))) {
        m_panFrom = event->position().toPoint();
        setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton)
        m_pressAt = event->position();
    // On the playhead, the left button drags it (no rubber band).
    if (event->button() == Qt::LeftButton && nearPlayhead(event->position())) {
        m_draggingPlayhead = true;
        setCursor(Qt::SizeHorCursor);
        event->accept();
        return;
    }
    QChartView::mousePressEvent(event);
}

void PlanChartView::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    if (m_panFrom) {
        const double dt = (pos.x() - m_panFrom->x()) / std::max(chart()->plotArea().width(), 1.0) *
                          (visibleTo() - visibleFrom());
        m_panFrom = pos.toPoint();
        requestRange(visibleFrom() - dt, visibleTo() - dt);
        event->accept();
    } else if (m_draggingPlayhead) {
        emit playheadDragged(std::clamp(timeAtViewport(pos), m_limitFrom, m_limitTo));
        event->accept();
    } else {
        QChartView::mouseMoveEvent(event);
        // The playhead can be taken: say so with the cursor.
        if (!event->buttons() && nearPlayhead(pos))
            setCursor(Qt::SizeHorCursor);
        else if (!event->buttons())
            unsetCursor();
    }
    if (chart()->plotArea().contains(pos))
        emit hovered(timeAt(pos.x()));
    else
        emit left();
}

void PlanChartView::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_panFrom) {
        m_panFrom.reset();
        unsetCursor();
        event->accept();
        return;
    }
    const std::optional<QPointF> pressAt = std::exchange(m_pressAt, std::nullopt);
    const bool isClick = pressAt && event->button() == Qt::LeftButton &&
                         (event->position() - *pressAt).manhattanLength() < 4.0;
    if (std::exchange(m_draggingPlayhead, false) && event->button() == Qt::LeftButton) {
        unsetCursor();
        if (!isClick) { // dropped: a press on the playhead that did not move is a click
            emit playheadDragged(
                std::clamp(timeAtViewport(event->position()), m_limitFrom, m_limitTo));
            event->accept();
            return;
        }
    }
    if (isClick) {
        // A click, not a drag: the rubber band ends where it began (no zoom), and the time under
        // the cursor is picked.
        QMouseEvent still(event->type(), *pressAt, event->globalPosition(), event->button(),
                          event->buttons(), event->modifiers());
        QChartView::mouseReleaseEvent(&still);
        const QPointF scene = mapToScene(pressAt->toPoint());
        const QPointF inChart = chart()->mapFromScene(scene);
        if (chart()->plotArea().contains(inChart)) {
            emit clicked(timeAt(inChart.x()), (visibleTo() - visibleFrom()) /
                                                  std::max(chart()->plotArea().width(), 1.0));
        }
        event->accept();
        return;
    }
    QChartView::mouseReleaseEvent(event);
}

void PlanChartView::mouseDoubleClickEvent(QMouseEvent *event)
{
    emit resetRequested();
    event->accept();
}

void PlanChartView::keyPressEvent(QKeyEvent *event)
{
    const double span = visibleTo() - visibleFrom();
    switch (event->key()) {
    case Qt::Key_Left:
        requestRange(visibleFrom() - 0.1 * span, visibleTo() - 0.1 * span);
        break;
    case Qt::Key_Right:
        requestRange(visibleFrom() + 0.1 * span, visibleTo() + 0.1 * span);
        break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        requestRange(visibleFrom() + 0.1 * span, visibleTo() - 0.1 * span);
        break;
    case Qt::Key_Minus:
        requestRange(visibleFrom() - 0.125 * span, visibleTo() + 0.125 * span);
        break;
    case Qt::Key_Home:
        emit resetRequested();
        break;
    default:
        QChartView::keyPressEvent(event);
        return;
    }
    event->accept();
}

void PlanChartView::leaveEvent(QEvent *event)
{
    emit left();
    QChartView::leaveEvent(event);
}

void PlanChartView::drawForeground(QPainter *painter, const QRectF &rect)
{
    QChartView::drawForeground(painter, rect);
    const QRectF area = chart()->mapRectToScene(chart()->plotArea());
    if (area.width() <= 0)
        return;
    const double offset = area.left() - chart()->plotArea().left();
    painter->save();
    painter->setClipRect(area);
    painter->setRenderHint(QPainter::Antialiasing, false);

    // A session's segments, under everything else: alternating tints, the lead-in lighter, a
    // line where each segment's own motion starts, its name at the top (below the cue names).
    if (!m_bands.empty()) {
        QFont small = font();
        small.setPointSizeF(small.pointSizeF() * 0.8);
        const QFontMetricsF fm(small);
        painter->setFont(small);
        for (std::size_t i = 0; i < m_bands.size(); ++i) {
            const SegmentBand &b = m_bands[i];
            const QColor base = b.failed     ? QColor(200, 40, 40)
                                : i % 2 == 0 ? QColor(60, 120, 200)
                                             : QColor(40, 160, 110);
            const double xLead = xAt(b.leadInStart) + offset, x0 = xAt(b.start) + offset,
                         x1 = xAt(b.end) + offset;
            QColor lead = m_timingMuted ? QColor(150, 150, 150) : base;
            lead.setAlpha(10);
            painter->fillRect(QRectF(QPointF(xLead, area.top()), QPointF(x0, area.bottom())), lead);
            QColor own = m_timingMuted ? QColor(150, 150, 150) : base;
            own.setAlpha(b.failed ? 40 : 26);
            painter->fillRect(QRectF(QPointF(x0, area.top()), QPointF(x1, area.bottom())), own);
            QColor edge = own;
            edge.setAlpha(140);
            painter->setPen(QPen(edge, 1, Qt::SolidLine));
            painter->drawLine(QPointF(x0, area.top()), QPointF(x0, area.bottom()));
            const double room = x1 - std::max(x0, area.left()) - 6;
            if (room > 12) {
                QColor text = m_timingMuted ? QColor(120, 120, 120) : base.darker(160);
                painter->setPen(text);
                painter->drawText(QPointF(std::max(x0, area.left()) + 3,
                                          area.top() + fm.height() + fm.ascent() + 1),
                                  fm.elidedText(b.name, Qt::ElideRight, room));
            }
        }
    }
    // The time span of the selected via points, under everything else.
    if (m_selection) {
        const double x0 = xAt(m_selection->from) + offset, x1 = xAt(m_selection->to) + offset;
        QColor band = palette().color(QPalette::Highlight);
        band.setAlpha(70);
        painter->fillRect(QRectF(QPointF(std::min(x0, x1 - 3), area.top()),
                                 QPointF(std::max(x1, x0 + 3), area.bottom())),
                          band);
    }
    // Holds: shaded and hatched still stretches (a pattern, not a colour alone).
    const QColor holdColour = m_timingMuted ? QColor(150, 150, 150) : QColor(30, 90, 170);
    for (const Span &h : m_holds) {
        const QRectF r(
            QPointF(xAt(h.from) + offset, area.top()),
            QPointF(std::max(xAt(h.to) + offset, xAt(h.from) + offset + 2), area.bottom()));
        QColor fill = holdColour;
        fill.setAlpha(35);
        painter->fillRect(r, fill);
        QColor hatch = holdColour;
        hatch.setAlpha(90);
        painter->fillRect(r, QBrush(hatch, Qt::BDiagPattern));
    }

    for (const Highlight &h : m_highlights) {
        const double x0 = xAt(h.from) + offset, x1 = xAt(h.to) + offset;
        painter->fillRect(
            QRectF(QPointF(x0, area.top()), QPointF(std::max(x1, x0 + 2), area.bottom())),
            h.strong ? chart_style::kViolationStrongColour : chart_style::kViolationWeakColour);
    }

    // Via points: thin grey lines; virtual knots: dashed blue. Markers closer than 6 px to the
    // last one drawn are skipped, so 1000 via points stay cheap and legible.
    auto drawMarkers = [&](const std::vector<double> &times, const QPen &pen) {
        painter->setPen(pen);
        double last = -1e9;
        for (double t : times) {
            const double x = xAt(t) + offset;
            if (x < area.left() - 1 || x > area.right() + 1 || x - last < 6.0)
                continue;
            painter->drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
            last = x;
        }
    };
    drawMarkers(m_viaPoints, QPen(chart_style::kViaPointColour, 1, Qt::SolidLine));
    drawMarkers(m_virtualKnots, QPen(chart_style::kVirtualKnotColour, 1, Qt::DashLine));

    // Cues: a dash-dot line where each fires, its name beside it at the top (skipped where it
    // would run into the last one written).
    if (!m_cues.empty()) {
        const QColor cueColour = m_timingMuted ? QColor(150, 150, 150) : QColor(120, 40, 140);
        QFont small = font();
        small.setPointSizeF(small.pointSizeF() * 0.8);
        painter->setFont(small);
        const QFontMetricsF fm(small);
        double lastLabelEnd = -1e9;
        for (const Cue &cue : m_cues) {
            const double at = xAt(cue.time) + offset;
            if (at < area.left() - 2 || at > area.right() + 2)
                continue;
            // A cue at the very end (the last via point) is drawn just inside the plot, its name
            // to the left of its line where the right would run out of the plot.
            const double x = std::clamp(at, area.left() + 1.0, area.right() - 1.0);
            painter->setPen(QPen(cueColour, 1, Qt::DashDotLine));
            painter->drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
            const double width = fm.horizontalAdvance(cue.name);
            const double start = x + 3 + width <= area.right() ? x + 3 : x - 3 - width;
            if (start > lastLabelEnd) {
                painter->setPen(cueColour);
                painter->drawText(QPointF(start, area.top() + fm.ascent() + 1), cue.name);
                lastLabelEnd = start + width + 6;
            }
        }
    }
    // Pins: a pin head on the time axis, its needle up into the plot.
    {
        const QColor pinColour = m_timingMuted ? QColor(150, 150, 150) : QColor(190, 20, 20);
        painter->setRenderHint(QPainter::Antialiasing, true);
        for (double t : m_pins) {
            const double x = xAt(t) + offset;
            if (x < area.left() - 1 || x > area.right() + 1)
                continue;
            painter->setPen(QPen(pinColour, 1.5));
            painter->drawLine(QPointF(x, area.bottom() - 12), QPointF(x, area.bottom()));
            painter->setBrush(pinColour);
            painter->drawEllipse(QPointF(x, area.bottom() - 13), 3.5, 3.5);
        }
        painter->setBrush(Qt::NoBrush);
        painter->setRenderHint(QPainter::Antialiasing, false);
    }

    if (m_cursor) {
        const double x = xAt(*m_cursor) + offset;
        painter->setPen(QPen(QColor(0, 0, 0, 160), 1, Qt::DotLine));
        painter->drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
    }
    // The playhead over everything: a solid line and a handle at the top to take it by.
    if (m_playhead) {
        const double x = std::round(xAt(*m_playhead) + offset);
        painter->setPen(QPen(chart_style::kPlayheadColour, 2, Qt::SolidLine, Qt::FlatCap));
        painter->drawLine(QPointF(x, area.top()), QPointF(x, area.bottom()));
        painter->setRenderHint(QPainter::Antialiasing, true);
        painter->setPen(Qt::NoPen);
        painter->setBrush(chart_style::kPlayheadColour);
        const QPointF handle[] = {
            {x - 5.0, area.top()}, {x + 5.0, area.top()}, {x, area.top() + 7.0}};
        painter->drawPolygon(handle, 3);
        painter->setBrush(Qt::NoBrush);
        painter->setRenderHint(QPainter::Antialiasing, false);
    }
    painter->restore();
    if (hasFocus()) {
        // Keyboard focus: a frame in the highlight colour around the whole chart.
        painter->save();
        painter->setPen(QPen(palette().color(QPalette::Highlight), 2));
        painter->setBrush(Qt::NoBrush);
        painter->drawRect(mapToScene(viewport()->rect()).boundingRect().adjusted(1, 1, -1, -1));
        painter->restore();
    }
}

void PlanChartView::focusInEvent(QFocusEvent *event)
{
    QChartView::focusInEvent(event);
    viewport()->update();
}

void PlanChartView::focusOutEvent(QFocusEvent *event)
{
    QChartView::focusOutEvent(event);
    viewport()->update();
}

} // namespace bs::widgets
