// One clock in the window (issue 11): the charts' playhead, the pose read-out and the 3D view
// follow the clock; a click on a chart moves it; playback at 1x over a 60 s script ends at 60 s
// within one frame while the window stays responsive, and stops when the plan changes.
#include "model/document.h"
#include "model/project.h"
#include "plan_chart_view.h"
#include "widgets/main_window.h"
#include "widgets/plan_charts.h"
#include "widgets/platform_view.h"
#include "widgets/playback_clock.h"
#include "widgets/transport_bar.h"
#include "window_fixture.h"

#include "widgets/via_point_editor.h"

#include <QApplication>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QTimer>

#include <cmath>

using namespace bs;
using namespace bs::widgets;
using namespace testing_support;

namespace {

//! A workspace script: home, a forward tilt, a sway left, back home; fixed T.
Project workspaceScript(double totalTime)
{
    QString error;
    Project project = *Document::newProject(QStringLiteral("g-balance"), &error);
    project.space = ViaPointSpace::Workspace;
    project.viaPoints = {
        {0, 0, 0, 0, 0, 0}, {10, 0, 20, 0, 5, 0}, {0, 30, 10, -4, 0, 3}, {0, 0, 0, 0, 0, 0}};
    project.policy.kind = planner::PolicyKind::Fixed;
    project.policy.totalTime = totalTime;
    return project;
}

//! Plans the window's document and waits for the plan and its pose track.
bool planAndTrack(MainWindow &window)
{
    QSignalSpy track(&window, &MainWindow::poseTrackShown);
    if (!window.plan())
        return false;
    return track.wait(kPlanTimeoutMs) || !track.isEmpty();
}

} // namespace

class TestPlaybackWindow : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { isolateSettings(); }

    void init()
    {
        m_window = std::make_unique<MainWindow>();
        m_window->setAutoReplan(false);
    }
    void cleanup() { closeWindow(m_window); }

    // The clock follows the plan: its duration is the plan's, and the charts' playhead, the pose
    // read-out and the 3D view follow its time.
    void clockFollowsThePlan()
    {
        m_window->document()->reset(workspaceScript(8.0));
        QVERIFY(planAndTrack(*m_window));
        QVERIFY(m_window->poseTrack());
        PlaybackClock *clock = m_window->clock();
        QCOMPARE(clock->duration(), m_window->shownPlan()->result->spline.totalTime());
        const std::vector<double> arrivals = m_window->shownPlan()->result->arrivalTimes;
        const auto &rows = m_window->document()->project().viaPoints;
        QCOMPARE(arrivals.size(), rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) {
            clock->setTime(arrivals[i]);
            QCOMPARE(*m_window->charts()->playhead(), arrivals[i]);
            QCOMPARE(m_window->platformView()->time(), arrivals[i]);
            const std::optional<planner::Pose> chart = m_window->charts()->playheadPose();
            QVERIFY(chart);
            const planner::Pose want = poseFromRow(rows[i]);
            const planner::Pose view = m_window->platformView()->pose();
            // The forward kinematics converges to 1e-10 mm in the lengths (1e-6 is the issue's).
            for (const planner::Pose &got : {*chart, view}) {
                QVERIFY(std::abs(got.x - want.x) <= 1e-6);
                QVERIFY(std::abs(got.y - want.y) <= 1e-6);
                QVERIFY(std::abs(got.z - want.z) <= 1e-6);
                QVERIFY(std::abs(qRadiansToDegrees(got.roll - want.roll)) <= 1e-6);
                QVERIFY(std::abs(qRadiansToDegrees(got.pitch - want.pitch)) <= 1e-6);
                QVERIFY(std::abs(qRadiansToDegrees(got.yaw - want.yaw)) <= 1e-6);
            }
        }
    }

    // A click on a chart puts the clock there.
    void chartClickMovesTheClock()
    {
        m_window->document()->reset(workspaceScript(8.0));
        m_window->resize(1400, 900);
        m_window->show();
        QVERIFY(planAndTrack(*m_window));
        PlanChartView *view = m_window->charts()->chartView(PlanCharts::Position);
        QTRY_VERIFY(view->viewportX(5.0) > view->viewportX(4.0));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {},
                          QPoint(view->viewportX(5.0), view->viewport()->height() / 2));
        QVERIFY(std::abs(m_window->clock()->time() - 5.0) < 0.05);
        QCOMPARE(*m_window->charts()->playhead(), m_window->clock()->time());
        QCOMPARE(m_window->platformView()->time(), m_window->clock()->time());
    }

    // Playback at 1x over a 60 s script ends at 60 s within one frame; meanwhile the window
    // takes input (a via-point cell is edited while it plays, in a second run below).
    void playbackEndsOnTime()
    {
        m_window->document()->reset(workspaceScript(60.0));
        QVERIFY(planAndTrack(*m_window));
        PlaybackClock *clock = m_window->clock();
        QCOMPARE(clock->duration(), 60.0);
        // The time source: one frame (kFrameMs) of "real time" passes per reading (the clock
        // reads it once a frame), and the frame timer runs flat out, so the test runs at the
        // machine's speed and asserts no wall time.
        const qint64 frameNs = qint64(PlaybackClock::kFrameMs) * 1000000;
        qint64 now = 0;
        int readings = 0;
        clock->setTimeSource([&] {
            ++readings;
            return now += frameNs;
        });
        auto *frameTimer = clock->findChild<QTimer *>();
        QVERIFY(frameTimer);
        QCOMPARE(frameTimer->interval(), PlaybackClock::kFrameMs);
        frameTimer->setInterval(0);
        QSignalSpy finished(clock, &PlaybackClock::finished);
        int delivered = 0;
        auto *other = new QTimer(this); // something else the event loop must keep serving
        connect(other, &QTimer::timeout, this, [&] { ++delivered; });
        other->start(0);
        clock->setTime(0.0);
        clock->play();
        const qint64 started = now;
        QVERIFY(clock->isPlaying());
        QTRY_VERIFY_WITH_TIMEOUT(!finished.isEmpty(), 600000);
        other->stop();
        QCOMPARE(clock->time(), 60.0);
        QVERIFY(!clock->isPlaying());
        const double frame = PlaybackClock::kFrameMs / 1000.0;
        const double played = double(now - started) / 1e9; // source time from play() to the end
        QVERIFY2(played >= 60.0 - frame && played <= 60.0 + frame,
                 qPrintable(QString::number(played)));
        const int frames = readings - 1; // the first reading was play()'s
        QVERIFY2(std::abs(frames - 60.0 / frame) <= 1, qPrintable(QString::number(frames)));
        QVERIFY(delivered > frames / 2); // the loop served others between frames
        QCOMPARE(*m_window->charts()->playhead(), 60.0);
        QCOMPARE(m_window->platformView()->time(), 60.0);
        clock->setTimeSource({});
        frameTimer->setInterval(PlaybackClock::kFrameMs);
    }

    // An edit while playing: the plan on display is out of date, and playback stops there.
    void playbackStopsWhenThePlanChanges()
    {
        m_window->document()->reset(workspaceScript(60.0));
        m_window->resize(1400, 900);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY(planAndTrack(*m_window));
        PlaybackClock *clock = m_window->clock();
        clock->setRate(2.0);
        clock->play();
        QVERIFY(clock->isPlaying());
        QTRY_VERIFY(clock->time() > 0.0);
        // Typed into the table as a user would, while it plays.
        QTableView *table = m_window->viaPointEditor()->view();
        const QModelIndex cell = table->model()->index(1, 0);
        table->setCurrentIndex(cell);
        table->edit(cell);
        auto *editor = table->viewport()->findChild<QLineEdit *>(QStringLiteral("cellEditor"));
        QVERIFY(editor);
        QVERIFY(clock->isPlaying());
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("12"));
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents(); // the delegate commits by a queued call
        QCOMPARE(m_window->document()->project().viaPoints[1][0], 12.0);
        QVERIFY(!clock->isPlaying());
        const double stoppedAt = clock->time();
        QVERIFY(stoppedAt > 0.0 && stoppedAt < 60.0);
        // A new plan: the clock keeps its place, paused, with the new duration.
        QVERIFY(planAndTrack(*m_window));
        QVERIFY(!clock->isPlaying());
        QCOMPARE(clock->time(), stoppedAt);
    }

    // Opening another project: no stale playhead or motion from the one before.
    void openingClearsTheMotion()
    {
        m_window->document()->reset(workspaceScript(8.0));
        QVERIFY(planAndTrack(*m_window));
        m_window->clock()->setTime(4.0);
        QString error;
        QVERIFY2(m_window->openFile(kPaper, &error), qPrintable(error));
        QCOMPARE(m_window->clock()->duration(), 0.0);
        QVERIFY(!m_window->charts()->playhead());
        QVERIFY(!m_window->poseTrack());
        QVERIFY(!m_window->transport()->playAction()->isEnabled());
    }

private:
    std::unique_ptr<MainWindow> m_window;
};

QTEST_MAIN(TestPlaybackWindow)
#include "tst_playback_window.moc"
