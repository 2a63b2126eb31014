#include "widgets/plan_charts.h"

#include "plan_chart_view.h"
#include "widgets/chart_style.h"

#include "model/messages.h"
#include "model/via_point_model.h"

#include <QChart>
#include <QEvent>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QStackedWidget>
#include <QTabBar>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bs::widgets {

namespace {

using chart_style::kCylinderColours;
using chart_style::kLimitColour;
using chart_style::kPoseColours;

constexpr double kDegree = std::numbers::pi / 180.0; //!< [rad]
//! m_charts holds the cylinder charts (by Kind), then the pose charts (kFirstPose + PoseKind).
constexpr int kFirstPose = int(PlanCharts::KindCount);
constexpr int kChartCount = kFirstPose + int(PlanCharts::PoseKindCount);

//! The colour of curve `j` of chart `chart` (a Kind, or kFirstPose + a PoseKind).
QColor curveColour(int chart, int j)
{
    return chart < PlanCharts::KindCount ? kCylinderColours[std::size_t(j)]
                                         : kPoseColours[std::size_t(j)];
}

//! Pose value `c` for the charts: x, y, z [mm], roll, pitch, yaw [deg].
double poseValue(const planner::Pose &p, int c)
{
    switch (c) {
    case 0:
        return p.x;
    case 1:
        return p.y;
    case 2:
        return p.z;
    case 3:
        return p.roll / kDegree;
    case 4:
        return p.pitch / kDegree;
    default:
        return p.yaw / kDegree;
    }
}

//! Value of one quantity of a sample.
const planner::CylinderValues &quantity(const planner::JointSpline::Sample &s, int kind)
{
    switch (kind) {
    case PlanCharts::Position:
        return s.position;
    case PlanCharts::Velocity:
        return s.velocity;
    case PlanCharts::Acceleration:
        return s.acceleration;
    default:
        return s.jerk;
    }
}

//! A value of the hover read-out, in the user's locale.
QString formatReadout(const QLocale &locale, double v)
{
    return locale.toString(v, 'f', std::abs(v) >= 100 ? 1 : 2);
}

//! Pose value `c` of the read-out: mm to 0.01, degrees to 0.001 (never "-0.00").
QString formatPoseReadout(const QLocale &locale, const planner::Pose &pose, int c)
{
    const int decimals = c < 3 ? 2 : 3;
    const double v = poseValue(pose, c);
    const double scale = std::pow(10.0, decimals);
    return locale.toString(std::round(v * scale) == 0.0 ? 0.0 : v, 'f', decimals);
}

//! Pixel columns to sample a plot `width` px wide with (a guess while it has no size yet).
int pixelColumns(double width)
{
    return std::clamp(width > 10 ? static_cast<int>(width) : 800, 400, 4000);
}

} // namespace

struct PlanCharts::ChartParts
{
    QChart *chart = nullptr;
    PlanChartView *view = nullptr;
    QValueAxis *time = nullptr;
    QValueAxis *value = nullptr;
    QList<QLineSeries *> curves; //!< six cylinders, or three pose values
    QList<QLineSeries *> baseline;
    QList<QLineSeries *> limits; //!< +limit and -limit, one pair per distinct limit
    QString title;
    QString shortTitle; //!< for the value axis of a chart too short for the title
    QString unit;
    double low = -1.0, high = 1.0; //!< the values to show (curves and limits, padded)
};

PlanCharts::PlanCharts(QWidget *parent)
    : QWidget(parent)
{
    m_resampleTimer = new QTimer(this);
    m_resampleTimer->setSingleShot(true);
    m_resampleTimer->setInterval(15);
    connect(m_resampleTimer, &QTimer::timeout, this, &PlanCharts::resample);
    m_outOfDate = new QLabel(this);
    m_outOfDate->setObjectName(QStringLiteral("outOfDate"));
    m_outOfDate->setWordWrap(true);
    m_outOfDate->setStyleSheet(QStringLiteral("QLabel { background: #ececec; color: #404040; "
                                              "padding: 3px 6px; }"));
    m_outOfDate->setVisible(false);
    buildCharts();
    static_cast<QVBoxLayout *>(layout())->insertWidget(0, m_outOfDate);
}

PlanCharts::~PlanCharts() = default;

void PlanCharts::buildCharts()
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    m_tabs = new QTabBar(this);
    m_tabs->setObjectName(QStringLiteral("chartPages"));
    m_tabs->setDocumentMode(true);
    m_tabs->setExpanding(false);
    m_tabs->addTab(tr("Cylinders"));
    m_tabs->addTab(tr("Platform pose"));
    // The page tabs share their row with the corner widget (the window's transport bar).
    m_tabRow = new QHBoxLayout;
    m_tabRow->setContentsMargins(0, 0, 0, 0);
    m_tabRow->addWidget(m_tabs, 0, Qt::AlignBottom);
    m_tabRow->addStretch(1);
    layout->addLayout(m_tabRow);
    m_pages = new QStackedWidget(this);
    layout->addWidget(m_pages, 1);
    auto *cylinderPage = new QWidget(m_pages);
    auto *cylinderLayout = new QVBoxLayout(cylinderPage);
    auto *posePage = new QWidget(m_pages);
    auto *poseLayout = new QVBoxLayout(posePage);
    for (QVBoxLayout *page : {cylinderLayout, poseLayout}) {
        page->setContentsMargins(0, 0, 0, 0);
        page->setSpacing(0);
    }
    m_pages->addWidget(cylinderPage);
    m_pages->addWidget(posePage);
    m_noPose =
        new QLabel(tr("No pose yet: the platform's pose follows the plan shortly."), posePage);
    m_noPose->setObjectName(QStringLiteral("noPose"));
    m_noPose->setStyleSheet(m_outOfDate->styleSheet());
    m_noPose->setVisible(false);
    poseLayout->addWidget(m_noPose);
    connect(m_tabs, &QTabBar::currentChanged, this, [this](int index) {
        m_pages->setCurrentIndex(index);
        onLeave();
    });

    const char *titles[kChartCount] = {QT_TR_NOOP("Position"),     QT_TR_NOOP("Velocity"),
                                       QT_TR_NOOP("Acceleration"), QT_TR_NOOP("Jerk"),
                                       QT_TR_NOOP("Position"),     QT_TR_NOOP("Orientation")};
    const QString units[kChartCount] = {tr("mm"),         tr("mm/s"), tr("mm/s\u00b2"),
                                        tr("mm/s\u00b3"), tr("mm"),   tr("deg")};
    const QString shortTitles[kChartCount] = {tr("Pos."), tr("Vel."), tr("Accel."),
                                              tr("Jerk"), tr("Pos."), tr("Orient.")};
    for (int k = 0; k < kChartCount; ++k) {
        const bool pose = k >= KindCount;
        const bool top = k == Position || k == kFirstPose + PoseTranslation;
        const bool bottom = k == Jerk || k == kFirstPose + PoseRotation;
        auto parts = std::make_unique<ChartParts>();
        parts->title = tr(titles[k]);
        parts->shortTitle = shortTitles[k];
        parts->unit = units[k];
        auto *chart = new QChart;
        parts->chart = chart;
        chart->setBackgroundRoundness(0);
        chart->setMargins(QMargins(0, 0, 0, 0));
        chart->layout()->setContentsMargins(0, 0, 0, 0);
        QFont small = font();
        small.setPointSizeF(small.pointSizeF() * 0.85);

        parts->time = new QValueAxis;
        parts->time->setLabelFormat(QStringLiteral("%g"));
        parts->time->setTickCount(9);
        parts->time->setLabelsFont(small);
        if (bottom) {
            parts->time->setTitleText(tr("Time [s]"));
            parts->time->setTitleFont(small);
        }
        parts->value = new QValueAxis;
        parts->value->setLabelFormat(QStringLiteral("%g"));
        parts->value->setTitleFont(small);
        parts->value->setLabelsFont(small);
        chart->addAxis(parts->time, Qt::AlignBottom);
        chart->addAxis(parts->value, Qt::AlignLeft);

        for (int j = 0; !pose && j < planner::kCylinders; ++j) {
            auto *baseline = new QLineSeries;
            QColor light = kCylinderColours[j];
            light.setAlpha(150);
            baseline->setPen(QPen(light, 1.2, Qt::DashLine));
            baseline->setName(tr("L%1 equal").arg(j + 1));
            baseline->setVisible(false);
            chart->addSeries(baseline);
            baseline->attachAxis(parts->time);
            baseline->attachAxis(parts->value);
            parts->baseline << baseline;
        }
        const int curves = pose ? int(kPoseColours.size()) : planner::kCylinders;
        for (int j = 0; j < curves; ++j) {
            auto *series = new QLineSeries;
            series->setPen(QPen(curveColour(k, j), 1.6));
            // The pose values by the via-point table's names for them.
            series->setName(
                pose ? ViaPointModel::columnName(ViaPointSpace::Workspace, 3 * (k - KindCount) + j)
                     : tr("L%1").arg(j + 1));
            chart->addSeries(series);
            series->attachAxis(parts->time);
            series->attachAxis(parts->value);
            parts->curves << series;
        }

        QLegend *legend = chart->legend();
        if (top || pose) {
            legend->setAlignment(Qt::AlignTop);
            legend->setFont(small);
            legend->detachFromChart(); // placed above the plot by PlanChartView::layoutPlotArea
        } else {
            legend->hide();
        }
        if (k == Position) {
            const auto markers = legend->markers();
            for (QLegendMarker *marker : markers) {
                const int j = static_cast<int>(
                    parts->curves.indexOf(qobject_cast<QLineSeries *>(marker->series())));
                if (j < 0) {
                    marker->setVisible(false);
                    continue;
                }
                connect(marker, &QLegendMarker::clicked, this,
                        [this, j] { setCylinderVisible(j, !m_cylinderVisible[j]); });
            }
        }

        parts->view = new PlanChartView(chart, pose ? posePage : cylinderPage);
        parts->view->setVerticalMargins(top || pose ? 30 : 8, bottom ? 40 : 22);
        parts->view->setToolTip(tr("Drag to zoom in time, wheel to zoom, Shift+drag or the "
                                   "middle button to pan, double-click to show everything"));
        (pose ? poseLayout : cylinderLayout)->addWidget(parts->view, 1);

        connect(parts->time, &QValueAxis::rangeChanged, this, [this](qreal from, qreal to) {
            if (!m_syncing)
                applyRange(from, to);
        });
        connect(parts->view, &PlanChartView::timeRangeRequested, this, &PlanCharts::applyRange);
        connect(parts->view, &PlanChartView::resetRequested, this, &PlanCharts::resetZoom);
        connect(parts->view, &PlanChartView::hovered, this, [this, k](double t) { onHover(k, t); });
        connect(parts->view, &PlanChartView::left, this, &PlanCharts::onLeave);
        connect(parts->view, &PlanChartView::clicked, this, &PlanCharts::onClicked);
        connect(parts->view, &PlanChartView::playheadDragged, this, &PlanCharts::timeRequested);
        connect(parts->view, &PlanChartView::plotAreaResized, this, &PlanCharts::scheduleResample);
        m_charts.push_back(std::move(parts));
    }
    m_readout = new QLabel(this);
    m_readout->setTextFormat(Qt::RichText);
    m_readout->setContentsMargins(PlanChartView::kLeftMargin, 2, 4, 2);
    m_readout->setMinimumHeight(m_readout->fontMetrics().height() + 6);
    layout->addWidget(m_readout);
    clear();
}

QChart *PlanCharts::chart(Kind kind) const
{
    return m_charts[kind]->chart;
}

PlanChartView *PlanCharts::chartView(Kind kind) const
{
    return m_charts[kind]->view;
}

QList<QLineSeries *> PlanCharts::cylinderSeries(Kind kind) const
{
    return m_charts[kind]->curves;
}

QList<QLineSeries *> PlanCharts::baselineSeries(Kind kind) const
{
    return m_charts[kind]->baseline;
}

QChart *PlanCharts::poseChart(PoseKind kind) const
{
    return m_charts[kFirstPose + kind]->chart;
}

PlanChartView *PlanCharts::poseChartView(PoseKind kind) const
{
    return m_charts[kFirstPose + kind]->view;
}

QList<QLineSeries *> PlanCharts::poseSeries(PoseKind kind) const
{
    return m_charts[kFirstPose + kind]->curves;
}

void PlanCharts::setCornerWidget(QWidget *widget)
{
    m_tabRow->addWidget(widget, 3);
}

void PlanCharts::setPage(Page page)
{
    m_tabs->setCurrentIndex(page);
}

PlanCharts::Page PlanCharts::page() const
{
    return m_tabs->currentIndex() == PosePage ? PosePage : CylinderPage;
}

void PlanCharts::setPoseTrack(std::shared_ptr<const planner::PoseTrack> track,
                              const planner::Geometry &geometry)
{
    m_poseTrack = std::move(track);
    m_geometry = geometry;
    resamplePoses();
    fitValueAxes();
}

void PlanCharts::setPlayhead(std::optional<double> seconds)
{
    m_playhead = seconds;
    for (auto &parts : m_charts)
        parts->view->setPlayhead(seconds);
}

std::optional<planner::Pose> PlanCharts::playheadPose() const
{
    if (!m_playhead || !m_poseTrack || !m_spline)
        return std::nullopt;
    return planner::poseAt(*m_poseTrack, m_geometry, *m_spline, *m_playhead);
}

std::pair<double, double> PlanCharts::visibleRange() const
{
    return {m_charts[0]->time->min(), m_charts[0]->time->max()};
}

QString PlanCharts::readout() const
{
    return m_readout->text();
}

void PlanCharts::clear()
{
    m_spline.reset();
    m_result.reset();
    m_input.reset();
    m_poseTrack.reset();
    for (auto &parts : m_charts) {
        for (QLineSeries *s : std::as_const(parts->curves))
            s->clear();
        for (QLineSeries *s : std::as_const(parts->baseline))
            s->clear();
        for (QLineSeries *s : std::as_const(parts->limits)) {
            parts->chart->removeSeries(s);
            delete s;
        }
        parts->limits.clear();
        parts->view->setMarkers({}, {});
        parts->view->setHighlights({});
        parts->view->setTimingMarks({}, {}, {}, false);
        parts->view->setSelection(std::nullopt);
        parts->view->setSegmentBands({});
        parts->view->setTimeLimits(0, 1);
    }
    m_bands.clear();
    applyRange(0, 1);
    for (auto &parts : m_charts) {
        parts->low = -1.0;
        parts->high = 1.0;
    }
    resamplePoses();
    fitValueAxes();
    m_readout->setText(tr("No plan yet: press F5 to plan."));
    setOutOfDate({});
}

void PlanCharts::showPlanningStarted()
{
    if (!m_spline)
        m_readout->setText(tr("Planning: the curves appear with the solver's first step."));
}

void PlanCharts::setPlan(std::shared_ptr<const planner::PlanResult> result,
                         std::shared_ptr<const planner::PlanInput> input)
{
    const bool sameSpan =
        m_spline && result && std::abs(m_spline->totalTime() - result->spline.totalTime()) < 1e-9;
    if (result != m_result)
        m_poseTrack.reset(); // the track of another plan
    m_result = std::move(result);
    m_input = std::move(input);
    m_limits = m_input ? m_input->limits : planner::Limits{};
    m_spline = m_result && !m_result->spline.empty()
                   ? std::shared_ptr<const planner::JointSpline>(m_result, &m_result->spline)
                   : nullptr;
    if (!m_spline) {
        // In the user's language (the planner's own message is English, for logs).
        const QString message = m_result ? describePlanFailure(*m_result) : QString();
        clear();
        if (!message.isEmpty())
            m_readout->setText(message.toHtmlEscaped());
        return;
    }
    for (auto &parts : m_charts)
        parts->view->setTimeLimits(0, m_spline->totalTime());
    updateLimits();
    updateMarkers();
    // Keep the user's zoom when the new plan has the same length (an edit, a replan).
    if (!sameSpan)
        resetZoom();
    setOutOfDate({});
    resample();
    m_readout->setText(QString());
}

void PlanCharts::showIterate(std::shared_ptr<const planner::JointSpline> spline,
                             const planner::Limits &limits)
{
    if (!spline || spline->empty())
        return;
    const bool sameSpan = m_spline && std::abs(m_spline->totalTime() - spline->totalTime()) < 1e-6;
    m_result.reset();
    m_poseTrack.reset();
    m_spline = std::move(spline);
    m_limits = limits;
    for (auto &parts : m_charts) {
        parts->view->setTimeLimits(0, m_spline->totalTime());
        parts->view->setHighlights({});
    }
    updateLimits();
    updateMarkers();
    setOutOfDate({});
    m_readout->setText(tr("Planning: the curves show the solver's current step."));
    if (!sameSpan)
        resetZoom();
    else
        scheduleResample();
}

void PlanCharts::setOutOfDate(const QString &reason)
{
    m_outOfDate->setText(reason);
    m_outOfDate->setVisible(!reason.isEmpty());
    for (int k = 0; k < int(m_charts.size()); ++k) {
        for (int j = 0; j < int(m_charts[k]->curves.size()); ++j) {
            QColor colour = curveColour(k, j);
            if (!reason.isEmpty()) // greyed: the hue kept faintly, so the curves stay apart
                colour = QColor::fromHslF(colour.hslHueF(), 0.15f, 0.7f);
            m_charts[k]->curves[j]->setPen(QPen(colour, 1.6));
        }
    }
    updateTimingMarks(); // greyed with the curves: not shown as the document's timing
}

QString PlanCharts::outOfDateReason() const
{
    return m_outOfDate->text();
}

void PlanCharts::setLimits(const planner::Limits &limits)
{
    m_limits = limits;
    updateLimits();
    resample();
}

void PlanCharts::setCues(std::vector<SceneCue> cues)
{
    m_cues = std::move(cues);
    updateTimingMarks();
}

void PlanCharts::setSegmentBands(std::vector<SegmentBand> bands)
{
    m_bands = std::move(bands);
    for (auto &parts : m_charts)
        parts->view->setSegmentBands(m_bands);
    updateTimingMarks(); // a generator's samples are not marked as pins
}

void PlanCharts::setSelectedViaPoints(const QList<int> &rows)
{
    m_selectedRows = rows;
    updateTimingMarks();
}

void PlanCharts::updateTimingMarks()
{
    std::vector<PlanChartView::Span> holds;
    std::vector<double> pins;
    std::vector<PlanChartView::Cue> cues;
    std::optional<PlanChartView::Span> selection;
    if (m_spline) {
        const std::vector<double> arrivals = m_spline->arrivalTimes();
        const std::vector<planner::Hold> stills = m_spline->holds();
        for (const planner::Hold &h : stills)
            holds.push_back({h.start, h.end});
        // The pins the plan on display was made with (not the document's, which may be newer).
        if (m_result && m_input)
            for (const planner::ViaPointTiming &t : m_input->timing)
                if (t.pinned() &&
                    std::none_of(m_bands.begin(), m_bands.end(), [&](const SegmentBand &b) {
                        return b.sampled && t.arrival >= b.start - 1e-9 &&
                               t.arrival <= b.end + 1e-9;
                    }))
                    pins.push_back(t.arrival);
        for (const SceneCue &cue : m_cues) {
            if (cue.time)
                cues.push_back({*cue.time, cue.name});
            else if (cue.viaPoint >= 1 && cue.viaPoint <= static_cast<int>(arrivals.size()))
                cues.push_back({arrivals[cue.viaPoint - 1], cue.name});
        }
        std::sort(cues.begin(), cues.end(),
                  [](const auto &a, const auto &b) { return a.time < b.time; });
        const int n = static_cast<int>(arrivals.size());
        if (!m_selectedRows.isEmpty() && m_selectedRows.constFirst() >= 0 &&
            m_selectedRows.constLast() < n) {
            const int last = m_selectedRows.constLast();
            double to = arrivals[last];
            for (const planner::Hold &h : stills)
                if (h.viaPoint == last)
                    to = h.end;
            selection = PlanChartView::Span{arrivals[m_selectedRows.constFirst()], to};
        }
    }
    const bool muted = !m_outOfDate->text().isEmpty();
    for (auto &parts : m_charts) {
        parts->view->setTimingMarks(holds, pins, cues, muted);
        parts->view->setSelection(selection);
    }
}

void PlanCharts::onClicked(double t, double secondsPerPixel)
{
    if (!m_spline)
        return;
    emit timeRequested(std::clamp(t, 0.0, m_spline->totalTime()));
    const std::vector<double> arrivals = m_spline->arrivalTimes();
    if (arrivals.empty())
        return;
    const int n = static_cast<int>(arrivals.size());
    // The via point under the cursor: its marker within a few pixels, or its hold.
    const double tolerance = 5.0 * secondsPerPixel;
    int nearest = 0;
    for (int i = 1; i < n; ++i)
        if (std::abs(arrivals[i] - t) < std::abs(arrivals[nearest] - t))
            nearest = i;
    if (std::abs(arrivals[nearest] - t) <= tolerance) {
        emit viaPointsPicked(nearest, nearest);
        return;
    }
    for (const planner::Hold &h : m_spline->holds()) {
        if (t >= h.start && t <= h.end) {
            emit viaPointsPicked(h.viaPoint, h.viaPoint);
            return;
        }
    }
    // Else the interval under it: the via points before and after.
    const int before = static_cast<int>(std::upper_bound(arrivals.begin(), arrivals.end(), t) -
                                        arrivals.begin() - 1);
    const int first = std::clamp(before, 0, n - 1);
    emit viaPointsPicked(first, std::min(first + 1, n - 1));
}

void PlanCharts::updateMarkers()
{
    std::vector<double> real, virtuals;
    if (m_spline) {
        const auto &knots = m_spline->knots();
        for (std::size_t i = 0; i < knots.size(); ++i)
            (m_spline->isVirtualKnot(i) ? virtuals : real).push_back(knots[i]);
    }
    std::vector<std::vector<PlanChartView::Highlight>> highlights(KindCount);
    if (m_result && m_result->status == planner::PlanStatus::Infeasible && m_spline) {
        const auto &knots = m_spline->knots();
        for (const planner::Violation &v : m_result->violations) {
            const std::size_t piece = m_spline->pieceAt(v.time);
            const double from = knots[piece], to = knots[std::min(piece + 1, knots.size() - 1)];
            const int strong = v.quantity == planner::Quantity::Position       ? Position
                               : v.quantity == planner::Quantity::Acceleration ? Acceleration
                                                                               : Velocity;
            // One band per piece, however many limits it breaks; strong where any is this chart's.
            for (int k = 0; k < KindCount; ++k) {
                auto &list = highlights[k];
                auto same = std::find_if(list.begin(), list.end(), [&](const auto &h) {
                    return h.from == from && h.to == to;
                });
                if (same == list.end())
                    list.push_back({from, to, k == strong});
                else
                    same->strong = same->strong || k == strong;
            }
        }
    }
    // The pose charts show where a limit is broken too, as another quantity's (weak).
    std::vector<PlanChartView::Highlight> weak = highlights[Position];
    for (PlanChartView::Highlight &h : weak)
        h.strong = false;
    for (int k = 0; k < int(m_charts.size()); ++k) {
        m_charts[k]->view->setMarkers(real, virtuals);
        m_charts[k]->view->setHighlights(k < KindCount ? highlights[k] : weak);
    }
    updateTimingMarks();
}

void PlanCharts::updateLimits()
{
    const double end = m_spline ? m_spline->totalTime() : 1.0;
    for (int k : {Velocity, Acceleration}) {
        ChartParts &parts = *m_charts[k];
        const planner::CylinderValues &limit =
            k == Velocity ? m_limits.velocity : m_limits.acceleration;
        const bool uniform =
            std::all_of(limit.begin(), limit.end(), [&](double v) { return v == limit[0]; });
        const int pairs = uniform ? 1 : planner::kCylinders;
        while (parts.limits.size() > 2 * pairs) {
            QLineSeries *s = parts.limits.takeLast();
            parts.chart->removeSeries(s);
            delete s;
        }
        while (parts.limits.size() < 2 * pairs) {
            auto *s = new QLineSeries;
            parts.chart->addSeries(s);
            s->attachAxis(parts.time);
            s->attachAxis(parts.value);
            parts.chart->legend()->markers(s).constFirst()->setVisible(false);
            parts.limits << s;
        }
        for (int p = 0; p < pairs; ++p) {
            const QColor colour = uniform ? kLimitColour : kCylinderColours[p];
            for (int sign = 0; sign < 2; ++sign) {
                QLineSeries *s = parts.limits[2 * p + sign];
                s->setPen(QPen(colour, 1.2, Qt::DashLine));
                s->setName(k == Velocity ? tr("Velocity limit") : tr("Acceleration limit"));
                const double y = (sign == 0 ? 1 : -1) * limit[p];
                s->replace(QList<QPointF>{{0.0, y}, {end, y}});
            }
        }
    }
}

void PlanCharts::setBaselineVisible(bool visible)
{
    m_baselineVisible = visible;
    for (auto &parts : m_charts)
        for (int j = 0; j < int(parts->baseline.size()); ++j)
            parts->baseline[j]->setVisible(visible && m_cylinderVisible[j]);
    hideBaselineMarkers();
    resample();
}

void PlanCharts::setCylinderVisible(int cylinder, bool visible)
{
    m_cylinderVisible[cylinder] = visible;
    for (int k = 0; k < KindCount; ++k) {
        m_charts[k]->curves[cylinder]->setVisible(visible);
        m_charts[k]->baseline[cylinder]->setVisible(visible && m_baselineVisible);
    }
    hideBaselineMarkers();
    // A hidden series hides its legend entry too; keep it, faded, so that it can be clicked back.
    QLineSeries *series = m_charts[Position]->curves[cylinder];
    const auto markers = m_charts[Position]->chart->legend()->markers(series);
    for (QLegendMarker *marker : markers) {
        marker->setVisible(true);
        const float alpha = visible ? 1.0f : 0.35f;
        QColor label = palette().color(QPalette::WindowText);
        label.setAlphaF(alpha);
        marker->setLabelBrush(label);
        QColor c = kCylinderColours[cylinder];
        c.setAlphaF(alpha);
        marker->setBrush(c);
        marker->setPen(QPen(c));
    }
    resample();
}

void PlanCharts::hideBaselineMarkers()
{
    // Showing a series shows its legend entry; the dashed baseline needs none of its own.
    QLegend *legend = m_charts[Position]->chart->legend();
    for (QLineSeries *s : std::as_const(m_charts[Position]->baseline))
        for (QLegendMarker *marker : legend->markers(s))
            marker->setVisible(false);
}

void PlanCharts::resetZoom()
{
    applyRange(0, m_spline ? m_spline->totalTime() : 1.0);
}

void PlanCharts::applyRange(double from, double to)
{
    if (!(to > from))
        return;
    const double end = m_spline ? m_spline->totalTime() : 1.0;
    const double span = std::min(to - from, end);
    from = std::clamp(from, 0.0, end - span);
    to = from + span;
    const double step = chart_style::tickStep(to - from, chart_style::kTimeTicks);
    const int decimals = chart_style::tickDecimals(step);
    m_syncing = true;
    for (auto &parts : m_charts) {
        QValueAxis *axis = parts->time;
        axis->setTickType(QValueAxis::TicksDynamic);
        axis->setTickAnchor(0.0);
        axis->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
        // Never a wide range with a fine interval, not even for a moment: Qt Charts would
        // create an item for every one of those ticks.
        if (step > axis->tickInterval()) {
            axis->setTickInterval(step);
            axis->setRange(from, to);
        } else {
            axis->setRange(from, to);
            axis->setTickInterval(step);
        }
    }
    m_syncing = false;
    scheduleResample();
    if (m_announcedRange != std::pair{from, to}) {
        m_announcedRange = {from, to};
        emit visibleRangeChanged(from, to);
    }
}

void PlanCharts::scheduleResample()
{
    if (!m_resampleTimer->isActive())
        m_resampleTimer->start();
}

void PlanCharts::resample()
{
    m_resampleTimer->stop();
    resamplePoses();
    if (!m_spline || m_spline->empty()) {
        fitValueAxes();
        return;
    }
    const double from = m_charts[0]->time->min();
    const double to = m_charts[0]->time->max();
    // Both pages have the same width; the one not shown yet may not know it.
    const int buckets = pixelColumns(std::max(m_charts[0]->chart->plotArea().width(),
                                              m_charts[kFirstPose]->chart->plotArea().width()));
    constexpr int kSub = 4; // samples per pixel column; its minimum and maximum are drawn

    std::array<double, KindCount> low, high;
    low.fill(std::numeric_limits<double>::infinity());
    high.fill(-std::numeric_limits<double>::infinity());

    auto sampleInto = [&](const planner::JointSpline &spline, bool isBaseline) {
        std::array<std::array<QList<QPointF>, planner::kCylinders>, KindCount> points;
        for (auto &perKind : points)
            for (auto &list : perKind)
                list.reserve(2 * buckets + 4);
        struct Extreme
        {
            double min, tMin, max, tMax;
        };
        std::array<std::array<Extreme, planner::kCylinders>, KindCount> ex;
        // The exact ends first and last, the extremes of every pixel column in between.
        auto appendSample = [&](double t) {
            const auto sample = spline.evaluate(t);
            for (int k = 0; k < KindCount; ++k)
                for (int j = 0; j < planner::kCylinders; ++j)
                    points[k][j].append({t, quantity(sample, k)[j]});
        };
        appendSample(from);
        for (int b = 0; b < buckets; ++b) {
            const double t0 = from + (to - from) * b / buckets;
            const double t1 = from + (to - from) * (b + 1) / buckets;
            for (auto &perKind : ex)
                for (Extreme &e : perKind)
                    e = {std::numeric_limits<double>::infinity(), 0,
                         -std::numeric_limits<double>::infinity(), 0};
            const int last = b == buckets - 1 ? kSub : kSub - 1;
            for (int s = 0; s <= last; ++s) {
                const double t = t0 + (t1 - t0) * s / kSub;
                const auto sample = spline.evaluate(t);
                for (int k = 0; k < KindCount; ++k) {
                    const auto &values = quantity(sample, k);
                    for (int j = 0; j < planner::kCylinders; ++j) {
                        Extreme &e = ex[k][j];
                        if (values[j] < e.min)
                            e.min = values[j], e.tMin = t;
                        if (values[j] > e.max)
                            e.max = values[j], e.tMax = t;
                    }
                }
            }
            for (int k = 0; k < KindCount; ++k) {
                for (int j = 0; j < planner::kCylinders; ++j) {
                    const Extreme &e = ex[k][j];
                    QList<QPointF> &list = points[k][j];
                    if (e.tMin == e.tMax) {
                        list.append({e.tMin, e.min});
                    } else if (e.tMin < e.tMax) {
                        list.append({e.tMin, e.min});
                        list.append({e.tMax, e.max});
                    } else {
                        list.append({e.tMax, e.max});
                        list.append({e.tMin, e.min});
                    }
                    if (m_cylinderVisible[j]) {
                        low[k] = std::min(low[k], e.min);
                        high[k] = std::max(high[k], e.max);
                    }
                }
            }
        }
        appendSample(to);
        for (int k = 0; k < KindCount; ++k) {
            auto &series = isBaseline ? m_charts[k]->baseline : m_charts[k]->curves;
            for (int j = 0; j < planner::kCylinders; ++j)
                series[j]->replace(points[k][j]);
        }
    };

    sampleInto(*m_spline, false);
    const bool showBaseline = m_baselineVisible && m_result && !m_result->baseline.empty();
    if (showBaseline)
        sampleInto(m_result->baseline, true);
    else
        for (auto &parts : m_charts)
            for (QLineSeries *s : std::as_const(parts->baseline))
                s->clear();

    // The value axes fit the visible curves; velocity and acceleration also show their limits,
    // so that the headroom is always in view.
    for (int k = 0; k < KindCount; ++k) {
        double lo = low[k], hi = high[k];
        if (!std::isfinite(lo) || !std::isfinite(hi)) {
            lo = -1;
            hi = 1;
        }
        if (k == Velocity || k == Acceleration) {
            const auto &limit = k == Velocity ? m_limits.velocity : m_limits.acceleration;
            const double l = *std::max_element(limit.begin(), limit.end());
            lo = std::min(lo, -l);
            hi = std::max(hi, l);
        }
        const double pad = std::max((hi - lo) * 0.06, 1e-6);
        m_charts[k]->low = lo - pad;
        m_charts[k]->high = hi + pad;
    }
    fitValueAxes();
}

void PlanCharts::resamplePoses()
{
    constexpr int kValues = 3 * PoseKindCount; // x, y, z, roll, pitch, yaw
    const bool shown = m_spline && m_poseTrack && !m_poseTrack->empty();
    m_noPose->setVisible(m_spline && !shown);
    std::array<QList<QPointF>, kValues> points;
    std::array<double, PoseKindCount> low, high;
    low.fill(std::numeric_limits<double>::infinity());
    high.fill(-std::numeric_limits<double>::infinity());
    if (shown) {
        const planner::PoseTrack &track = *m_poseTrack;
        const std::vector<double> &times = track.times;
        const double from = m_charts[0]->time->min();
        const double to = m_charts[0]->time->max();
        const int columns = pixelColumns(std::max(m_charts[0]->chart->plotArea().width(),
                                                  m_charts[kFirstPose]->chart->plotArea().width()));
        auto add = [&](int c, double t, double v) {
            points[c].append({t, v});
            low[c / 3] = std::min(low[c / 3], v);
            high[c / 3] = std::max(high[c / 3], v);
        };
        // The ends of the visible range: linear between the track's samples around them.
        auto addInterpolated = [&](double t) {
            const auto after =
                std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());
            const std::size_t i = std::clamp<std::size_t>(after, 1, times.size() - 1);
            const double h = times.size() > 1 ? times[i] - times[i - 1] : 0.0;
            const double w = h > 0 ? std::clamp((t - times[i - 1]) / h, 0.0, 1.0) : 0.0;
            const planner::Pose &a = track.poses[i - 1], &b = track.poses[times.size() > 1 ? i : 0];
            for (int c = 0; c < kValues; ++c)
                add(c, t, (1 - w) * poseValue(a, c) + w * poseValue(b, c));
        };
        struct Extreme
        {
            double min, tMin, max, tMax;
        };
        std::array<Extreme, kValues> ex;
        int column = -1;
        auto flush = [&] {
            if (column < 0)
                return;
            for (int c = 0; c < kValues; ++c) {
                const Extreme &e = ex[c];
                if (e.tMin == e.tMax) {
                    add(c, e.tMin, e.min);
                } else if (e.tMin < e.tMax) {
                    add(c, e.tMin, e.min);
                    add(c, e.tMax, e.max);
                } else {
                    add(c, e.tMax, e.max);
                    add(c, e.tMin, e.min);
                }
            }
        };
        addInterpolated(from);
        // One pass over the samples in view from the first after `from` (a binary search): the
        // extremes of every pixel column, in time order.
        for (auto k =
                 std::size_t(std::upper_bound(times.begin(), times.end(), from) - times.begin());
             k < times.size() && times[k] < to; ++k) {
            const int at = std::min(columns - 1, int((times[k] - from) / (to - from) * columns));
            if (at != column) {
                flush();
                column = at;
                ex.fill({std::numeric_limits<double>::infinity(), 0.0,
                         -std::numeric_limits<double>::infinity(), 0.0});
            }
            for (int c = 0; c < kValues; ++c) {
                const double v = poseValue(track.poses[k], c);
                Extreme &e = ex[c];
                if (v < e.min)
                    e.min = v, e.tMin = times[k];
                if (v > e.max)
                    e.max = v, e.tMax = times[k];
            }
        }
        flush();
        addInterpolated(to);
    }
    for (int c = 0; c < kValues; ++c)
        m_charts[kFirstPose + c / 3]->curves[c % 3]->replace(points[c]);
    for (int k = 0; k < PoseKindCount; ++k) {
        double lo = low[k], hi = high[k];
        if (!std::isfinite(lo) || !std::isfinite(hi)) {
            lo = -1;
            hi = 1;
        }
        // A value that stands still (z of a flat motion) still gets an axis a unit tall.
        const double pad = std::max((hi - lo) * 0.06, 0.5);
        m_charts[kFirstPose + k]->low = lo - pad;
        m_charts[kFirstPose + k]->high = hi + pad;
    }
}

void PlanCharts::fitValueAxes()
{
    for (auto &parts : m_charts) {
        QValueAxis *axis = parts->value;
        const double height = parts->chart->plotArea().height();
        const QFontMetricsF fm(axis->labelsFont());
        // Qt Charts elides every label of a value axis to "..." once they are closer than about
        // their own height: as many ticks as fit, at most kValueTicks intervals.
        const double lineHeight = fm.height() + 6.0;
        double lo = parts->low, hi = parts->high, step = 1.0;
        for (double ticks = chart_style::kValueTicks; ticks >= 1.0; --ticks) {
            step = chart_style::tickStep(parts->high - parts->low, ticks);
            lo = std::floor(parts->low / step) * step;
            hi = std::ceil(parts->high / step) * step;
            if (height <= 0 || ((hi - lo) / step + 1.0) * lineHeight <= height)
                break;
        }
        axis->setTickType(QValueAxis::TicksDynamic);
        axis->setTickAnchor(0.0);
        axis->setLabelFormat(QStringLiteral("%.%1f").arg(chart_style::tickDecimals(step)));
        // Never a wide range with a fine interval, not even for a moment (see applyRange).
        if (step > axis->tickInterval()) {
            axis->setTickInterval(step);
            axis->setRange(lo, hi);
        } else {
            axis->setRange(lo, hi);
            axis->setTickInterval(step);
        }
        // The rotated title is cut to the plot's height: a short one where the full one is cut,
        // and the short name alone where even that is cut (never "Jerk [mm/...").
        const QFontMetricsF titleMetrics(axis->titleFont());
        const QString full = tr("%1 [%2]").arg(parts->title, parts->unit);
        const QString shortWithUnit = tr("%1 [%2]").arg(parts->shortTitle, parts->unit);
        const auto fits = [&](const QString &text) {
            return height <= 0 || titleMetrics.horizontalAdvance(text) + 8 <= height;
        };
        axis->setTitleText(fits(full)            ? full
                           : fits(shortWithUnit) ? shortWithUnit
                                                 : parts->shortTitle);
    }
}

void PlanCharts::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    scheduleResample(); // the curves follow the width, the ticks and titles the height
}

void PlanCharts::onHover(int chart, double t)
{
    if (!m_spline)
        return;
    QString text;
    if (chart >= KindCount) {
        text = poseReadout(t);
    } else {
        const auto sample = m_spline->evaluate(t);
        const auto &values = quantity(sample, chart);
        QStringList parts;
        for (int j = 0; j < planner::kCylinders; ++j) {
            parts << QStringLiteral("<span style=\"color:%1\"><b>L%2</b></span> %3")
                         .arg(kCylinderColours[j].name())
                         .arg(j + 1)
                         .arg(formatReadout(locale(), values[j]));
        }
        text = tr("t = %1 s, %2 [%3]: %4")
                   .arg(locale().toString(t, 'f', 3), m_charts[chart]->title.toLower(),
                        m_charts[chart]->unit.toHtmlEscaped(),
                        parts.join(QStringLiteral("&nbsp;&nbsp;")));
    }
    m_readout->setText(text);
    for (auto &p : m_charts)
        p->view->setCursorTime(t);
    emit readoutChanged(text);
}

QString PlanCharts::poseReadout(double t) const
{
    const QString time = locale().toString(t, 'f', 3);
    if (!m_poseTrack)
        return tr("t = %1 s: no pose yet").arg(time);
    // Exact at t (the forward kinematics of the lengths there), not read off the curves.
    const auto pose = planner::poseAt(*m_poseTrack, m_geometry, *m_spline, t);
    if (!pose)
        return tr("t = %1 s: no platform pose has the lengths there").arg(time);
    QStringList values[PoseKindCount];
    for (int c = 0; c < 3 * PoseKindCount; ++c) {
        values[c / 3] << QStringLiteral("<span style=\"color:%1\"><b>%2</b></span> %3")
                             .arg(kPoseColours[std::size_t(c % 3)].name(),
                                  ViaPointModel::columnName(ViaPointSpace::Workspace, c),
                                  formatPoseReadout(locale(), *pose, c));
    }
    const QString gap = QStringLiteral("&nbsp;&nbsp;");
    return tr("t = %1 s, position [mm]: %2, orientation [deg]: %3")
        .arg(time, values[PoseTranslation].join(gap), values[PoseRotation].join(gap));
}

void PlanCharts::onLeave()
{
    for (auto &p : m_charts)
        p->view->setCursorTime(std::nullopt);
}

void PlanCharts::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::PaletteChange)
        for (int j = 0; j < planner::kCylinders; ++j)
            if (!m_cylinderVisible[j])
                setCylinderVisible(j, false);
}

bool PlanCharts::exportPng(const QString &path, QString *error) const
{
    const QPixmap pixmap = const_cast<PlanCharts *>(this)->grab();
    if (!pixmap.save(path, "PNG")) {
        if (error)
            *error = tr("%1: cannot write the image").arg(path);
        return false;
    }
    return true;
}

} // namespace bs::widgets
