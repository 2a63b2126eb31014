// The pose page of the charts and the playhead (issue 11): the six pose curves pass the via
// points, the playhead's pose and the hover read-out are exact, zoom is shared by both pages, the
// playhead is drawn, dragged and set by a click. Offscreen, on the paper example planned here.
#include "paper_data.h"
#include "plan_chart_view.h"
#include "planner/forward_kinematics.h"
#include "planner/plan.h"
#include "widgets/chart_style.h"
#include "widgets/plan_charts.h"

#include <QApplication>
#include <QChart>
#include <QImage>
#include <QLabel>
#include <QLineSeries>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QWheelEvent>

#include <cmath>
#include <memory>
#include <numbers>

using namespace bs;
using namespace bs::widgets;

class TestPoseCharts : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void posePageCurvesPassTheViaPoints();
    void playheadPoseIsTheViaPoint();
    void poseReadoutIsTheExactPoseInTheUsersLocale();
    void noPoseYetWithoutATrack();
    void outOfDatePoseCurvesAreGreyed();
    void zoomIsSharedByBothPages();
    void draggingThePlayheadRequestsTheDroppedTime();
    void clickRequestsItsTimeAndPicksTheViaPoint();
    void playheadIsDrawnOnEveryChart();

private:
    PlanChartView *view(int chart) const
    {
        return chart < PlanCharts::KindCount
                   ? m_charts->chartView(PlanCharts::Kind(chart))
                   : m_charts->poseChartView(PlanCharts::PoseKind(chart - PlanCharts::KindCount));
    }
    //! The time a viewport position stands for (as the view reads the mouse).
    static double timeAtViewport(PlanChartView *view, QPoint pos)
    {
        const QRectF area = view->chart()->plotArea();
        const double x = view->chart()->mapFromScene(view->mapToScene(pos)).x();
        return view->visibleFrom() +
               (x - area.left()) / area.width() * (view->visibleTo() - view->visibleFrom());
    }
    static int plotMiddleY(PlanChartView *view)
    {
        return int(view->chart()->plotArea().center().y());
    }

    planner::Geometry m_geometry;
    std::vector<planner::Pose> m_viaPoses;
    std::shared_ptr<const planner::PlanResult> m_result;
    std::shared_ptr<const planner::PlanInput> m_input;
    std::shared_ptr<const planner::PoseTrack> m_track;
    std::unique_ptr<PlanCharts> m_charts;
};

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMaxStep = 0.01; //!< the track's largest step [s]

//! x, y, z [mm], roll, pitch, yaw [deg]: the charts' units.
double value(const planner::Pose &p, int c)
{
    const double v[6] = {p.x, p.y, p.z, p.roll / kDeg, p.pitch / kDeg, p.yaw / kDeg};
    return v[c];
}

//! The drawn polyline of `series` at time t, and the times of the two points around it.
struct Drawn
{
    double value = 0.0, before = 0.0, after = 0.0;
};
Drawn drawnAt(const QLineSeries *series, double t)
{
    const QList<QPointF> points = series->points();
    qsizetype i = 1;
    while (i + 1 < points.size() && points[i].x() < t)
        ++i;
    const QPointF a = points[i - 1], b = points[i];
    const double w = b.x() > a.x() ? (t - a.x()) / (b.x() - a.x()) : 0.0;
    return {a.y() + w * (b.y() - a.y()), a.x(), b.x()};
}

//! Pixels of exactly `colour` in columns [x0, x1] of `image`.
int countColour(const QImage &image, int x0, int x1, const QColor &colour)
{
    int n = 0;
    for (int x = std::max(0, x0); x <= std::min(image.width() - 1, x1); ++x)
        for (int y = 0; y < image.height(); ++y)
            n += image.pixelColor(x, y).rgb() == colour.rgb() ? 1 : 0;
    return n;
}

} // namespace

void TestPoseCharts::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    // Table 2's workspace poses, planned as the paper does (T = 8 s).
    m_geometry = paper::geometry();
    auto input = std::make_shared<planner::PlanInput>(paper::table3Input());
    input->viaPoints.clear();
    for (const auto &row : paper::kTable2) {
        m_viaPoses.push_back({row[0], row[1], row[2], row[3] * kDeg, row[4] * kDeg, row[5] * kDeg});
        input->viaPoints.push_back(planner::legLengths(m_geometry, m_viaPoses.back()));
    }
    auto result = std::make_shared<planner::PlanResult>(planner::plan(*input));
    QCOMPARE(result->status, planner::PlanStatus::Ok);
    const auto track =
        planner::trackPoses(m_geometry, result->spline, m_viaPoses.front(), kMaxStep);
    QVERIFY(track);
    m_track = std::make_shared<const planner::PoseTrack>(*track);
    m_result = result;
    m_input = input;
}

void TestPoseCharts::init()
{
    m_charts = std::make_unique<PlanCharts>();
    m_charts->resize(1200, 900);
    m_charts->setPlan(m_result, m_input);
    m_charts->setPoseTrack(m_track, m_geometry);
    m_charts->setPage(PlanCharts::PosePage);
    m_charts->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_charts.get()));
    // The curves follow the plot's width once it is laid out.
    QTRY_VERIFY(m_charts->poseChart(PlanCharts::PoseRotation)->plotArea().width() > 1000);
    QTRY_VERIFY(!m_charts->poseSeries(PlanCharts::PoseTranslation).at(0)->points().isEmpty());
}

void TestPoseCharts::posePageCurvesPassTheViaPoints()
{
    QCOMPARE(m_charts->page(), PlanCharts::PosePage);
    QList<QLineSeries *> series = m_charts->poseSeries(PlanCharts::PoseTranslation);
    series += m_charts->poseSeries(PlanCharts::PoseRotation);
    QCOMPARE(series.size(), 6);
    const double width = m_charts->poseChart(PlanCharts::PoseTranslation)->plotArea().width();
    const auto [from, to] = m_charts->visibleRange();
    QCOMPARE(from, 0.0);
    QCOMPARE(to, m_result->totalTime);
    for (int c = 0; c < 6; ++c) {
        // Resampled to the width: at most two points per pixel column and the two ends.
        QVERIFY2(series[c]->count() <= 2 * int(width) + 4 && series[c]->count() > 100,
                 qPrintable(QString::number(series[c]->count())));
        // The drawn curve is linear between its points, which are samples of the track: at t it
        // is within (steepest slope of the track) x (time between the points around t) of the
        // pose there. Those points are at most two pixel columns and one track step apart.
        double slope = 0.0;
        for (std::size_t k = 1; k < m_track->times.size(); ++k)
            slope = std::max(
                slope, std::abs(value(m_track->poses[k], c) - value(m_track->poses[k - 1], c)) /
                           (m_track->times[k] - m_track->times[k - 1]));
        for (std::size_t v = 0; v < m_viaPoses.size(); ++v) {
            const double t = m_result->arrivalTimes[v];
            const Drawn drawn = drawnAt(series[c], t);
            QVERIFY2(drawn.after - drawn.before <= 2.0 * (to - from) / width + kMaxStep + 1e-12,
                     qPrintable(QString("%1 s between points").arg(drawn.after - drawn.before)));
            const double tolerance = slope * (drawn.after - drawn.before) + 1e-9;
            QVERIFY2(std::abs(drawn.value - value(m_viaPoses[v], c)) <= tolerance,
                     qPrintable(QString("%1 at via point %2: %3 drawn, %4 planned (tolerance %5)")
                                    .arg(series[c]->name())
                                    .arg(v + 1)
                                    .arg(drawn.value)
                                    .arg(value(m_viaPoses[v], c))
                                    .arg(tolerance)));
        }
    }
}

void TestPoseCharts::playheadPoseIsTheViaPoint()
{
    QVERIFY(!m_charts->playheadPose()); // no playhead yet
    for (std::size_t v = 0; v < m_viaPoses.size(); ++v) {
        m_charts->setPlayhead(m_result->arrivalTimes[v]);
        QCOMPARE(m_charts->playhead(), m_result->arrivalTimes[v]);
        const auto pose = m_charts->playheadPose();
        QVERIFY(pose);
        for (int c = 0; c < 6; ++c)
            QVERIFY2(std::abs(value(*pose, c) - value(m_viaPoses[v], c)) <= 1e-6,
                     qPrintable(QString("via point %1, value %2: %3 vs %4")
                                    .arg(v + 1)
                                    .arg(c)
                                    .arg(value(*pose, c), 0, 'g', 15)
                                    .arg(value(m_viaPoses[v], c), 0, 'g', 15)));
    }
}

void TestPoseCharts::poseReadoutIsTheExactPoseInTheUsersLocale()
{
    // German: a decimal comma, so that a number not formatted by the locale shows.
    m_charts->setLocale(QLocale(QLocale::German, QLocale::Germany));
    PlanChartView *v = m_charts->poseChartView(PlanCharts::PoseRotation);
    const QPoint at(v->viewportX(m_result->arrivalTimes[2]) + 3, plotMiddleY(v));
    QSignalSpy readout(m_charts.get(), &PlanCharts::readoutChanged);
    QTest::mouseMove(v->viewport(), at);
    QTRY_VERIFY(!readout.isEmpty());
    const double t = timeAtViewport(v, at);
    const auto pose = planner::poseAt(*m_track, m_geometry, m_result->spline, t);
    QVERIFY(pose);
    const QLocale german(QLocale::German, QLocale::Germany);
    const QString text = m_charts->readout();
    QVERIFY2(text.contains(german.toString(t, 'f', 3)), qPrintable(text));
    for (int c = 0; c < 6; ++c) {
        const QString expected = german.toString(value(*pose, c), 'f', c < 3 ? 2 : 3);
        QVERIFY2(text.contains(QStringLiteral("</span> ") + expected),
                 qPrintable(QString("%1 not in %2").arg(expected, text)));
    }
    QVERIFY(text.contains(QStringLiteral(",")));
}

void TestPoseCharts::noPoseYetWithoutATrack()
{
    auto *noPose = m_charts->findChild<QLabel *>(QStringLiteral("noPose"));
    QVERIFY(noPose);
    QVERIFY(!noPose->isVisible());
    // A new plan: the old track is not its pose.
    auto replanned = std::make_shared<planner::PlanResult>(*m_result);
    m_charts->setPlan(replanned, m_input);
    QVERIFY(noPose->isVisible());
    QVERIFY(noPose->text().startsWith(QStringLiteral("No pose yet")));
    for (QLineSeries *s : m_charts->poseSeries(PlanCharts::PoseTranslation))
        QCOMPARE(s->count(), 0);
    m_charts->setPlayhead(1.0);
    QVERIFY(!m_charts->playheadPose());
    m_charts->setPoseTrack(m_track, m_geometry);
    QVERIFY(!noPose->isVisible());
    QVERIFY(m_charts->poseSeries(PlanCharts::PoseTranslation).at(0)->count() > 100);
    QVERIFY(m_charts->playheadPose());
    // No plan, no pose and no message about it (the read-out says there is no plan).
    m_charts->clear();
    QVERIFY(!noPose->isVisible());
    QVERIFY(!m_charts->playheadPose());
}

void TestPoseCharts::outOfDatePoseCurvesAreGreyed()
{
    const QList<QLineSeries *> series = m_charts->poseSeries(PlanCharts::PoseRotation);
    for (int j = 0; j < 3; ++j)
        QCOMPARE(series[j]->pen().color(), chart_style::kPoseColours[std::size_t(j)]);
    m_charts->setOutOfDate(QStringLiteral("The via points changed."));
    for (int j = 0; j < 3; ++j) {
        QVERIFY(series[j]->pen().color() != chart_style::kPoseColours[std::size_t(j)]);
        QVERIFY(series[j]->pen().color().hslSaturationF() < 0.2f);
    }
    m_charts->setOutOfDate({});
    QCOMPARE(series[0]->pen().color(), chart_style::kPoseColours[0]);
}

void TestPoseCharts::zoomIsSharedByBothPages()
{
    QSignalSpy ranges(m_charts.get(), &PlanCharts::visibleRangeChanged);
    // Zoomed on the cylinder page: the pose page shows the same stretch.
    m_charts->setPage(PlanCharts::CylinderPage);
    m_charts->chartView(PlanCharts::Velocity)->setTimeRange(2.0, 4.0);
    for (int k = 0; k < 2; ++k) {
        PlanChartView *pose = m_charts->poseChartView(PlanCharts::PoseKind(k));
        QCOMPARE(pose->visibleFrom(), 2.0);
        QCOMPARE(pose->visibleTo(), 4.0);
    }
    QVERIFY(!ranges.isEmpty());
    QCOMPARE(ranges.last().at(0).toDouble(), 2.0);
    QCOMPARE(ranges.last().at(1).toDouble(), 4.0);
    // A wheel step on the pose page zooms the cylinder charts about the cursor too.
    m_charts->setPage(PlanCharts::PosePage);
    PlanChartView *pose = m_charts->poseChartView(PlanCharts::PoseTranslation);
    QTRY_VERIFY(pose->isVisible());
    const QPointF centre = pose->chart()->plotArea().center();
    QWheelEvent wheel(centre, pose->mapToGlobal(centre.toPoint()), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(pose->viewport(), &wheel);
    const auto [from, to] = m_charts->visibleRange();
    QVERIFY2(std::abs((to - from) * 1.25 - 2.0) < 1e-9, qPrintable(QString::number(to - from)));
    for (int k = 0; k < PlanCharts::KindCount; ++k) {
        QCOMPARE(m_charts->chartView(PlanCharts::Kind(k))->visibleFrom(), from);
        QCOMPARE(m_charts->chartView(PlanCharts::Kind(k))->visibleTo(), to);
    }
    QCOMPARE(ranges.last().at(0).toDouble(), from);
    QCOMPARE(ranges.last().at(1).toDouble(), to);
    // And the pose curves were resampled for the new range.
    QTRY_VERIFY(m_charts->poseSeries(PlanCharts::PoseTranslation).at(0)->at(0).x() == from);
}

void TestPoseCharts::draggingThePlayheadRequestsTheDroppedTime()
{
    for (int chart : {int(PlanCharts::Position), PlanCharts::KindCount + 1}) {
        m_charts->setPage(chart < PlanCharts::KindCount ? PlanCharts::CylinderPage
                                                        : PlanCharts::PosePage);
        PlanChartView *v = view(chart);
        QTRY_VERIFY(v->isVisible() && v->chart()->plotArea().width() > 1000);
        m_charts->setPlayhead(2.0);
        QCOMPARE(v->playhead(), 2.0);
        const auto range = m_charts->visibleRange();
        QSignalSpy requested(m_charts.get(), &PlanCharts::timeRequested);
        QSignalSpy picked(m_charts.get(), &PlanCharts::viaPointsPicked);
        const int y = plotMiddleY(v);
        const QPoint press(v->viewportX(2.0) + 2, y); // within the grab distance
        const QPoint middle(v->viewportX(3.5), y);
        const QPoint drop(v->viewportX(5.0), y);
        QTest::mousePress(v->viewport(), Qt::LeftButton, {}, press);
        QTest::mouseMove(v->viewport(), middle);
        QTest::mouseMove(v->viewport(), drop);
        QTest::mouseRelease(v->viewport(), Qt::LeftButton, {}, drop);
        // Continuously while dragging, then the dropped time; a drag is not a click.
        QVERIFY2(requested.size() >= 3, qPrintable(QString::number(requested.size())));
        const double secondsPerPixel =
            (range.second - range.first) / v->chart()->plotArea().width();
        QVERIFY(std::abs(requested.at(0).at(0).toDouble() - 3.5) <= secondsPerPixel);
        QVERIFY2(std::abs(requested.last().at(0).toDouble() - 5.0) <= secondsPerPixel,
                 qPrintable(QString::number(requested.last().at(0).toDouble())));
        QVERIFY(picked.isEmpty());
        // It dragged the playhead, not a zoom rectangle.
        QCOMPARE(m_charts->visibleRange(), range);
    }
}

void TestPoseCharts::clickRequestsItsTimeAndPicksTheViaPoint()
{
    m_charts->setPlayhead(0.5);
    for (int chart : {int(PlanCharts::Velocity), int(PlanCharts::KindCount)}) {
        m_charts->setPage(chart < PlanCharts::KindCount ? PlanCharts::CylinderPage
                                                        : PlanCharts::PosePage);
        PlanChartView *v = view(chart);
        QTRY_VERIFY(v->isVisible() && v->chart()->plotArea().width() > 1000);
        const auto range = m_charts->visibleRange();
        QSignalSpy requested(m_charts.get(), &PlanCharts::timeRequested);
        QSignalSpy picked(m_charts.get(), &PlanCharts::viaPointsPicked);
        const double arrival = m_result->arrivalTimes[3];
        const QPoint at(v->viewportX(arrival), plotMiddleY(v));
        QTest::mouseClick(v->viewport(), Qt::LeftButton, {}, at);
        QCOMPARE(requested.size(), 1);
        QVERIFY(std::abs(requested.at(0).at(0).toDouble() - timeAtViewport(v, at)) < 1e-9);
        QCOMPARE(picked.size(), 1);
        QCOMPARE(picked.at(0).at(0).toInt(), 3);
        QCOMPARE(picked.at(0).at(1).toInt(), 3);
        QCOMPARE(m_charts->visibleRange(), range); // a click does not zoom
    }
}

void TestPoseCharts::playheadIsDrawnOnEveryChart()
{
    const QColor colour = chart_style::kPlayheadColour;
    for (int page : {PlanCharts::CylinderPage, PlanCharts::PosePage}) {
        m_charts->setPage(PlanCharts::Page(page));
        const int first = page == PlanCharts::CylinderPage ? 0 : PlanCharts::KindCount;
        const int last =
            page == PlanCharts::CylinderPage ? PlanCharts::KindCount : PlanCharts::KindCount + 2;
        for (int chart = first; chart < last; ++chart) {
            PlanChartView *v = view(chart);
            QTRY_VERIFY(v->isVisible() && v->chart()->plotArea().width() > 1000);
            m_charts->setPlayhead(std::nullopt);
            const QImage without = v->viewport()->grab().toImage();
            QCOMPARE(countColour(without, 0, without.width(), colour), 0);

            m_charts->setPlayhead(3.0);
            const QImage with = v->viewport()->grab().toImage();
            const int x = v->viewportX(3.0);
            const int height = int(v->chart()->plotArea().height());
            // A solid line over the plot's height (2 px wide), and the handle's triangle.
            const int near = countColour(with, x - 2, x + 2, colour);
            QVERIFY2(near >= 2 * height, qPrintable(QString("chart %1: %2 pixels of the playhead "
                                                            "colour at x = %3, plot %4 px tall")
                                                        .arg(chart)
                                                        .arg(near)
                                                        .arg(x)
                                                        .arg(height)));
            QVERIFY(countColour(with, x - 6, x + 6, colour) > near); // the handle
            QCOMPARE(countColour(with, 0, x - 8, colour) +
                         countColour(with, x + 8, with.width(), colour),
                     0);
        }
    }
}

QTEST_MAIN(TestPoseCharts)
#include "tst_pose_charts.moc"
