// One of the stacked charts (the cylinders' four, the pose's two): a QChartView with wheel zoom
// and panning in time, a hover position, a click that names a time, a playhead that can be
// dragged, and the overlays Qt Charts has no series for (via-point markers, the violating
// stretches, the hover line, the playhead, the holds, pins and cues, the time span of the selected
// rows) painted in drawForeground so that 1000 via points cost nothing.
#pragma once

#include "widgets/plan_charts.h"

#include <QChartView>
#include <QString>

#include <optional>
#include <vector>

namespace bs::widgets {

class PlanChartView : public QChartView
{
    Q_OBJECT

public:
    //! Fixed plot-area margins [px], the same in every chart so that their time axes align.
    static constexpr int kLeftMargin = 72;
    static constexpr int kRightMargin = 16;

    struct Highlight
    {
        double from = 0.0, to = 0.0; //!< [s]
        bool strong = false;         //!< the quantity of this chart is the one violated
    };

    struct Span
    {
        double from = 0.0, to = 0.0; //!< [s]
        bool operator==(const Span &) const = default;
    };
    //! A cue: a scene event at the time it fires.
    struct Cue
    {
        double time = 0.0; //!< [s]
        QString name;
    };

    explicit PlanChartView(QChart *chart, QWidget *parent = nullptr);

    void setVerticalMargins(int top, int bottom);
    //! Via-point times and virtual-knot times [s].
    void setMarkers(std::vector<double> viaPoints, std::vector<double> virtualKnots);
    void setHighlights(std::vector<Highlight> highlights);
    void setCursorTime(std::optional<double> t);
    //! The clock's cursor [s] (none: nullopt): a solid line with a handle, which a left press
    //! within kPlayheadGrab pixels drags (playheadDragged) instead of zooming.
    void setPlayhead(std::optional<double> t);
    std::optional<double> playhead() const { return m_playhead; }
    static constexpr int kPlayheadGrab = 5; //!< [px] either side of the playhead
    //! Holds (shaded still stretches), pinned arrivals (marks on the time axis) and cues
    //! (labelled lines); `muted` greys them, as the curves of a plan that is out of date.
    void setTimingMarks(std::vector<Span> holds, std::vector<double> pins, std::vector<Cue> cues,
                        bool muted);
    //! A session's segments: tinted bands (the lead-in lighter) with their names.
    void setSegmentBands(std::vector<SegmentBand> bands);
    const std::vector<SegmentBand> &segmentBands() const { return m_bands; }
    //! The time span of the selected via points, shown as a band (none: nullopt).
    void setSelection(std::optional<Span> span);
    const std::vector<Span> &holds() const { return m_holds; }
    const std::vector<double> &pins() const { return m_pins; }
    const std::vector<Cue> &cues() const { return m_cues; }
    bool timingMuted() const { return m_timingMuted; }
    std::optional<Span> selection() const { return m_selection; }
    //! The x (viewport pixels) of a time, for tests and the clicks they make.
    int viewportX(double t) const;
    //! The time range that can be shown (zoom and pan stay inside it) [s].
    void setTimeLimits(double from, double to);
    //! Sets the visible time range, clamped to the limits.
    void setTimeRange(double from, double to);
    double visibleFrom() const;
    double visibleTo() const;

signals:
    void hovered(double t);
    void left();
    //! The user zoomed or panned to [from, to].
    void timeRangeRequested(double from, double to);
    void resetRequested();
    //! A click (not a drag) at time `t` [s]; `secondsPerPixel` for a tolerance around it.
    void clicked(double t, double secondsPerPixel);
    //! The plot area got a new size (the chart's curves and value ticks follow it).
    void plotAreaResized();
    //! The playhead is being dragged to `t` [s] (within the time limits); sent on every move and
    //! at the release.
    void playheadDragged(double t);

protected:
    void resizeEvent(QResizeEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void focusInEvent(QFocusEvent *event) override;
    void focusOutEvent(QFocusEvent *event) override;
    void drawForeground(QPainter *painter, const QRectF &rect) override;

private:
    void layoutPlotArea();
    double timeAt(double x) const;
    //! The time under a viewport position (chart coordinates may differ from the viewport's).
    double timeAtViewport(const QPointF &pos) const;
    bool nearPlayhead(const QPointF &pos) const;
    double xAt(double t) const;
    void requestRange(double from, double to);

    int m_top = 8, m_bottom = 24;
    std::vector<double> m_viaPoints, m_virtualKnots;
    std::vector<Highlight> m_highlights;
    std::optional<double> m_cursor;
    std::optional<double> m_playhead;
    bool m_draggingPlayhead = false;
    double m_limitFrom = 0.0, m_limitTo = 1.0;
    std::optional<QPoint> m_panFrom;
    std::optional<QPointF> m_pressAt; //!< a left press that may turn out to be a click
    std::vector<Span> m_holds;
    std::vector<double> m_pins;
    std::vector<Cue> m_cues;
    bool m_timingMuted = false;
    std::optional<Span> m_selection;
    std::vector<SegmentBand> m_bands;
};

} // namespace bs::widgets
