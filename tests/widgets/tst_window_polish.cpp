// What a user notices around the window's edges: the summary's near-limit verdict and the ratio
// note, Save As by its key, keyboard-only use (the tab chain, a visible focus, every action in a
// menu), the toolbar staying put, the first-start size, the scene dialog's OK, chart zoom and
// pan, and the platform, boundary and preferences dialogs.
#include "boundary_dialog.h"
#include "model/document.h"
#include "model/project.h"
#include "preferences_dialog.h"
#include "scene_dialog.h"
#include "widgets/main_window.h"
#include "widgets/plan_charts.h"
#include "widgets/platform_dialog.h"
#include "widgets/summary_strip.h"
#include "widgets/via_point_editor.h"
#include "window_fixture.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLayout>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QValueAxis>

#include <functional>

using namespace bs;
using namespace bs::widgets;
using testing_support::kPaper;
using testing_support::kPlanTimeoutMs;
using testing_support::whenModal;

namespace {

void press(QWidget *dialog, QDialogButtonBox::StandardButton which)
{
    auto *box = dialog->findChild<QDialogButtonBox *>();
    QVERIFY(box);
    box->button(which)->click();
}

//! A finished plan of the paper example (Table 3, T = 8 s), for the summary strip.
struct Planned
{
    planner::PlanInput input;
    planner::PlanResult result;
};

Planned planPaper()
{
    QString error;
    const std::optional<Project> project = loadProject(kPaper, &error);
    if (!project)
        qFatal("%s", qPrintable(error));
    const std::optional<planner::PlanInput> input = toPlanInput(*project, kPaper, &error);
    if (!input)
        qFatal("%s", qPrintable(error));
    return {*input, planner::plan(*input)};
}

QChartView *chartView(PlanCharts *charts, PlanCharts::Kind kind)
{
    for (QChartView *view : charts->findChildren<QChartView *>())
        if (view->chart() == charts->chart(kind))
            return view;
    return nullptr;
}

} // namespace

class TestWindowPolish : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();

    void nearALimitIsAWarningNamingTheCylinder();
    void ratioAboveTheBaselineSaysWhy();
    void minSpeedPlanAboveTheBaselineSaysWhy();
    void summaryTitlesAreNotPaleAndJerkHasItsUnit();
    void summaryValuesAreNeverCutOff();
    void saveAsHasItsKey();
    void tabLeavesTheTableAndReachesTheCharts();
    void chartsShowTheirFocus();
    void everyActionIsInAMenuWithAMnemonic();
    void windowMnemonicsDoNotShadowTheMenus();
    void toolbarButtonsStayPutWhenTheUndoTextChanges();
    void firstStartFitsTheScreen();
    void sceneDialogRefusesAnUnreadableFile();
    void chartZoomAndPan();
    void platformDialogIsOneUndoStep();
    void boundaryDialogIsOneUndoStepAndCancelChangesNothing();
    void preferencesDialogRoundTrips();

private:
    std::unique_ptr<MainWindow> m_window;
};

void TestWindowPolish::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true); // QSettings go to a test location
}

void TestWindowPolish::init()
{
    m_window = std::make_unique<MainWindow>();
    m_window->setAutoReplan(false);
    QString error;
    QVERIFY2(m_window->openFile(kPaper, &error), qPrintable(error));
}

void TestWindowPolish::cleanup()
{
    m_window->document()->undoStack()->setClean(); // no "save changes?" at close
    m_window.reset();
}

void TestWindowPolish::nearALimitIsAWarningNamingTheCylinder()
{
    Planned p = planPaper();
    QCOMPARE(p.result.status, planner::PlanStatus::Ok);
    SummaryStrip strip;
    auto *verdict = strip.findChild<QLabel *>(QStringLiteral("verdict"));
    QVERIFY(verdict);
    const double limit = p.input.limits.velocity[2];
    const double below = SummaryStrip::kNearLimitShare - 0.01,
                 above = SummaryStrip::kNearLimitShare + 0.01;

    p.result.maxVelocity.fill(0.5 * limit);
    p.result.maxVelocity[2] = below * limit;
    strip.showResult(p.result, p.input);
    QCOMPARE(strip.verdict(), QStringLiteral("\u2714 Feasible"));
    const QString feasibleStyle = verdict->styleSheet();
    // Out of date, the green goes with the rest to grey; back when the plan is current again.
    QVERIFY(!feasibleStyle.isEmpty());
    strip.setOutOfDate(true);
    QVERIFY(verdict->styleSheet().isEmpty());
    QVERIFY(!verdict->isEnabled());
    strip.setOutOfDate(false);
    QCOMPARE(verdict->styleSheet(), feasibleStyle);

    // 96 % of cylinder 3's velocity limit: feasible, but a warning that names it.
    p.result.maxVelocity[2] = above * limit;
    strip.showResult(p.result, p.input);
    QVERIFY2(strip.verdict().contains(QStringLiteral("|v|")) &&
                 strip.verdict().contains(QStringLiteral("L3")),
             qPrintable(strip.verdict()));
    QVERIFY(verdict->styleSheet() != feasibleStyle);
    QVERIFY2(verdict->toolTip().contains(QStringLiteral("cylinder 3")) &&
                 verdict->toolTip().contains(QStringLiteral("velocity")),
             qPrintable(verdict->toolTip()));
    auto *velocity = strip.findChild<QLabel *>(QStringLiteral("velocity"));
    QVERIFY(!velocity->styleSheet().isEmpty()); // the field is marked too

    // At 100 % of cylinder 5's acceleration limit (and the velocity back to 50 %).
    p.result.maxVelocity.fill(0.5 * limit);
    p.result.maxAcceleration.fill(0.1 * p.input.limits.acceleration[0]);
    p.result.maxAcceleration[4] = p.input.limits.acceleration[4];
    strip.showResult(p.result, p.input);
    QVERIFY2(strip.verdict().contains(QStringLiteral("|a|")) &&
                 strip.verdict().contains(QStringLiteral("L5")),
             qPrintable(strip.verdict()));
    QVERIFY(velocity->styleSheet().isEmpty());

    // An infeasible plan stays infeasible, whatever its shares.
    p.result.status = planner::PlanStatus::Infeasible;
    strip.showResult(p.result, p.input);
    QCOMPARE(strip.verdict(), QStringLiteral("\u2716 Infeasible"));
}

void TestWindowPolish::ratioAboveTheBaselineSaysWhy()
{
    Planned p = planPaper();
    SummaryStrip strip;
    auto *ratio = strip.findChild<QLabel *>(QStringLiteral("ratio"));
    QVERIFY(ratio);
    strip.showResult(p.result, p.input);
    QVERIFY2(!ratio->text().contains(u'('), qPrintable(ratio->text())); // 68 %: nothing to say
    const QString plainTip = ratio->toolTip();

    // min_speed with binding interval caps: more jerk than the equal baseline.
    p.result.policy = planner::PolicyKind::MinSpeed;
    p.result.jerk = 1.25 * p.result.baselineJerk;
    strip.showResult(p.result, p.input);
    QVERIFY2(ratio->text().startsWith(QStringLiteral("125.0 %")) &&
                 ratio->text().contains(QStringLiteral("caps")),
             qPrintable(ratio->text()));
    QVERIFY2(ratio->toolTip() != plainTip && ratio->toolTip().contains(QStringLiteral("eq. 21")),
             qPrintable(ratio->toolTip()));

    // The next ordinary plan drops the note.
    p.result.jerk = 0.5 * p.result.baselineJerk;
    strip.showResult(p.result, p.input);
    QCOMPARE(ratio->text(), QStringLiteral("50.0 %"));
    QCOMPARE(ratio->toolTip(), plainTip);
}

void TestWindowPolish::minSpeedPlanAboveTheBaselineSaysWhy()
{
    // The surf example under min_speed: its interval caps bind, the jerk is about 2.5x the
    // equal baseline's.
    QString error;
    QVERIFY2(m_window->openFile(QStringLiteral(BS_SOURCE_DIR "/assets/examples/surf-waves.json"),
                                &error),
             qPrintable(error));
    planner::TimePolicy policy = m_window->document()->project().policy;
    policy.kind = planner::PolicyKind::MinSpeed;
    m_window->document()->setTimePolicy(policy);
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    QVERIFY(shown.wait(kPlanTimeoutMs));
    QVERIFY(m_window->shownPlan());
    const planner::PlanResult &r = *m_window->shownPlan()->result;
    QVERIFY2(r.jerk > r.baselineJerk, "the example no longer shows the case");
    auto *ratio = m_window->summary()->findChild<QLabel *>(QStringLiteral("ratio"));
    QVERIFY2(ratio->text().contains(QStringLiteral("interval caps bind")),
             qPrintable(ratio->text()));
}

void TestWindowPolish::summaryTitlesAreNotPaleAndJerkHasItsUnit()
{
    SummaryStrip strip;
    bool jerkTitle = false;
    for (QLabel *label : strip.findChildren<QLabel *>()) {
        QVERIFY2(label->isEnabled(), qPrintable(label->text())); // disabled labels are pale
        jerkTitle = jerkTitle || label->text() == QStringLiteral("Jerk [mm\u00b2/s\u2075]");
    }
    QVERIFY(jerkTitle);
}

void TestWindowPolish::summaryValuesAreNeverCutOff()
{
    Planned p = planPaper();
    p.result.maxAcceleration[4] = p.input.limits.acceleration[4]; // the long near-limit verdict
    SummaryStrip strip;
    strip.showResult(p.result, p.input);
    auto allShown = [&strip] {
        for (QLabel *label : strip.findChildren<QLabel *>())
            if (label->width() < label->sizeHint().width())
                return false;
        return true;
    };
    // As wide as the right-hand side of a 1600 px window: one row of fields.
    strip.resize(1000, strip.sizeHint().height());
    strip.show();
    QVERIFY(QTest::qWaitForWindowExposed(&strip));
    QTRY_VERIFY(allShown());
    const int oneRow = strip.findChild<QLabel *>(QStringLiteral("verdict"))->y();
    QCOMPARE(strip.findChild<QLabel *>(QStringLiteral("total"))->y(), oneRow);
    // As narrow as the right-hand side at 1024 px: two rows, nothing cut off.
    QVERIFY(strip.minimumWidth() <= 560);
    strip.resize(560, strip.heightForWidth(560) > 0 ? strip.heightForWidth(560) : 120);
    QTRY_VERIFY(strip.findChild<QLabel *>(QStringLiteral("verdict"))->y() > oneRow);
    strip.resize(560, strip.sizeHint().height());
    QTRY_VERIFY(allShown());
}

void TestWindowPolish::saveAsHasItsKey()
{
    auto *saveAs = m_window->findChild<QAction *>(QStringLiteral("saveAsAction"));
    QVERIFY(saveAs);
    // The menu shows the key.
    QVERIFY(saveAs->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)) ||
            !QKeySequence::keyBindings(QKeySequence::SaveAs).isEmpty());
    QVERIFY(!saveAs->shortcut().isEmpty());

    m_window->show();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
    QSignalSpy triggered(saveAs, &QAction::triggered);
    bool dialogShown = false;
    whenModal([&](QWidget *dialog) {
        dialogShown = true;
        dialog->close(); // the file dialog: cancelled
    });
    QTest::keyClick(m_window.get(), Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(triggered.count(), 1);
    QVERIFY(dialogShown);
}

void TestWindowPolish::tabLeavesTheTableAndReachesTheCharts()
{
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
    QTableView *table = m_window->viaPointEditor()->view();
    table->setFocus();
    table->setCurrentIndex(table->model()->index(0, 0));
    QTRY_VERIFY(table->hasFocus());

    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QVERIFY2(!table->hasFocus(), "Tab stayed in the via-point table");

    // Round the whole chain: back to the table, through the four charts, never stuck.
    QList<QWidget *> chain;
    for (int i = 0; i < 200 && QApplication::focusWidget() != table; ++i) {
        QWidget *focus = QApplication::focusWidget();
        QVERIFY(focus && focus->isVisible());
        chain << focus;
        QTest::keyClick(focus, Qt::Key_Tab);
    }
    QCOMPARE(QApplication::focusWidget(), table);
    for (auto kind :
         {PlanCharts::Position, PlanCharts::Velocity, PlanCharts::Acceleration, PlanCharts::Jerk})
        QVERIFY(chain.contains(chartView(m_window->charts(), kind)));
}

void TestWindowPolish::chartsShowTheirFocus()
{
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
    QChartView *view = chartView(m_window->charts(), PlanCharts::Velocity);
    QVERIFY(view);
    QVERIFY(view->focusPolicy() & Qt::TabFocus);
    const QColor highlight = view->palette().color(QPalette::Highlight);
    auto framed = [&] {
        const QImage image = view->viewport()->grab().toImage();
        // The left edge, half-way down: the frame in the highlight colour, or the background.
        const QColor c = image.pixelColor(1, image.height() / 2);
        return qAbs(c.red() - highlight.red()) < 30 && qAbs(c.green() - highlight.green()) < 30 &&
               qAbs(c.blue() - highlight.blue()) < 30;
    };
    m_window->viaPointEditor()->view()->setFocus();
    QTRY_VERIFY(!view->hasFocus());
    QVERIFY(!framed());
    view->setFocus(Qt::TabFocusReason);
    QTRY_VERIFY(view->hasFocus());
    QVERIFY(framed());
}

void TestWindowPolish::everyActionIsInAMenuWithAMnemonic()
{
    QSet<QAction *> inMenus;
    std::function<void(QMenu *)> collect = [&](QMenu *menu) {
        QSet<QChar> mnemonics;
        for (QAction *a : menu->actions()) {
            inMenus.insert(a);
            if (a->menu())
                collect(a->menu());
        }
    };
    QSet<QChar> top;
    // Alt+E is the Edit menu, not the platform's Edit button (an ambiguous key opens neither).
    auto *editButton = m_window->findChild<QPushButton *>(QStringLiteral("editPlatformButton"));
    QVERIFY(editButton);
    const qsizetype buttonAmp = editButton->text().indexOf(u'&');
    QVERIFY(buttonAmp >= 0);
    top.insert(editButton->text().at(buttonAmp + 1).toLower());
    for (QAction *a : m_window->menuBar()->actions()) {
        const QString text = a->text();
        const qsizetype amp = text.indexOf(u'&');
        QVERIFY2(amp >= 0 && amp + 1 < text.size(), qPrintable(text));
        const QChar key = text.at(amp + 1).toLower();
        QVERIFY2(!top.contains(key), qPrintable(text));
        top.insert(key);
        QVERIFY(a->menu());
        collect(a->menu());
        if (a->menu()->title() == QStringLiteral("&View")) {
            for (QAction *v : a->menu()->actions())
                QVERIFY2(v->text() != QStringLiteral("Main"), "a View item called \"Main\"");
        }
    }
    auto *bar = m_window->findChild<QToolBar *>(QStringLiteral("mainToolBar"));
    QVERIFY(bar);
    QVERIFY(inMenus.contains(bar->toggleViewAction()));
    QCOMPARE(bar->toggleViewAction()->text(), QStringLiteral("&Toolbar"));
    for (QAction *a : bar->actions())
        QVERIFY2(a->isSeparator() || inMenus.contains(a), qPrintable(a->text()));
    // The window's own actions in the Edit menu: a mnemonic each, none twice.
    for (const char *name : {"platformAction", "boundaryAction", "preferencesAction"})
        QVERIFY(inMenus.contains(m_window->findChild<QAction *>(QLatin1String(name))));
    QSet<QChar> edit;
    for (QAction *a :
         {m_window->findChild<QAction *>(QStringLiteral("platformAction")),
          m_window->findChild<QAction *>(QStringLiteral("boundaryAction")), m_window->sceneAction(),
          m_window->findChild<QAction *>(QStringLiteral("preferencesAction"))}) {
        const qsizetype amp = a->text().indexOf(u'&');
        QVERIFY2(amp >= 0, qPrintable(a->text()));
        const QChar key = a->text().at(amp + 1).toLower();
        QVERIFY2(!edit.contains(key), qPrintable(a->text()));
        edit.insert(key);
    }
}

void TestWindowPolish::windowMnemonicsDoNotShadowTheMenus()
{
    // Alt+letter of a label or a button in the window that is also a menu's opens neither (the
    // key is ambiguous): the menus keep their letters.
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    auto mnemonic = [](const QString &text) -> QChar {
        for (qsizetype i = 0; i + 1 < text.size(); ++i) {
            if (text.at(i) == u'&' && text.at(i + 1) != u'&')
                return text.at(i + 1).toLower();
            if (text.at(i) == u'&')
                ++i;
        }
        return {};
    };
    QSet<QChar> menus;
    for (QAction *a : m_window->menuBar()->actions())
        menus.insert(mnemonic(a->text()));
    QWidget *central = m_window->centralWidget();
    for (QWidget *w : central->findChildren<QWidget *>()) {
        if (!w->isVisible())
            continue;
        QString text;
        if (auto *label = qobject_cast<QLabel *>(w); label && label->buddy())
            text = label->text();
        else if (auto *button = qobject_cast<QAbstractButton *>(w))
            text = button->text();
        const QChar key = mnemonic(text);
        QVERIFY2(key.isNull() || !menus.contains(key), qPrintable(text));
    }
}

void TestWindowPolish::toolbarButtonsStayPutWhenTheUndoTextChanges()
{
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    auto *bar = m_window->findChild<QToolBar *>(QStringLiteral("mainToolBar"));
    QWidget *planButton = bar->widgetForAction(m_window->planAction());
    QVERIFY(planButton);
    QCoreApplication::processEvents();
    const int x = planButton->mapTo(m_window.get(), QPoint(0, 0)).x();
    // An edit with a long undo text ("Undo Change the start and end conditions", ...).
    planner::Boundary boundary = m_window->document()->project().boundary;
    boundary.startVelocity[0] += 1.0;
    m_window->document()->setBoundary(boundary);
    QVERIFY(!m_window->document()->undoStack()->undoText().isEmpty());
    QCoreApplication::processEvents();
    QTRY_COMPARE(planButton->mapTo(m_window.get(), QPoint(0, 0)).x(), x);
}

void TestWindowPolish::firstStartFitsTheScreen()
{
    // No saved geometry (test settings): the first start fits the screen's free area.
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QRect free = window.screen()->availableGeometry();
    // 1600x1000 where it fits, else 90 % of the free area (never below the window's minimum,
    // which decides the width on the 800x800 offscreen screen).
    const QSize bounded = QSize(1600, 1000).boundedTo(free.size() * 0.9);
    QVERIFY(window.layout()->minimumSize().height() < bounded.height());
    QCOMPARE(window.height(), bounded.height());
    QVERIFY(window.width() <= qMax(bounded.width(), window.layout()->minimumSize().width() + 40));
    // The window's minimum fits a 1024x700 screen with a title bar and a panel (about 60 px), so
    // that the status bar is on it.
    QVERIFY2(window.layout()->minimumSize().width() <= 1024 &&
                 window.layout()->minimumSize().height() <= 640,
             qPrintable(QStringLiteral("minimum %1x%2")
                            .arg(window.layout()->minimumSize().width())
                            .arg(window.layout()->minimumSize().height())));
    window.document()->undoStack()->setClean();
}

void TestWindowPolish::sceneDialogRefusesAnUnreadableFile()
{
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("broken.gltf"));
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{ this is not glTF");
    file.close();

    SceneDialog dialog(m_window->document());
    dialog.show();
    QPushButton *ok = dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
    QVERIFY(ok->isEnabled()); // the paper example links no scene: OK keeps it so
    QVERIFY(!dialog.setScenePath(bad));
    QVERIFY(!ok->isEnabled());
    QVERIFY(!dialog.errorText().isEmpty());
    QCOMPARE(ok->toolTip(), dialog.errorText());
    bool shown = false;
    for (QLabel *label : dialog.findChildren<QLabel *>())
        shown = shown || (label->isVisible() && label->text() == dialog.errorText());
    QVERIFY2(shown, "the reason is not shown in the dialog");

    // The label underlines its mnemonic (a buddy), it does not show a literal '&'.
    QLabel *fileLabel = nullptr;
    for (QLabel *label : dialog.findChildren<QLabel *>())
        if (label->text() == QStringLiteral("Scene &file:"))
            fileLabel = label;
    QVERIFY(fileLabel);
    QVERIFY(qobject_cast<QLineEdit *>(fileLabel->buddy()));

    // No file again: OK is back.
    dialog.removeSceneLink();
    QVERIFY(ok->isEnabled());
    QVERIFY(dialog.errorText().isEmpty());
}

void TestWindowPolish::chartZoomAndPan()
{
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    QVERIFY(m_window->plan());
    QVERIFY(shown.wait(kPlanTimeoutMs));
    PlanCharts *charts = m_window->charts();
    const auto whole = charts->visibleRange();
    QCOMPARE(whole.first, 0.0);
    QVERIFY(qAbs(whole.second - 8.0) < 1e-9);
    QChartView *view = chartView(charts, PlanCharts::Velocity);
    const QRectF area = view->chart()->plotArea();
    QWidget *viewport = view->viewport();

    // Rubber band from 25 % to 50 % of the plot's width: about 2-4 s in all four charts.
    const int y = static_cast<int>(area.center().y());
    const QPoint from(static_cast<int>(area.left() + 0.25 * area.width()), y);
    const QPoint to(static_cast<int>(area.left() + 0.5 * area.width()), y);
    QTest::mousePress(viewport, Qt::LeftButton, {}, from);
    QTest::mouseMove(viewport, QPoint(from.x() + 10, y));
    QTest::mouseMove(viewport, to);
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, to);
    auto zoomed = charts->visibleRange();
    QVERIFY2(qAbs(zoomed.first - 2.0) < 0.1 && qAbs(zoomed.second - 4.0) < 0.1,
             qPrintable(QStringLiteral("%1-%2").arg(zoomed.first).arg(zoomed.second)));
    auto *jerkTime = qobject_cast<QValueAxis *>(
        charts->chart(PlanCharts::Jerk)->axes(Qt::Horizontal).constFirst());
    QVERIFY(qAbs(jerkTime->min() - zoomed.first) < 1e-9);

    // Keyboard pan: Right moves the window 10 % later, keeping its span.
    view->setFocus();
    QTest::keyClick(view, Qt::Key_Right);
    const auto panned = charts->visibleRange();
    QVERIFY(qAbs((panned.second - panned.first) - (zoomed.second - zoomed.first)) < 1e-6);
    QVERIFY(qAbs(panned.first - zoomed.first - 0.1 * (zoomed.second - zoomed.first)) < 1e-6);

    // Wheel: one step in zooms 1.25x about the cursor.
    const QPointF centre = area.center();
    QWheelEvent wheel(centre, view->mapToGlobal(centre.toPoint()), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(viewport, &wheel);
    const auto wheeled = charts->visibleRange();
    QVERIFY(qAbs((wheeled.second - wheeled.first) * 1.25 - (panned.second - panned.first)) < 1e-6);

    // Reset: the whole motion again.
    m_window->charts()->resetZoom();
    QCOMPARE(charts->visibleRange(), whole);
    // Home in a chart does the same.
    QTest::mousePress(viewport, Qt::LeftButton, {}, from);
    QTest::mouseMove(viewport, to);
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, to);
    QVERIFY(charts->visibleRange() != whole);
    QTest::keyClick(view, Qt::Key_Home);
    QCOMPARE(charts->visibleRange(), whole);
}

void TestWindowPolish::platformDialogIsOneUndoStep()
{
    Document *doc = m_window->document();
    QUndoStack *stack = doc->undoStack();
    const int steps = stack->count();
    const planner::Limits before = doc->project().platform.limits;
    QCOMPARE(before.velocity[0], 100.0);
    auto *action = m_window->findChild<QAction *>(QStringLiteral("platformAction"));
    QVERIFY(action);

    // Cancel changes nothing.
    whenModal([](QWidget *dialog) {
        dialog->findChild<QDoubleSpinBox *>(QStringLiteral("velocityLimit"))->setValue(50.0);
        press(dialog, QDialogButtonBox::Cancel);
    });
    action->trigger();
    QCOMPARE(stack->count(), steps);
    QCOMPARE(doc->project().platform.limits.velocity, before.velocity);

    // OK: the velocity and acceleration limits in one step, undone in one step.
    whenModal([](QWidget *dialog) {
        dialog->findChild<QDoubleSpinBox *>(QStringLiteral("velocityLimit"))->setValue(50.0);
        dialog->findChild<QDoubleSpinBox *>(QStringLiteral("accelerationLimit"))->setValue(300.0);
        press(dialog, QDialogButtonBox::Ok);
    });
    action->trigger();
    QCOMPARE(stack->count(), steps + 1);
    for (int j = 0; j < planner::kCylinders; ++j) {
        QCOMPARE(doc->project().platform.limits.velocity[j], 50.0);
        QCOMPARE(doc->project().platform.limits.acceleration[j], 300.0);
    }
    stack->undo();
    QCOMPARE(doc->project().platform.limits.velocity, before.velocity);
    QCOMPARE(doc->project().platform.limits.acceleration, before.acceleration);

    // OK without a change adds no step.
    whenModal([](QWidget *dialog) { press(dialog, QDialogButtonBox::Ok); });
    action->trigger();
    QCOMPARE(stack->index(), steps);
}

void TestWindowPolish::boundaryDialogIsOneUndoStepAndCancelChangesNothing()
{
    Document *doc = m_window->document();
    QUndoStack *stack = doc->undoStack();
    const int steps = stack->count();
    const planner::Boundary before = doc->project().boundary;
    auto *action = m_window->findChild<QAction *>(QStringLiteral("boundaryAction"));
    QVERIFY(action);

    auto edit = [](QWidget *dialog) {
        auto *table = dialog->findChild<QTableWidget *>();
        table->item(0, 2)->setData(Qt::EditRole, 12.5); // start velocity of cylinder 3
        table->item(3, 5)->setData(Qt::EditRole, -4.0); // end acceleration of cylinder 6
    };
    whenModal([&](QWidget *dialog) {
        edit(dialog);
        press(dialog, QDialogButtonBox::Cancel);
    });
    action->trigger();
    QCOMPARE(stack->count(), steps);
    QCOMPARE(doc->project().boundary.startVelocity, before.startVelocity);
    QCOMPARE(doc->project().boundary.endAcceleration, before.endAcceleration);

    whenModal([&](QWidget *dialog) {
        edit(dialog);
        press(dialog, QDialogButtonBox::Ok);
    });
    action->trigger();
    QCOMPARE(stack->count(), steps + 1);
    QCOMPARE(doc->project().boundary.startVelocity[2], 12.5);
    QCOMPARE(doc->project().boundary.endAcceleration[5], -4.0);
    QCOMPARE(doc->project().boundary.startVelocity[0], before.startVelocity[0]);
    stack->undo();
    QCOMPARE(doc->project().boundary.startVelocity, before.startVelocity);
    QCOMPARE(doc->project().boundary.endAcceleration, before.endAcceleration);
}

void TestWindowPolish::preferencesDialogRoundTrips()
{
    Preferences start;
    start.autoReplan = false;
    start.autoReplanDelayMs = 700;
    start.csvStep = 0.05;
    start.save();
    m_window->document()->undoStack()->setClean();
    m_window = std::make_unique<MainWindow>(); // reads the preferences
    auto *action = m_window->findChild<QAction *>(QStringLiteral("preferencesAction"));
    QVERIFY(action);

    // Cancel changes nothing (neither the settings nor the window).
    whenModal([](QWidget *dialog) {
        dialog->findChild<QCheckBox *>()->setChecked(true);
        press(dialog, QDialogButtonBox::Cancel);
    });
    action->trigger();
    QCOMPARE(Preferences::load().autoReplan, false);
    QCOMPARE(Preferences::load().autoReplanDelayMs, 700);

    // What the dialog shows is what was saved; OK saves what it shows.
    PreferencesDialog dialog(Preferences::load());
    const Preferences shown = dialog.preferences();
    QCOMPARE(shown.autoReplan, false);
    QCOMPARE(shown.autoReplanDelayMs, 700);
    QCOMPARE(shown.csvStep, 0.05);
    whenModal([](QWidget *d) {
        d->findChild<QCheckBox *>()->setChecked(true);
        press(d, QDialogButtonBox::Ok);
    });
    action->trigger();
    const Preferences saved = Preferences::load();
    QCOMPARE(saved.autoReplan, true);
    QCOMPARE(saved.autoReplanDelayMs, 700);
    QCOMPARE(saved.csvStep, 0.05);
    m_window->setAutoReplan(false);
}

QTEST_MAIN(TestWindowPolish)
#include "tst_window_polish.moc"
