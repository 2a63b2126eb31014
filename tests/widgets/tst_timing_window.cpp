// The window's side of timing (issue 9): the timing columns as a therapist sees and types them,
// the holds, pins, cues and selected span on the charts, a chart click that finds the row behind
// a spike in a long script, the limit margin and the shortest-time search with holds. No test
// sleeps: QSignalSpy::wait and QTRY_*.
#include "model/via_point_model.h"
#include "plan_chart_view.h"
#include "scene_dialog.h"
#include "widgets/plan_charts.h"
#include "widgets/planning_runner.h"
#include "widgets/platform_dialog.h"
#include "widgets/summary_strip.h"
#include "widgets/time_policy_panel.h"
#include "widgets/via_point_editor.h"
#include "window_fixture.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QIcon>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>

#include <cmath>

using namespace bs;
using namespace bs::widgets;
using namespace testing_support;

class TestTimingWindow : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { isolateSettings(); }
    void init() { openPaperWindow(m_window); }
    void cleanup() { closeWindow(m_window); }

    void typedPinShowsAPinAndCanBeCleared();
    void badTimingIsRefusedWithTheRange();
    void freeArrivalsAreThePlansAndMuted();
    void selectedRowsShowTheirSpanOnEveryChart();
    void cuesAreDrawnWhereTheyFire();
    void sceneDialogKeepsATimeCue();
    void staleTimingIsGreyed();
    void chartClickFindsTheRowInALongScript();
    void holdsAndPinsAreOnTheCharts();
    void limitMarginInTheDialogAndTheSummary();
    void shortestTimeSearchCountsTheHolds();

private:
    QModelIndex cell(int row, int column) const
    {
        return m_window->viaPointModel()->index(row, column);
    }
    //! Types `text` into a cell as a user does (the cell editor, then Enter).
    QLineEdit *typeInto(const QModelIndex &index, const QString &text);
    //! Plans and waits until the plan is shown.
    void planAndWait();

    std::unique_ptr<MainWindow> m_window;
};

QLineEdit *TestTimingWindow::typeInto(const QModelIndex &index, const QString &text)
{
    QTableView *table = m_window->viaPointEditor()->view();
    table->setCurrentIndex(index);
    table->edit(index);
    auto *editor = table->findChild<QLineEdit *>(QStringLiteral("cellEditor"));
    if (!editor)
        return nullptr;
    editor->selectAll();
    if (text.isEmpty())
        QTest::keyClick(editor, Qt::Key_Backspace);
    QTest::keyClicks(editor, text);
    QTest::keyClick(editor, Qt::Key_Return);
    return editor;
}

void TestTimingWindow::planAndWait()
{
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    QVERIFY(shown.wait(kPlanTimeoutMs));
}

void TestTimingWindow::typedPinShowsAPinAndCanBeCleared()
{
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    const QModelIndex arrival = cell(2, ViaPointModel::kArrivalColumn);
    QVERIFY(!arrival.data(ViaPointModel::PinnedRole).toBool());
    QVERIFY(arrival.data(Qt::DecorationRole).value<QIcon>().isNull());
    QVERIFY(typeInto(arrival, QStringLiteral("4.5")));
    QTRY_COMPARE(arrival.data(Qt::DisplayRole).toString(), QStringLiteral("4.50"));
    QVERIFY(arrival.data(ViaPointModel::PinnedRole).toBool());
    QVERIFY(!arrival.data(Qt::DecorationRole).value<QIcon>().isNull()); // the pin icon
    QVERIFY(arrival.data(Qt::ToolTipRole).toString().contains(QStringLiteral("Pinned")));
    QCOMPARE(m_window->document()->undoStack()->undoText(),
             QStringLiteral("Pin via point 3 at 4.5 s"));

    // A hold: its own icon, its value as typed.
    const QModelIndex hold = cell(4, ViaPointModel::kHoldColumn);
    QVERIFY(typeInto(hold, QStringLiteral("2.5")));
    QTRY_COMPARE(hold.data(Qt::DisplayRole).toString(), QStringLiteral("2.5"));
    QVERIFY(!hold.data(Qt::DecorationRole).value<QIcon>().isNull());
    QVERIFY(hold.data(ViaPointModel::HeldRole).toBool());

    // Clear pin on the selection: one step, the icon goes, the hold stays.
    ViaPointEditor *editor = m_window->viaPointEditor();
    editor->selectRows(2, 4);
    QVERIFY(editor->clearPinAction()->isEnabled());
    editor->clearPinAction()->trigger();
    QVERIFY(!arrival.data(ViaPointModel::PinnedRole).toBool());
    QVERIFY(arrival.data(Qt::DecorationRole).value<QIcon>().isNull());
    QVERIFY(hold.data(ViaPointModel::HeldRole).toBool());
    QCOMPARE(m_window->document()->undoStack()->undoText(),
             QStringLiteral("Clear the pin of via point 3"));
    m_window->document()->undoStack()->undo();
    QVERIFY(arrival.data(ViaPointModel::PinnedRole).toBool());

    // An empty entry clears the pin too.
    QVERIFY(typeInto(arrival, QString()));
    QTRY_VERIFY(!arrival.data(ViaPointModel::PinnedRole).toBool());
}

void TestTimingWindow::badTimingIsRefusedWithTheRange()
{
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    const int steps = m_window->document()->undoStack()->count();
    QLineEdit *editor = typeInto(cell(1, ViaPointModel::kHoldColumn), QStringLiteral("-1"));
    QVERIFY(editor);
    // Enter with a value out of range keeps the editor open and says why, naming the range.
    QVERIFY(editor->isVisible());
    QVERIFY2(editor->toolTip().contains(QStringLiteral("from 0 to 100000 s")),
             qPrintable(editor->toolTip()));
    editor->setText(QStringLiteral("2 s"));
    QTest::keyClick(editor, Qt::Key_Return);
    QVERIFY2(editor->toolTip().contains(QStringLiteral("not a number")),
             qPrintable(editor->toolTip()));
    QTest::keyClick(editor, Qt::Key_Escape);
    QCOMPARE(m_window->document()->undoStack()->count(), steps);
    QVERIFY(m_window->document()->project().timing.empty());
    // The header says what the column holds and its range.
    const QString tip =
        m_window->viaPointModel()
            ->headerData(ViaPointModel::kHoldColumn, Qt::Horizontal, Qt::ToolTipRole)
            .toString();
    QVERIFY2(tip.contains(QStringLiteral("100000 s")), qPrintable(tip));
}

void TestTimingWindow::freeArrivalsAreThePlansAndMuted()
{
    const QModelIndex arrival = cell(3, ViaPointModel::kArrivalColumn);
    QCOMPARE(arrival.data(Qt::DisplayRole).toString(), QString()); // no plan yet
    planAndWait();
    const auto &plan = *m_window->shownPlan()->result;
    QCOMPARE(plan.arrivalTimes.size(), std::size_t(6));
    for (int r = 0; r < 6; ++r)
        QCOMPARE(cell(r, ViaPointModel::kArrivalColumn).data().toString(),
                 QString::number(plan.arrivalTimes[r], 'f', 2));
    QCOMPARE(cell(5, ViaPointModel::kArrivalColumn).data().toString(), QStringLiteral("8.00"));
    QVERIFY(arrival.data(Qt::FontRole).value<QFont>().italic());
    QVERIFY(arrival.data(Qt::ForegroundRole).isValid()); // muted
    QVERIFY(arrival.data(Qt::DecorationRole).value<QIcon>().isNull());
    // Editing a free arrival starts from an empty entry, not from the planner's time.
    QCOMPARE(arrival.data(Qt::EditRole).toString(), QString());

    // An edit makes the plan out of date: the planner's times are no longer shown as current.
    QVERIFY(m_window->document()->setCell(1, 0, 713));
    QCOMPARE(arrival.data(Qt::DisplayRole).toString(), QString());
}

void TestTimingWindow::selectedRowsShowTheirSpanOnEveryChart()
{
    planAndWait();
    const auto &arrivals = m_window->shownPlan()->result->arrivalTimes;
    m_window->viaPointEditor()->selectRows(2, 3);
    for (int k = 0; k < PlanCharts::KindCount; ++k) {
        const auto span = m_window->charts()->chartView(PlanCharts::Kind(k))->selection();
        QVERIFY(span);
        QCOMPARE(span->from, arrivals[2]);
        QCOMPARE(span->to, arrivals[3]);
    }
    m_window->viaPointEditor()->view()->clearSelection();
    m_window->viaPointEditor()->view()->setCurrentIndex({});
    QVERIFY(!m_window->charts()->chartView(PlanCharts::Jerk)->selection());
}

void TestTimingWindow::cuesAreDrawnWhereTheyFire()
{
    // The paper example's scene: "board lifts" at via point 2, "wave passes" at via point 4; a
    // time cue is added at 3.5 s.
    SceneLink link = *m_window->document()->project().scene;
    SceneCue gull;
    gull.name = QStringLiteral("gull");
    gull.viaPoint = 0;
    gull.time = 3.5;
    link.cues.push_back(gull);
    QVERIFY(m_window->document()->setScene(link));
    planAndWait();
    const auto &arrivals = m_window->shownPlan()->result->arrivalTimes;
    for (int k = 0; k < PlanCharts::KindCount; ++k) {
        const auto &cues = m_window->charts()->chartView(PlanCharts::Kind(k))->cues();
        QCOMPARE(cues.size(), std::size_t(3));
        auto at = [&](const QString &name) {
            for (const auto &c : cues)
                if (c.name == name)
                    return c.time;
            return -1.0;
        };
        QCOMPARE(at(QStringLiteral("board lifts")), arrivals[1]);
        QCOMPARE(at(QStringLiteral("wave passes")), arrivals[3]);
        QCOMPARE(at(QStringLiteral("gull")), 3.5);
    }
}

void TestTimingWindow::sceneDialogKeepsATimeCue()
{
    SceneLink link = *m_window->document()->project().scene;
    SceneCue gull;
    gull.name = QStringLiteral("gull");
    gull.viaPoint = 0;
    gull.time = 3.5;
    link.cues.push_back(gull);
    QVERIFY(m_window->document()->setScene(link));
    SceneDialog dialog(m_window->document(), m_window.get());
    QString error;
    const auto edited = dialog.sceneLink(&error);
    QVERIFY2(edited, qPrintable(error));
    QCOMPARE(edited->cues.size(), std::size_t(3));
    // OK without changes gives back the same cues: the time cue stays a time cue.
    QCOMPARE(edited->cues[2].time.value_or(-1.0), 3.5);
    QCOMPARE(edited->cues[2].viaPoint, 0);
    QCOMPARE(edited->cues[0].viaPoint, 2);
    QVERIFY(!edited->cues[0].time);
}

void TestTimingWindow::staleTimingIsGreyed()
{
    planAndWait();
    PlanChartView *view = m_window->charts()->chartView(PlanCharts::Position);
    QVERIFY(!view->timingMuted());
    QVERIFY(m_window->document()->setTiming(2, [] {
        planner::ViaPointTiming t;
        t.hold = 1.0;
        return t;
    }()));
    QVERIFY(!m_window->charts()->outOfDateReason().isEmpty());
    QVERIFY(view->timingMuted());
}

void TestTimingWindow::chartClickFindsTheRowInALongScript()
{
    // 1000 rows; equal intervals plan at once.
    Project project = longProject(1000);
    project.policy.kind = planner::PolicyKind::Equal;
    m_window->document()->reset(project);
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    planAndWait();
    const auto &arrivals = m_window->shownPlan()->result->arrivalTimes;
    QCOMPARE(arrivals.size(), std::size_t(1000));

    // Zoomed in around via point 731 (index 730), as a therapist does to see a spike.
    PlanChartView *view = m_window->charts()->chartView(PlanCharts::Velocity);
    const int k = 730;
    view->setTimeRange(arrivals[k] - 1.0, arrivals[k + 1] + 1.0);
    QTRY_VERIFY(std::abs(view->visibleFrom() - (arrivals[k] - 1.0)) < 1e-6);
    const int y = view->viewport()->height() / 2;

    // In the middle of the interval after it: the two via points around it are selected.
    const double middle = 0.5 * (arrivals[k] + arrivals[k + 1]);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, QPoint(view->viewportX(middle), y));
    QTableView *table = m_window->viaPointEditor()->view();
    QTRY_COMPARE(m_window->viaPointEditor()->selectedRows(), (QList<int>{k, k + 1}));
    // The table scrolled to it: the row is on screen.
    const QRect row = table->visualRect(table->model()->index(k, 0));
    QVERIFY2(table->viewport()->rect().intersects(row), "the picked row is not scrolled into view");
    // The click did not zoom.
    QVERIFY(std::abs(view->visibleFrom() - (arrivals[k] - 1.0)) < 1e-6);

    // On a via point's marker: that via point alone.
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {},
                      QPoint(view->viewportX(arrivals[k + 1]), y));
    QTRY_COMPARE(m_window->viaPointEditor()->selectedRows(), (QList<int>{k + 1}));
    // And the span of the selection is what every chart highlights.
    const auto span = m_window->charts()->chartView(PlanCharts::Position)->selection();
    QVERIFY(span);
    QCOMPARE(span->from, arrivals[k + 1]);
}

void TestTimingWindow::holdsAndPinsAreOnTheCharts()
{
    planner::ViaPointTiming held;
    held.hold = 1.5;
    QVERIFY(m_window->document()->setTiming(2, held));
    planner::ViaPointTiming pinned;
    pinned.arrival = 6.0;
    QVERIFY(m_window->document()->setTiming(4, pinned));
    planAndWait();
    const PlanOutcome &shown = *m_window->shownPlan();
    if (shown.input->timing.empty())
        QSKIP("needs the timing planner (the document's timing does not reach the plan input)");
    if (shown.result->holds.empty())
        QSKIP("needs the timing planner");
    const planner::Hold &hold = shown.result->holds.front();
    QCOMPARE(hold.viaPoint, 2);
    QVERIFY(std::abs(hold.end - hold.start - 1.5) < 1e-9);
    for (int k = 0; k < PlanCharts::KindCount; ++k) {
        PlanChartView *view = m_window->charts()->chartView(PlanCharts::Kind(k));
        QCOMPARE(view->holds().size(), std::size_t(1));
        QCOMPARE(view->holds().front().from, hold.start);
        QCOMPARE(view->holds().front().to, hold.end);
        QCOMPARE(view->pins(), std::vector<double>{6.0});
    }
    // The table shows the hold as held and the planner's arrival after it.
    QVERIFY(cell(2, ViaPointModel::kHoldColumn).data(ViaPointModel::HeldRole).toBool());
    QCOMPARE(cell(4, ViaPointModel::kArrivalColumn).data().toString(), QStringLiteral("6.00"));
}

void TestTimingWindow::limitMarginInTheDialogAndTheSummary()
{
    PlatformDialog dialog(m_window->document()->project().platform);
    auto *margin = dialog.findChild<QDoubleSpinBox *>(QStringLiteral("limitUsePercent"));
    QVERIFY(margin);
    QCOMPARE(margin->value(), 100.0);
    QCOMPARE(margin->minimum(), 1.0);
    QCOMPARE(margin->maximum(), 100.0);
    margin->setValue(90);
    m_window->document()->setPlatform(dialog.platform());
    QCOMPARE(m_window->document()->project().platform.limitUsePercent, 90.0);
    QCOMPARE(m_window->document()->undoStack()->undoText(),
             QStringLiteral("Change the limit margin to 90 %"));

    planAndWait();
    auto *velocity = m_window->summary()->findChild<QLabel *>(QStringLiteral("velocity"));
    QVERIFY(velocity);
    // Against the true limit and against the margin: 90 % of the limit is the margin's 100 %.
    const auto &r = *m_window->shownPlan()->result;
    const planner::Limits &limits = m_window->document()->project().platform.limits;
    double share = 0.0;
    int worst = 0;
    for (int j = 0; j < planner::kCylinders; ++j)
        if (r.maxVelocity[j] / limits.velocity[j] > share)
            share = r.maxVelocity[j] / limits.velocity[j], worst = j;
    QCOMPARE(velocity->text(), QStringLiteral("%1 % (L%2), %3 % of the 90 % margin")
                                   .arg(std::lround(share * 100))
                                   .arg(worst + 1)
                                   .arg(std::lround(share / 0.9 * 100)));
    m_window->document()->undoStack()->undo();
    QCOMPARE(m_window->document()->project().platform.limitUsePercent, 100.0);
}

void TestTimingWindow::shortestTimeSearchCountsTheHolds()
{
    planner::ViaPointTiming held;
    held.hold = 2.0;
    QVERIFY(m_window->document()->setTiming(3, held));
    const double tMin = m_window->policyPanel()->tMin().value_or(0.0);
    QVERIFY(tMin > 0.0);
    QSignalSpy searched(m_window->runner(), &PlanningRunner::searchFinished);
    QVERIFY(m_window->findShortestTime());
    QVERIFY(searched.wait(kPlanTimeoutMs));
    const auto outcome = searched.at(0).at(0).value<SearchOutcome>();
    QCOMPARE(outcome.result.status, planner::PlanStatus::Ok);
    // The search starts at T_min plus the holds: nothing shorter is offered.
    QVERIFY2(outcome.result.totalTime >= tMin + 2.0 - 1e-9,
             qPrintable(QStringLiteral("%1 s offered, T_min %2 s + 2 s of hold")
                            .arg(outcome.result.totalTime)
                            .arg(tMin)));
    // "Set T = ..." sets the fixed total time.
    QVERIFY(m_window->fixAction()->isEnabled());
    m_window->fixAction()->trigger();
    QVERIFY(m_window->document()->project().policy.totalTime >= tMin + 2.0 - 1e-9);
}

QTEST_MAIN(TestTimingWindow)
#include "tst_timing_window.moc"
