// The charts of a plan, sharing one time axis, on two pages (tabs): position, velocity,
// acceleration and jerk of the six cylinders (the paper's Figures 8-11), and the platform's pose
// (position and orientation, by forward kinematics). Curves are sampled to the plot's pixel width
// (a minimum and a maximum per pixel column), so that a plan of 1000 via points draws as fast as
// one of six; series are replaced in bulk. Zoom, hover, marks and the clock's playhead are the
// same on both pages.
#pragma once

#include "model/project.h"
#include "planner/forward_kinematics.h"
#include "planner/plan.h"

#include <QWidget>

#include <memory>

class QChart;
class QLabel;
class QLineSeries;
class QStackedWidget;
class QHBoxLayout;
class QTabBar;
class QTimer;

namespace bs::widgets {

class PlanChartView;

//! A segment of a session on the time axis: the transition into it (its lead-in) and its own
//! motion, drawn as a labelled band on every chart.
struct SegmentBand
{
    QString name;
    double leadInStart = 0.0; //!< [s]
    double start = 0.0;       //!< [s]
    double end = 0.0;         //!< [s]
    bool failed = false;      //!< the segment's plan failed
    //! A generator or washout: its via points are samples, pinned, and not marked as pins.
    bool sampled = false;
    bool operator==(const SegmentBand &) const = default;
};

class PlanCharts : public QWidget
{
    Q_OBJECT

public:
    enum Kind
    {
        Position,
        Velocity,
        Acceleration,
        Jerk,
        KindCount
    };

    //! The platform-pose charts, on their own page (tab) beside the cylinder charts.
    enum PoseKind
    {
        PoseTranslation, //!< x, y, z [mm]
        PoseRotation,    //!< roll, pitch, yaw [deg]
        PoseKindCount
    };
    enum Page
    {
        CylinderPage,
        PosePage
    };

    explicit PlanCharts(QWidget *parent = nullptr);
    ~PlanCharts() override;

    //! Shows a finished plan: curves, the equal baseline (when switched on), limits, via-point
    //! markers and, for an infeasible plan, the violating stretches.
    void setPlan(std::shared_ptr<const planner::PlanResult> result,
                 std::shared_ptr<const planner::PlanInput> input);
    //! Shows the current iterate of a running plan (curves only; markers follow its knots).
    void showIterate(std::shared_ptr<const planner::JointSpline> spline,
                     const planner::Limits &limits);
    void clear();
    //! A plan has started: with no curves on display yet, the read-out says so (instead of
    //! "No plan yet") until the first iterate arrives.
    void showPlanningStarted();
    bool hasPlan() const { return m_spline != nullptr; }
    //! True while the curves are a solver's iterate (showIterate), not a finished plan.
    bool showsIterate() const { return m_spline && !m_result; }
    //! Marks the curves on display as no longer matching the document: greyed, with `reason`
    //! above the charts. An empty reason shows them as current again; setPlan() does so too.
    void setOutOfDate(const QString &reason);
    //! Why the curves are out of date ("" while they are current).
    QString outOfDateReason() const;
    //! Redraws the limit lines for `limits` (the document's), with or without a plan.
    void setLimits(const planner::Limits &limits);
    //! The scene's cues, drawn as labelled lines where they fire: a via-point cue at the plan's
    //! arrival there, a time cue at its time.
    void setCues(std::vector<SceneCue> cues);
    //! The segments of a session as labelled bands (the lead-in lighter); none for a script.
    void setSegmentBands(std::vector<SegmentBand> bands);
    const std::vector<SegmentBand> &segmentBands() const { return m_bands; }
    //! Highlights the time span of these via points (0-based, ascending) on every chart: from
    //! the arrival at the first to the departure from the last.
    void setSelectedViaPoints(const QList<int> &rows);

    void setBaselineVisible(bool visible);
    bool isBaselineVisible() const { return m_baselineVisible; }
    //! Shows the whole motion again.
    void resetZoom();
    //! Hides or shows one cylinder (0-based) in all four charts (as clicking its legend entry).
    void setCylinderVisible(int cylinder, bool visible);
    bool isCylinderVisible(int cylinder) const { return m_cylinderVisible[cylinder]; }

    //! The platform pose along the plan on display (forward kinematics of its lengths), for the
    //! pose page; null clears it ("No pose yet" while a plan has none). A new plan or iterate
    //! clears it too: set the track after setPlan().
    void setPoseTrack(std::shared_ptr<const planner::PoseTrack> track,
                      const planner::Geometry &geometry);
    void setPage(Page page);
    //! A widget in the row of the page tabs, right of them (the window puts its transport bar
    //! there, to spare the charts a row).
    void setCornerWidget(QWidget *widget);
    Page page() const;
    //! The clock's cursor, drawn on every chart of both pages (none: nullopt).
    void setPlayhead(std::optional<double> seconds);
    std::optional<double> playhead() const { return m_playhead; }
    //! The pose at the playhead (exact, planner::poseAt), when there is a track and a playhead.
    std::optional<planner::Pose> playheadPose() const;

    //! The visible page's charts (with the tabs and the read-out) as one PNG.
    bool exportPng(const QString &path, QString *error) const;

    // For tests and the window.
    QChart *chart(Kind kind) const;
    PlanChartView *chartView(Kind kind) const;
    //! The six cylinder series of one chart, cylinder 1 first.
    QList<QLineSeries *> cylinderSeries(Kind kind) const;
    QList<QLineSeries *> baselineSeries(Kind kind) const;
    QChart *poseChart(PoseKind kind) const;
    PlanChartView *poseChartView(PoseKind kind) const;
    //! The three series of a pose chart (x, y, z or roll, pitch, yaw).
    QList<QLineSeries *> poseSeries(PoseKind kind) const;
    //! Visible time range [s].
    std::pair<double, double> visibleRange() const;
    //! The hover read-out line ("" when the cursor is outside the charts).
    QString readout() const;

signals:
    void readoutChanged(const QString &text);
    //! A click on a chart picked via points first..last (0-based): the via point under the
    //! cursor (or whose hold it is), else the two around the interval under it.
    void viaPointsPicked(int first, int last);
    //! The user put the playhead at `seconds`: a click on a chart, or a drag of the playhead.
    void timeRequested(double seconds);
    //! The visible time range changed (zoom, pan, reset).
    void visibleRangeChanged(double from, double to);

protected:
    void changeEvent(QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    void buildCharts();
    void applyRange(double from, double to);
    void scheduleResample();
    void resample();
    //! The pose curves from the track: a binary search for the visible range, then one pass.
    void resamplePoses();
    //! Value-axis ticks and titles that fit each chart's height.
    void fitValueAxes();
    void updateMarkers();
    void updateLimits();
    //! Holds, pins, cues and the selection from the curves on display.
    void updateTimingMarks();
    void onClicked(double t, double secondsPerPixel);
    void hideBaselineMarkers();
    void onHover(int chart, double t);
    QString poseReadout(double t) const;
    void onLeave();

    struct ChartParts;
    std::vector<std::unique_ptr<ChartParts>> m_charts;
    QTabBar *m_tabs = nullptr;
    QHBoxLayout *m_tabRow = nullptr;
    QStackedWidget *m_pages = nullptr;
    QLabel *m_noPose = nullptr; //!< "No pose yet" on the pose page while a plan has no track
    QLabel *m_readout = nullptr;
    QLabel *m_outOfDate = nullptr; //!< the reason above the charts while they are out of date
    QTimer *m_resampleTimer = nullptr;
    std::shared_ptr<const planner::JointSpline> m_spline;
    std::shared_ptr<const planner::PlanResult> m_result;
    std::shared_ptr<const planner::PlanInput> m_input;
    planner::Limits m_limits;
    std::vector<SceneCue> m_cues;
    std::vector<SegmentBand> m_bands;
    QList<int> m_selectedRows;
    bool m_baselineVisible = false;
    bool m_syncing = false;
    std::pair<double, double> m_announcedRange{0.0, 0.0}; //!< last visibleRangeChanged
    std::array<bool, planner::kCylinders> m_cylinderVisible{true, true, true, true, true, true};
    std::optional<double> m_playhead;
    std::shared_ptr<const planner::PoseTrack> m_poseTrack;
    planner::Geometry m_geometry;
};

} // namespace bs::widgets
