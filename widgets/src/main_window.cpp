#include "widgets/main_window.h"

#include "gui_handover.h"

#include "autosaver.h"
#include "boundary_dialog.h"
#include "disk_watcher.h"
#include "export_dialog.h"
#include "model/curves_csv.h"
#include "model/document.h"
#include "model/messages.h"
#include "model/motion_file.h"
#include "model/scene_link.h"
#include "model/session_input.h"
#include "model/time_rounding.h"
#include "model/via_point_model.h"
#include "preferences_dialog.h"
#include "recovery_dialog.h"
#include "scene_dialog.h"
#include "widgets/assess_dialog.h"
#include "widgets/plan_charts.h"
#include "widgets/platform_dialog.h"
#include "widgets/platform_view.h"
#include "widgets/playback_clock.h"
#include "widgets/recording_import_dialog.h"
#include "widgets/segment_form.h"
#include "widgets/session_timeline.h"
#include "widgets/summary_strip.h"
#include "widgets/time_policy_panel.h"
#include "widgets/transport_bar.h"
#include "widgets/via_point_editor.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QJsonObject>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QShortcut>
#include <QSplitter>
#include <QStatusBar>
#include <QTableView>
#include <QThread>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#include <cmath>

namespace bs::widgets {

namespace {

constexpr int kMaxRecentFiles = 8;
//! The pose track's largest step (100 samples a second, as a motion file's rate) [s], and its
//! most samples (a longer motion is followed at a coarser step).
constexpr double kPoseTrackStep = 0.01;
constexpr double kMaxPoseTrackSamples = 200000;
//! The narrowest screen [px] on which the 3D view's dock is open at first start.
constexpr int kWideScreen = 1400;
const QString kRecentKey = QStringLiteral("recentFiles");

QString number(double v, int decimals)
{
    return QString::number(v, 'f', decimals);
}

} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_document(new Document(this))
    , m_model(new ViaPointModel(m_document, this))
    , m_runner(new PlanningRunner(this))
    , m_preferences(std::make_unique<Preferences>(Preferences::load()))
{
    m_replanTimer = new QTimer(this);
    m_replanTimer->setSingleShot(true);
    m_replanTimer->setInterval(m_preferences->autoReplanDelayMs);
    connect(m_replanTimer, &QTimer::timeout, this, [this] { plan(); });
    m_clock = new PlaybackClock(this);
    m_diskWatcher = new DiskWatcher(this);
    m_autosaver = new Autosaver(m_document, m_diskWatcher, this);
    m_autosaver->setDelayMs(m_preferences->autosaveDelayMs);
    connect(m_autosaver, &Autosaver::written, this, [this](bool ok, const QString &message) {
        if (!ok) // said once until a write succeeds again
            statusBar()->showMessage(tr("Autosave failed: %1").arg(message));
        emit autosaved(ok, message);
    });
    connect(m_diskWatcher, &DiskWatcher::changedOnDisk, this, &MainWindow::onChangedOnDisk);

    buildActions();
    buildLayout();
    buildMenus();

    connect(m_document, &Document::changed, this, &MainWindow::onDocumentChanged);
    connect(m_document, &Document::cleanChanged, this,
            [this](bool clean) { setWindowModified(!clean); });
    connect(m_document, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::platformChanged, this, &MainWindow::updatePlatformSummary);
    connect(m_document, &Document::sceneChanged, this, &MainWindow::updateSceneSummary);
    connect(m_document, &Document::sceneChanged, this, &MainWindow::updatePlatformView);
    connect(m_document, &Document::cuesRemoved, this, [this](const QStringList &names) {
        statusBar()->showMessage(tr("Removed the scene cues of the deleted via points: %1")
                                     .arg(names.join(QStringLiteral(", "))),
                                 8000);
    });
    connect(m_document, &Document::cuesRestored, this, [this](const QStringList &names) {
        statusBar()->showMessage(
            tr("The scene cues are back: %1").arg(names.join(QStringLiteral(", "))), 8000);
    });
    // The scene file may change or go away while the window is in the background.
    connect(qApp, &QGuiApplication::applicationStateChanged, this,
            [this](Qt::ApplicationState state) {
                if (state == Qt::ApplicationActive)
                    updateSceneSummary();
            });
    connect(m_model, &ViaPointModel::reachChanged, this, &MainWindow::updatePlatformSummary);
    connect(m_runner, &PlanningRunner::progress, this, &MainWindow::onProgress);
    connect(m_runner, &PlanningRunner::finished, this, &MainWindow::onFinished);
    connect(m_runner, &PlanningRunner::searchFinished, this, &MainWindow::onSearchFinished);
    connect(m_runner, &PlanningRunner::started, this, [this] {
        m_progress->setValue(0); // a new run starts from nothing, also when it replaces one
        m_charts->showPlanningStarted();
        m_statusLabel->setText(m_runner->isSearching()
                                   ? tr("Searching for the shortest feasible time\u2026")
                                   : tr("Planning\u2026"));
    });
    connect(m_runner, &PlanningRunner::runningChanged, this, [this](bool running) {
        m_cancelAction->setEnabled(running);
        m_progress->setVisible(running);
    });
    connect(m_policy, &TimePolicyPanel::blockedChanged, this, [this](bool blocked) {
        m_planAction->setEnabled(!blocked);
        if (blocked)
            m_replanTimer->stop();
    });
    connect(m_editor, &ViaPointEditor::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 8000); });
    // Table and charts are linked: selected rows show their time span on every chart, a click on
    // a chart selects the via point (or interval) under it and scrolls the table there.
    connect(m_editor, &ViaPointEditor::selectedRowsChanged, m_charts,
            &PlanCharts::setSelectedViaPoints);
    // The chart keeps the focus (Space plays, Alt+arrows step, arrows pan); Tab goes on to the
    // table, where the rows are selected.
    connect(m_charts, &PlanCharts::viaPointsPicked, this,
            [this](int first, int last) { m_editor->selectRows(first, last); });
    connect(m_document, &Document::sceneChanged, this, &MainWindow::updateChartCues);
    connect(m_timeline, &SessionTimeline::currentSegmentChanged, this,
            &MainWindow::onSegmentSelected);
    connect(m_timeline, &SessionTimeline::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, 8000); });
    connect(m_document, &Document::segmentsChanged, this, &MainWindow::updateSessionPanels);
    connect(m_document, &Document::segmentChanged, this, [this](int index) {
        if (index == m_timeline->currentSegment())
            updateSessionPanels(); // a kind may have changed
    });

    readSettings();
    newFromPreset(presetNames().value(0, QStringLiteral("g-balance")));
}

MainWindow::~MainWindow()
{
    if (m_trackCancel)
        m_trackCancel->store(true); // a pose track still being computed is no longer wanted
}

void MainWindow::buildActions()
{
    auto make = [this](const QString &text, const QKeySequence &key = {},
                       QStyle::StandardPixmap icon = QStyle::SP_CustomBase) {
        auto *action = new QAction(text, this);
        if (!key.isEmpty())
            action->setShortcut(key);
        if (icon != QStyle::SP_CustomBase)
            action->setIcon(style()->standardIcon(icon));
        return action;
    };
    m_openAction = make(tr("&Open\u2026"), QKeySequence::Open, QStyle::SP_DialogOpenButton);
    m_saveAction = make(tr("&Save"), QKeySequence::Save, QStyle::SP_DialogSaveButton);
    m_saveAsAction = make(tr("Save &as\u2026"));
    m_saveAsAction->setObjectName(QStringLiteral("saveAsAction"));
    // The platform's Save As keys where it has some (none on X11 desktops other than KDE, nor on
    // Windows), else the documented Ctrl+Shift+S.
    const QList<QKeySequence> saveAsKeys = QKeySequence::keyBindings(QKeySequence::SaveAs);
    m_saveAsAction->setShortcuts(
        saveAsKeys.isEmpty() ? QList<QKeySequence>{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)}
                             : saveAsKeys);
    m_importAction =
        make(tr("&Import via points from CSV\u2026"), QKeySequence(Qt::CTRL | Qt::Key_I));
    m_importRecordingAction =
        make(tr("Import &recording\u2026"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I));
    m_importRecordingAction->setObjectName(QStringLiteral("importRecordingAction"));
    m_importRecordingAction->setStatusTip(
        tr("Make a project from a recording of the trainee's movement (active mode)"));
    m_assessAction = make(tr("&Assess balance\u2026"));
    m_assessAction->setObjectName(QStringLiteral("assessAction"));
    m_assessAction->setStatusTip(
        tr("Sway measures of a recording's centre of gravity, or of two side by side"));
    m_exportPngAction = make(tr("Export charts as &PNG\u2026"));
    m_exportCsvAction = make(tr("Export curves as &CSV\u2026"));
    m_exportMotionAction = make(tr("&Export motion\u2026"), QKeySequence(Qt::CTRL | Qt::Key_E));
    m_quitAction = make(tr("&Quit"), QKeySequence::Quit);
    m_undoAction = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_undoAction->setIcon(style()->standardIcon(QStyle::SP_ArrowBack));
    m_redoAction = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    m_redoAction->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
    m_redoAction->setIcon(style()->standardIcon(QStyle::SP_ArrowForward));
    m_platformAction = make(tr("&Platform\u2026"));
    m_platformAction->setObjectName(QStringLiteral("platformAction"));
    m_boundaryAction = make(tr("&Start and end conditions\u2026"));
    m_boundaryAction->setObjectName(QStringLiteral("boundaryAction"));
    m_sceneAction = make(tr("&VR scene\u2026"));
    m_sceneAction->setToolTip(
        tr("Link the VR scene, choose its platform node and tie cues to via points"));
    m_preferencesAction = make(tr("Pre&ferences\u2026"), QKeySequence(Qt::CTRL | Qt::Key_Comma));
    m_preferencesAction->setObjectName(QStringLiteral("preferencesAction"));
    m_planAction = make(tr("&Plan"), QKeySequence(Qt::Key_F5), QStyle::SP_MediaPlay);
    m_planAction->setToolTip(tr("Plan the motion (F5)"));
    m_cancelAction =
        make(tr("&Cancel planning"), QKeySequence(Qt::Key_Escape), QStyle::SP_MediaStop);
    m_cancelAction->setEnabled(false);
    m_autoReplanAction = make(tr("Plan &automatically after each change"));
    m_autoReplanAction->setCheckable(true);
    m_autoReplanAction->setChecked(m_preferences->autoReplan);
    m_baselineAction = make(tr("Show the &equal baseline"), QKeySequence(Qt::CTRL | Qt::Key_B));
    m_baselineAction->setCheckable(true);
    m_baselineAction->setToolTip(tr("Overlay the ordinary spline with equal intervals (dashed)"));
    m_resetZoomAction = make(tr("Show the &whole motion"), QKeySequence(Qt::CTRL | Qt::Key_0));
    m_aboutAction = make(tr("&About Balance Studio"));
    m_fixAction = make(tr("Use the smallest feasible total time"));
    m_fixAction->setEnabled(false);
    m_findTimeAction = make(tr("&Find the shortest feasible time"));
    m_findTimeAction->setToolTip(
        tr("Search, by planning, for the least total time with a plan within every limit; "
           "T_min only bounds the velocity"));
    m_exportShortcut = new QShortcut(m_exportMotionAction->shortcut(), this);
    connect(m_exportShortcut, &QShortcut::activated, this,
            [this] { statusBar()->showMessage(m_exportBlockReason, 8000); });
    updateExportAction();

    connect(m_openAction, &QAction::triggered, this, &MainWindow::open);
    connect(m_saveAction, &QAction::triggered, this, &MainWindow::save);
    connect(m_saveAsAction, &QAction::triggered, this, &MainWindow::saveAs);
    connect(m_importAction, &QAction::triggered, this, &MainWindow::importCsv);
    connect(m_importRecordingAction, &QAction::triggered, this, &MainWindow::importRecording);
    connect(m_assessAction, &QAction::triggered, this, &MainWindow::assess);
    connect(m_exportPngAction, &QAction::triggered, this, &MainWindow::exportPng);
    connect(m_exportCsvAction, &QAction::triggered, this, &MainWindow::exportCsv);
    connect(m_exportMotionAction, &QAction::triggered, this, &MainWindow::exportMotion);
    connect(m_quitAction, &QAction::triggered, this, &QWidget::close);
    connect(m_platformAction, &QAction::triggered, this, &MainWindow::editPlatform);
    connect(m_boundaryAction, &QAction::triggered, this, &MainWindow::editBoundary);
    connect(m_sceneAction, &QAction::triggered, this, &MainWindow::editScene);
    connect(m_preferencesAction, &QAction::triggered, this, &MainWindow::editPreferences);
    connect(m_planAction, &QAction::triggered, this, &MainWindow::plan);
    connect(m_cancelAction, &QAction::triggered, this, &MainWindow::cancelPlan);
    connect(m_autoReplanAction, &QAction::toggled, this, &MainWindow::setAutoReplan);
    connect(m_aboutAction, &QAction::triggered, this, &MainWindow::about);
    connect(m_findTimeAction, &QAction::triggered, this, &MainWindow::findShortestTime);
    connect(m_fixAction, &QAction::triggered, this, [this] {
        if (!(m_fixTime > 0))
            return;
        planner::TimePolicy policy = m_document->timePolicy();
        policy.totalTime = m_fixTime;
        m_document->setTimePolicy(policy);
        plan();
    });
}

void MainWindow::buildLayout()
{
    m_splitter = new QSplitter(Qt::Horizontal, this);

    auto *left = new QWidget;
    auto *leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(6, 6, 0, 6);
    // A session's selected segment: its parameters, preview and fit (scrolls when long).
    auto *segmentBox = new QGroupBox(tr("Selected segment"));
    m_segmentBox = segmentBox;
    auto *segmentLayout = new QVBoxLayout(segmentBox);
    segmentLayout->setContentsMargins(2, 2, 2, 2);
    m_segmentForm = new SegmentForm(m_document);
    auto *segmentScroll = new QScrollArea;
    segmentScroll->setWidgetResizable(true);
    segmentScroll->setFrameShape(QFrame::NoFrame);
    segmentScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    segmentScroll->setWidget(m_segmentForm);
    segmentLayout->addWidget(segmentScroll);
    leftLayout->addWidget(segmentBox, 1);

    auto *pointsBox = new QGroupBox(tr("Via points"));
    m_pointsBox = pointsBox;
    auto *pointsLayout = new QVBoxLayout(pointsBox);
    m_editor = new ViaPointEditor(m_document, m_model);
    // Tab moves on to the next control, as everywhere else; the arrows move between cells.
    m_editor->view()->setTabKeyNavigation(false);
    pointsLayout->addWidget(m_editor);
    m_reachSummary = new QLabel;
    m_reachSummary->setWordWrap(true);
    pointsLayout->addWidget(m_reachSummary);
    leftLayout->addWidget(pointsBox, 1);

    auto *platformBox = new QGroupBox(tr("Platform"));
    auto *platformLayout = new QHBoxLayout(platformBox);
    m_platformSummary = new QLabel;
    m_platformSummary->setWordWrap(true);
    m_sceneSummary = new QLabel;
    m_sceneSummary->setObjectName(QStringLiteral("sceneSummary"));
    m_sceneSummary->setWordWrap(true);
    m_sceneSummary->setTextFormat(Qt::PlainText);
    auto *platformText = new QVBoxLayout;
    platformText->addWidget(m_platformSummary);
    platformText->addWidget(m_sceneSummary);
    platformLayout->addLayout(platformText, 1);
    // Alt+E opens the Edit menu: the button's mnemonic is another letter.
    auto *editPlatformButton = new QPushButton(tr("Ed&it\u2026"));
    editPlatformButton->setObjectName(QStringLiteral("editPlatformButton"));
    connect(editPlatformButton, &QPushButton::clicked, this, &MainWindow::editPlatform);
    platformLayout->addWidget(editPlatformButton, 0, Qt::AlignTop);
    leftLayout->addWidget(platformBox);

    auto *policyBox = new QGroupBox(tr("Time policy"));
    m_policyBox = policyBox;
    auto *policyLayout = new QVBoxLayout(policyBox);
    m_policy = new TimePolicyPanel(m_document, m_model);
    m_policy->setFindShortestAction(m_findTimeAction);
    policyLayout->addWidget(m_policy);
    leftLayout->addWidget(policyBox);

    auto *right = new QWidget;
    auto *rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 6, 6, 6);
    rightLayout->setSpacing(4);
    m_summary = new SummaryStrip;
    m_summary->setAutoFillBackground(true);
    rightLayout->addWidget(m_summary);
    m_issue = new QFrame;
    auto *issueLayout = new QHBoxLayout(m_issue);
    issueLayout->setContentsMargins(8, 4, 8, 4);
    m_issueText = new QLabel;
    m_issueText->setWordWrap(true);
    m_issueText->setTextInteractionFlags(Qt::TextSelectableByMouse);
    issueLayout->addWidget(m_issueText, 1);
    m_issueButton = new QPushButton;
    connect(m_issueButton, &QPushButton::clicked, m_fixAction, &QAction::trigger);
    issueLayout->addWidget(m_issueButton);
    m_issue->setVisible(false);
    rightLayout->addWidget(m_issue);
    m_timeline = new SessionTimeline(m_document);
    rightLayout->addWidget(m_timeline);
    m_charts = new PlanCharts;
    m_transport = new TransportBar(m_clock);
    m_charts->setCornerWidget(m_transport);
    rightLayout->addWidget(m_charts, 1);

    m_splitter->addWidget(left);
    m_splitter->addWidget(right);
    m_splitter->setStretchFactor(0, 0);
    m_splitter->setStretchFactor(1, 1);

    // The note about the document's file changed on disk by another program, above everything.
    m_diskNotice = new QFrame;
    m_diskNotice->setObjectName(QStringLiteral("diskNotice"));
    m_diskNotice->setStyleSheet(QStringLiteral("QFrame#diskNotice { background: #fff4d6; }"));
    auto *noticeLayout = new QHBoxLayout(m_diskNotice);
    noticeLayout->setContentsMargins(8, 4, 8, 4);
    m_diskText = new QLabel;
    m_diskText->setWordWrap(true);
    m_diskText->setTextFormat(Qt::PlainText);
    noticeLayout->addWidget(m_diskText, 1);
    // Alt+R and Alt+C: no menu's nor the window's letters.
    m_reloadButton = new QPushButton(tr("&Reload"));
    m_reloadButton->setObjectName(QStringLiteral("reloadButton"));
    connect(m_reloadButton, &QPushButton::clicked, this, &MainWindow::reloadFromDisk);
    noticeLayout->addWidget(m_reloadButton);
    m_dismissDiskButton = new QPushButton;
    m_dismissDiskButton->setObjectName(QStringLiteral("dismissDiskButton"));
    connect(m_dismissDiskButton, &QPushButton::clicked, this, [this] {
        m_diskWatcher->acknowledge();
        m_diskNotice->hide();
    });
    noticeLayout->addWidget(m_dismissDiskButton);
    m_diskNotice->hide();
    auto *central = new QWidget;
    auto *centralLayout = new QVBoxLayout(central);
    centralLayout->setContentsMargins(0, 0, 0, 0);
    centralLayout->setSpacing(0);
    centralLayout->addWidget(m_diskNotice);
    centralLayout->addWidget(m_splitter, 1);
    setCentralWidget(central);

    // The platform in 3D at the clock's time, beside the charts; it can be closed, moved or
    // floated like any dock.
    m_viewDock = new QDockWidget(tr("3D view"), this);
    m_viewDock->setObjectName(QStringLiteral("platformView"));
    m_view3d = new PlatformView;
    m_viewDock->setWidget(m_view3d);
    addDockWidget(Qt::RightDockWidgetArea, m_viewDock);
    m_view3dAction = m_viewDock->toggleViewAction();
    m_view3dAction->setText(tr("&3D view"));
    m_view3dAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_3));

    // One clock: the charts' playhead and the 3D view follow it; a click on a chart or a drag of
    // the playhead moves it.
    connect(m_clock, &PlaybackClock::timeChanged, this, [this](double t) {
        if (m_clock->duration() > 0.0)
            m_charts->setPlayhead(t);
        m_view3d->setTime(t);
    });
    connect(m_charts, &PlanCharts::timeRequested, m_clock, &PlaybackClock::setTime);
    // Space plays and pauses, Alt+Left and Alt+Right step, with the focus in the charts, the 3D
    // view or the bar (not window-wide: Space types and toggles in the table and the fields).
    for (QWidget *w : {static_cast<QWidget *>(m_charts), static_cast<QWidget *>(m_view3d)})
        w->addActions({m_transport->playAction(), m_transport->stepBackwardAction(),
                       m_transport->stepForwardAction()});

    auto *dock = new QDockWidget(tr("Undo history"), this);
    dock->setObjectName(QStringLiteral("undoHistory"));
    m_undoView = new QUndoView(m_document->undoStack());
    m_undoView->setEmptyLabel(tr("<opened>"));
    dock->setWidget(m_undoView);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    dock->hide();
    m_historyAction = dock->toggleViewAction();
    m_historyAction->setText(tr("Undo &history"));
    m_historyAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_H));

    m_progress = new QProgressBar;
    m_progress->setRange(0, kProgressSteps);
    m_progress->setMaximumWidth(160);
    m_progress->setVisible(false);
    m_statusLabel = new QLabel;
    statusBar()->addPermanentWidget(m_statusLabel);
    statusBar()->addPermanentWidget(m_progress);

    connect(m_baselineAction, &QAction::toggled, m_charts, &PlanCharts::setBaselineVisible);
    connect(m_resetZoomAction, &QAction::triggered, m_charts, &PlanCharts::resetZoom);
}

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    m_newMenu = file->addMenu(style()->standardIcon(QStyle::SP_FileIcon), tr("&New from preset"));
    const QStringList presets = presetNames();
    for (int i = 0; i < presets.size(); ++i) {
        QAction *action = m_newMenu->addAction(presets[i]);
        if (i == 0)
            action->setShortcut(QKeySequence::New);
        connect(action, &QAction::triggered, this, [this, name = presets[i]] {
            if (maybeSave())
                newFromPreset(name);
        });
    }
    file->addAction(m_openAction);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    connect(m_recentMenu, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
    rebuildRecentMenu();
    file->addAction(m_saveAction);
    file->addAction(m_saveAsAction);
    file->addSeparator();
    file->addAction(m_importAction);
    file->addAction(m_importRecordingAction);
    file->addAction(m_exportMotionAction);
    file->addAction(m_exportPngAction);
    file->addAction(m_exportCsvAction);
    file->addSeparator();
    file->addAction(m_quitAction);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);
    edit->addSeparator();
    for (QAction *a :
         {m_editor->appendAction(), m_editor->insertAction(), m_editor->duplicateAction(),
          m_editor->deleteAction(), m_editor->moveUpAction(), m_editor->moveDownAction()})
        edit->addAction(a);
    edit->addSeparator();
    edit->addAction(m_editor->copyAction());
    edit->addAction(m_editor->pasteAction());
    edit->addSeparator();
    QMenu *session = edit->addMenu(tr("&Session"));
    QMenu *add = session->addMenu(tr("&Add segment"));
    add->addActions(m_timeline->addMenu()->actions());
    for (QAction *a : {m_timeline->duplicateAction(), m_timeline->deleteAction(),
                       m_timeline->moveLeftAction(), m_timeline->moveRightAction()})
        session->addAction(a);
    edit->addSeparator();
    edit->addAction(m_platformAction);
    edit->addAction(m_boundaryAction);
    edit->addAction(m_sceneAction);
    edit->addSeparator();
    edit->addAction(m_preferencesAction);

    QMenu *planMenu = menuBar()->addMenu(tr("&Plan"));
    planMenu->addAction(m_planAction);
    planMenu->addAction(m_cancelAction);
    planMenu->addAction(m_autoReplanAction);
    planMenu->addSeparator();
    planMenu->addAction(m_findTimeAction);
    planMenu->addAction(m_fixAction);

    QMenu *view = menuBar()->addMenu(tr("&View"));
    view->addAction(m_baselineAction);
    view->addAction(m_resetZoomAction);
    view->addSeparator();
    view->addAction(m_transport->playAction());
    view->addAction(m_transport->stepBackwardAction());
    view->addAction(m_transport->stepForwardAction());
    view->addSeparator();
    view->addAction(m_view3dAction);
    view->addAction(m_historyAction);

    QMenu *tools = menuBar()->addMenu(tr("Too&ls"));
    tools->addAction(m_assessAction);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(m_aboutAction);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);

    QToolBar *bar = addToolBar(tr("Toolbar"));
    bar->setObjectName(QStringLiteral("mainToolBar"));
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->addAction(m_openAction);
    bar->addAction(m_saveAction);
    bar->addSeparator();
    bar->addAction(m_undoAction);
    bar->addAction(m_redoAction);
    bar->addSeparator();
    bar->addAction(m_planAction);
    bar->addAction(m_cancelAction);
    bar->addSeparator();
    bar->addAction(m_baselineAction);
    bar->addAction(m_resetZoomAction);
    // Undo and redo name the command in their text ("Undo Insert a via point"): icons only in
    // the toolbar, so that the buttons after them do not move; the tooltip keeps the text.
    for (QAction *a : {m_undoAction, m_redoAction})
        if (auto *button = qobject_cast<QToolButton *>(bar->widgetForAction(a)))
            button->setToolButtonStyle(Qt::ToolButtonIconOnly);
    QAction *toolbarToggle = bar->toggleViewAction();
    toolbarToggle->setText(tr("&Toolbar"));
    view->addAction(toolbarToggle);
}

void MainWindow::readSettings()
{
    QSettings settings;
    // First start on a small screen (a laptop's 1366 x 768, 1024 x 700): the 3D view's dock
    // starts closed, so that the charts keep their room (and the window its size); View > 3D
    // view (Ctrl+3) opens it, and the choice is kept.
    const QByteArray state = settings.value(QStringLiteral("window/state")).toByteArray();
    if (state.isEmpty() && screen()->availableGeometry().width() < kWideScreen)
        m_viewDock->hide();
    const QByteArray geometry = settings.value(QStringLiteral("window/geometry")).toByteArray();
    if (geometry.isEmpty() || !restoreGeometry(geometry)) {
        // First start: 1600x1000 where it fits, else 90 % of the screen's free area, centred, so
        // that the title bar and the status bar are on the screen.
        const QRect free = screen()->availableGeometry();
        const QSize size =
            QSize(1600, 1000).boundedTo(free.size() * 0.9).expandedTo(minimumSizeHint());
        setGeometry(QStyle::alignedRect(Qt::LeftToRight, Qt::AlignCenter, size, free));
    }
    restoreState(state);
    // First start: the splitter is sized when the window is shown, at its final width.
    m_sizeSplitterOnShow =
        !m_splitter->restoreState(settings.value(QStringLiteral("window/splitter")).toByteArray());
    m_baselineAction->setChecked(settings.value(QStringLiteral("charts/baseline"), false).toBool());
}

void MainWindow::writeSettings()
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("window/splitter"), m_splitter->saveState());
    settings.setValue(QStringLiteral("charts/baseline"), m_baselineAction->isChecked());
}

void MainWindow::showEvent(QShowEvent *event)
{
    QMainWindow::showEvent(event);
    if (!m_sizeSplitterOnShow)
        return;
    m_sizeSplitterOnShow = false;
    // 3 : 5 for the via points and the charts; wider, up to half the window, where that shows
    // the timing columns without scrolling.
    const int width = m_splitter->width();
    const int left = std::clamp(m_editor->preferredWidth() + 30, width * 3 / 8,
                                std::max(width / 2, width * 3 / 8));
    m_splitter->setSizes({left, width - left});
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (m_exporter && m_exporter->isRunning()) {
        // Never wait for the worker here: cancel it and close once it has stopped.
        const auto answer = QMessageBox::question(
            this, tr("Balance Studio"),
            tr("A motion export is still running. Stop it and close the window?"),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes) {
            event->ignore();
            return;
        }
        if (m_exporter->isRunning()) { // it may have ended while the question was open
            connect(m_exporter, &MotionExporter::finished, this, &QWidget::close,
                    Qt::SingleShotConnection);
            m_exporter->cancel();
            event->ignore();
            return;
        }
    }
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    // Saved, or the user chose not to: nothing is left to recover.
    m_autosaver->discard();
    m_runner->cancel();
    writeSettings();
    event->accept();
}

bool MainWindow::maybeSave()
{
    if (m_document->isClean())
        return true;
    QMessageBox box(QMessageBox::Warning, tr("Balance Studio"),
                    tr("The project \u201c%1\u201d has changes that are not saved.")
                        .arg(m_document->displayName()),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setInformativeText(tr("Do you want to save them first?"));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
    case QMessageBox::Save:
        return save();
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

void MainWindow::newFromPreset(const QString &preset)
{
    QString error;
    auto project = Document::newProject(preset, &error);
    if (!project) {
        QMessageBox::warning(this, tr("New project"), error);
        return;
    }
    replaceDocument(std::move(*project));
}

void MainWindow::replaceDocument(Project project, const QString &filePath)
{
    m_runner->cancel();
    m_shown.reset();
    m_charts->clear();
    showMotion();
    m_timeline->setPlans({}, {});
    m_summary->clear();
    hideIssue();
    m_document->reset(std::move(project), filePath);
    m_diskWatcher->track(filePath);
    m_diskNotice->hide();
    updateTitle();
}

void MainWindow::importRecording()
{
    if (!maybeSave())
        return;
    auto *dialog = new RecordingImportDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setPreset(m_document->project().platform.preset);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        if (!dialog->result())
            return;
        RecordingImport imported = *dialog->result();
        replaceDocument(std::move(imported.project));
        // Nothing is on disk yet: closing asks to save it.
        m_document->undoStack()->resetClean();
        updateTitle();
        statusBar()->showMessage(dialog->summaryText().section(QLatin1Char('\n'), 0, 0), 8000);
        m_replanTimer->stop();
        plan();
    });
    dialog->open();
}

void MainWindow::assess()
{
    if (!m_assessDialog) {
        m_assessDialog = new AssessDialog(this);
        // A project imported from a recording offers that recording.
        const QJsonValue source =
            m_document->project().extra.value(QLatin1String(kRecordingImportKey));
        const QString recording = source.toObject().value(QStringLiteral("recording")).toString();
        if (!recording.isEmpty()) {
            const QFileInfo info(recording);
            const QString path =
                info.isAbsolute() || m_document->filePath().isEmpty()
                    ? recording
                    : QFileInfo(m_document->filePath()).absoluteDir().filePath(recording);
            if (QFileInfo::exists(path))
                m_assessDialog->setRecordingPath(path);
        }
    }
    m_assessDialog->show();
    m_assessDialog->raise();
    m_assessDialog->activateWindow();
}

bool MainWindow::openFile(const QString &path, QString *error)
{
    if (!loadFile(path, error))
        return false;
    addRecentFile(QFileInfo(path).absoluteFilePath());
    return true;
}

bool MainWindow::loadFile(const QString &path, QString *error)
{
    auto project = loadProject(path, error);
    if (!project)
        return false;
    // Whole, as the recent files and the recovery file keep it (a command line gives it relative).
    replaceDocument(std::move(*project), QFileInfo(path).absoluteFilePath());
    return true;
}

void MainWindow::open()
{
    if (!maybeSave())
        return;
    const QString dir = QFileInfo(m_document->filePath()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open project"), m_document->filePath().isEmpty() ? QString() : dir,
        tr("Balance Studio projects (*.json);;All files (*)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!openFile(path, &error))
        QMessageBox::warning(this, tr("Open project"), error);
}

bool MainWindow::save()
{
    if (m_document->filePath().isEmpty())
        return saveAs();
    if (!confirmSaveOverNewer())
        return false;
    QString error;
    if (!m_document->save(m_document->filePath(), &error)) {
        QMessageBox::warning(this, tr("Save project"), error);
        return false;
    }
    m_diskWatcher->track(m_document->filePath()); // our own save: not a change by another program
    m_diskNotice->hide();
    statusBar()->showMessage(tr("Saved %1").arg(m_document->displayName()), 4000);
    return true;
}

bool MainWindow::saveAs()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save project"), m_document->filePath(),
                                                tr("Balance Studio projects (*.json)"));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".json");
    QString error;
    if (!m_document->save(path, &error)) {
        QMessageBox::warning(this, tr("Save project"), error);
        return false;
    }
    m_diskWatcher->track(path);
    m_diskNotice->hide();
    addRecentFile(QFileInfo(path).absoluteFilePath());
    updateTitle();
    updateSceneSummary(); // the link is checked from the new folder
    return true;
}

void MainWindow::importCsv()
{
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import via points"), QString(),
        tr("Comma- or tab-separated values (*.csv *.tsv *.txt);;All files (*)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!m_document->importCsv(path, &error))
        QMessageBox::warning(this, tr("Import via points"), error);
}

void MainWindow::exportPng()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export charts"), QString(),
                                                      tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!m_charts->exportPng(path, &error))
        QMessageBox::warning(this, tr("Export charts"), error);
}

void MainWindow::exportCsv()
{
    if (!m_shown || m_shown->result->spline.empty()) {
        statusBar()->showMessage(tr("There is no plan to export yet."), 5000);
        return;
    }
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export curves"), QString(), tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!writeFileAtomically(
            path, serializeCurvesCsv(m_shown->result->spline, m_preferences->csvStep), &error))
        QMessageBox::warning(this, tr("Export curves"), error);
}

void MainWindow::editPlatform()
{
    PlatformDialog dialog(m_document->project().platform, this);
    if (dialog.exec() == QDialog::Accepted)
        m_document->setPlatform(dialog.platform());
}

void MainWindow::editBoundary()
{
    BoundaryDialog dialog(m_document->project().boundary, this);
    if (dialog.exec() == QDialog::Accepted)
        m_document->setBoundary(dialog.boundary());
}

void MainWindow::editScene()
{
    SceneDialog dialog(m_document, this);
    dialog.exec(); // on OK the dialog stores the link (one undo step)
}

void MainWindow::editPreferences()
{
    PreferencesDialog dialog(*m_preferences, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    *m_preferences = dialog.preferences();
    m_preferences->save();
    m_replanTimer->setInterval(m_preferences->autoReplanDelayMs);
    m_autoReplanAction->setChecked(m_preferences->autoReplan);
    m_autosaver->setDelayMs(m_preferences->autosaveDelayMs);
}

void MainWindow::setAutoReplan(bool on)
{
    if (m_autoReplanAction->isChecked() != on)
        m_autoReplanAction->setChecked(on); // calls back here
    if (m_preferences->autoReplan != on) {
        m_preferences->autoReplan = on;
        m_preferences->save();
    }
    if (!on)
        m_replanTimer->stop();
}

void MainWindow::about()
{
    QMessageBox::about(
        this, tr("About Balance Studio"),
        tr("<h3>Balance Studio %1</h3><p>Authoring of optimal-jerk motion scripts for the "
           "G-Balance gait and balance trainer, a Stewart platform with six electric "
           "cylinders.</p><p>The planner follows the optimal-jerk method of the G-Balance paper "
           "and checks every limit exactly.</p>")
            .arg(QCoreApplication::applicationVersion()));
}

void MainWindow::addRecentFile(const QString &path)
{
    QSettings settings;
    QStringList files = settings.value(kRecentKey).toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    settings.setValue(kRecentKey, files);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = QSettings().value(kRecentKey).toStringList();
    for (int i = 0; i < files.size(); ++i) {
        const QString &path = files[i];
        QAction *action =
            m_recentMenu->addAction(tr("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
        action->setToolTip(path);
        action->setStatusTip(path);
        connect(action, &QAction::triggered, this, [this, path] {
            if (!maybeSave())
                return;
            QString error;
            if (!openFile(path, &error))
                QMessageBox::warning(this, tr("Open project"), error);
        });
    }
    if (files.isEmpty())
        m_recentMenu->addAction(tr("No recent projects"))->setEnabled(false);
    else {
        m_recentMenu->addSeparator();
        m_recentMenu->addAction(tr("&Clear the list"), this, [this] {
            QSettings().remove(kRecentKey);
            rebuildRecentMenu();
        });
    }
}

void MainWindow::updateTitle()
{
    setWindowTitle(tr("%1[*] \u2014 Balance Studio").arg(m_document->displayName()));
    setWindowModified(!m_document->isClean());
}

QString MainWindow::sceneSummaryText() const
{
    return m_sceneSummary->text();
}

void MainWindow::updateSceneSummary()
{
    const std::optional<SceneLink> &scene = m_document->project().scene;
    if (!scene) {
        m_sceneSummary->setText(tr("No VR scene linked"));
        return;
    }
    const QString file = QFileInfo(scene->file).fileName();
    QString text = tr("Scene: %1, platform node %2").arg(file, scene->platformNode);
    if (!scene->cues.empty())
        text += tr(", cues: %1").arg(scene->cues.size());
    // Missing, changed or without its nodes: said at once, not when an export fails. Assimp reads
    // the file here on the GUI thread, as the scene dialog does: scenes are small (milliseconds).
    const QString problem = sceneLinkWarning(m_document->project(), m_document->filePath());
    if (!problem.isEmpty())
        text = tr("%1\n\u26a0 The scene link is broken: %2").arg(text, problem);
    m_sceneSummary->setStyleSheet(problem.isEmpty() ? QString()
                                                    : QStringLiteral("color: #a00000;"));
    m_sceneSummary->setToolTip(problem);
    m_sceneSummary->setText(text);
}

void MainWindow::updatePlatformSummary()
{
    const Project &project = m_document->project();
    const planner::Limits &l = project.platform.limits;
    auto values = [](const planner::CylinderValues &v) {
        const bool same = std::all_of(v.begin(), v.end(), [&](double x) { return x == v[0]; });
        if (same)
            return QString::number(v[0], 'g', 6);
        const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
        return QStringLiteral("%1\u2013%2").arg(*lo).arg(*hi);
    };
    const QString preset =
        project.platform.preset.isEmpty() ? tr("custom geometry") : project.platform.preset;
    m_platformSummary->setText(
        tr("<b>%1</b><br>Stroke %2\u2013%3 mm, velocity limit %4 mm/s, acceleration limit %5 "
           "mm/s\u00b2, minimum speed %6 mm/s")
            .arg(preset.toHtmlEscaped())
            .arg(l.strokeMin)
            .arg(l.strokeMax)
            .arg(values(l.velocity), values(l.acceleration), values(l.minSpeed)));
    const int unreachable = m_model->unreachableCount();
    if (unreachable == 0) {
        m_reachSummary->setText(
            tr("All %n via points are within reach.", nullptr, m_model->rowCount()));
        m_reachSummary->setStyleSheet(QString());
    } else {
        int first = 0;
        while (first < m_model->rowCount() && m_model->reach(first).reachable)
            ++first;
        // The worst cylinder and its excess, as the Reach column shows them.
        m_reachSummary->setText(
            (unreachable == 1
                 ? tr("\u26a0 Via point %1 is out of reach (%2). Hover over its row for details.")
                 : tr("\u26a0 %n via points are out of reach, the first is via point %1 (%2). "
                      "Hover over a row for details.",
                      nullptr, unreachable))
                .arg(first + 1)
                .arg(m_model->worstExcess(first)));
        m_reachSummary->setStyleSheet(QStringLiteral("color: #a00000;"));
    }
}

QString MainWindow::issueText() const
{
    return m_issue->isVisible() || !m_issueText->text().isEmpty() ? m_issueText->text() : QString();
}

void MainWindow::showIssue(const QString &text, bool error, const QString &fixText)
{
    m_issueText->setText(text);
    m_issue->setStyleSheet(error ? QStringLiteral("QFrame { background: #fde2e2; }")
                                 : QStringLiteral("QFrame { background: #fff4d6; }"));
    m_issueButton->setVisible(!fixText.isEmpty());
    m_issueButton->setText(fixText);
    m_issue->setVisible(true);
}

void MainWindow::hideIssue()
{
    m_issueText->clear();
    m_issue->setVisible(false);
    m_fixAction->setEnabled(false);
    m_fixTime = 0.0;
}

bool MainWindow::plan()
{
    m_replanTimer->stop();
    if (!m_document->project().segments.empty()) {
        // A session: the worker resolves it (records, recordings and generators may take a
        // while) and plans it; every segment's failure is shown on its block, a project that
        // cannot be resolved in the issue line (onFinished).
        m_runner->startSession(m_document->project(), m_document->filePath(),
                               m_document->displayName(), m_document->generation());
        return true;
    }
    if (!m_policy->canPlan()) {
        statusBar()->showMessage(m_policy->blockReason(), 8000);
        return false;
    }
    QString error;
    const auto input = toPlanInput(m_document->project(), m_document->displayName(), &error);
    if (!input) {
        m_runner->cancel();
        showIssue(error, true);
        if (m_shown)
            markOutOfDate(tr("Out of date: the document as it is now cannot be planned (the "
                             "message above says why)."));
        else
            m_summary->clear(tr("Not planned"));
        m_statusLabel->setText(tr("Not planned."));
        return false;
    }
    m_runner->start(*input, m_document->generation());
    return true;
}

bool MainWindow::findShortestTime()
{
    m_replanTimer->stop();
    const planner::PolicyKind kind = m_document->project().policy.kind;
    QString error;
    auto input = toPlanInput(m_document->project(), m_document->displayName(), &error);
    if (!m_document->project().segments.empty())
        error = tr("The shortest feasible time is searched for a single script; a session's "
                   "segments are timed by their own parameters.");
    else if (kind != planner::PolicyKind::Fixed && kind != planner::PolicyKind::Equal)
        error = tr("The shortest feasible time is searched for a fixed total time; choose the "
                   "fixed or the equal-intervals policy first.");
    else if (input && !m_policy->tMin())
        error = tr("The shortest feasible time is unknown while via points are out of reach.");
    if (!error.isEmpty() || !input) {
        statusBar()->showMessage(error, 8000);
        return false;
    }
    // Below T_min (eq. (23)) nothing is feasible: the search starts there, or, as plan() does,
    // at the total time of the current plan when that is infeasible (the same search, the same
    // answer as the plan's own offer).
    // Holds add to the moving time: T = intervals + holds (planner/timing.h).
    input->policy.totalTime = *m_policy->tMin() + planner::totalHold(m_document->project().timing);
    if (m_shown && m_shown->generation == m_document->generation() &&
        m_shown->result->status == planner::PlanStatus::Infeasible)
        input->policy.totalTime = std::max(input->policy.totalTime, m_shown->result->totalTime);
    m_runner->startSearch(*input, m_document->generation());
    return true;
}

void MainWindow::cancelPlan()
{
    m_replanTimer->stop();
    m_runner->cancel();
}

QString MainWindow::statusText() const
{
    return m_statusLabel->text();
}

void MainWindow::markOutOfDate(const QString &reason)
{
    // Playback shows the plan on display; once it no longer matches the document it stops, and
    // the 3D view says so as the charts do.
    m_clock->pause();
    m_transport->setPlayable(false);
    m_view3d->setOutOfDate(reason);
    m_charts->setOutOfDate(reason);
    m_summary->setOutOfDate(true);
    m_statusLabel->setText(tr("The plan on display is out of date."));
}

void MainWindow::showMotion()
{
    if (m_trackCancel)
        m_trackCancel->store(true);
    m_trackCancel.reset();
    m_track.reset();
    ++m_trackRun;
    std::shared_ptr<const planner::JointSpline> spline;
    if (m_shown && m_shown->result && !m_shown->result->spline.empty())
        spline =
            std::shared_ptr<const planner::JointSpline>(m_shown->result, &m_shown->result->spline);
    const planner::Geometry geometry = m_document->project().platform.geometry;
    m_clock->setDuration(spline ? spline->totalTime() : 0.0);
    m_transport->setPlayable(true);
    m_view3d->setOutOfDate({});
    m_charts->setPoseTrack(nullptr, geometry);
    m_charts->setPlayhead(spline ? std::optional<double>(m_clock->time()) : std::nullopt);
    m_view3d->setMotion(spline, nullptr);
    m_view3d->setTime(m_clock->time());
    if (!spline) {
        m_trackPending = false;
        emit poseTrackShown();
        return;
    }
    // Forward kinematics at 100 samples a second costs about 4 us each (25.6 ms for 60 s of
    // motion, 6008 samples, measured on this 2-core machine): too long for the GUI thread.
    const planner::Pose start = motionStartPose(m_document->project());
    const double maxStep = std::max(kPoseTrackStep, spline->totalTime() / kMaxPoseTrackSamples);
    auto cancel = std::make_shared<std::atomic<bool>>(false);
    m_trackCancel = cancel;
    m_trackPending = true;
    // A thread of its own, not the global pool: its hand-over (detail::postToGui) is one that
    // ThreadSanitizer sees; it deletes itself when done, and a window closed meanwhile only
    // drops the result.
    QPointer<MainWindow> self(this);
    QThread *thread =
        QThread::create([self, run = m_trackRun, geometry, spline, start, maxStep, cancel] {
            auto tracked = std::make_shared<Tracked>();
            tracked->track = planner::trackPoses(geometry, *spline, start, maxStep,
                                                 &tracked->failedAt, cancel.get());
            detail::postToGui([self, run, spline, geometry, tracked] {
                if (self)
                    self->showPoseTrack(run, spline, geometry, std::move(*tracked));
            });
        });
    connect(thread, &QThread::finished, thread, &QObject::deleteLater);
    thread->start();
}

void MainWindow::showPoseTrack(quint64 run,
                               const std::shared_ptr<const planner::JointSpline> &spline,
                               const planner::Geometry &geometry, Tracked tracked)
{
    if (run != m_trackRun)
        return; // a later plan replaced it
    m_trackPending = false;
    m_trackCancel.reset();
    if (tracked.track) {
        m_track = std::make_shared<const planner::PoseTrack>(std::move(*tracked.track));
        m_charts->setPoseTrack(m_track, geometry);
        m_view3d->setMotion(spline, m_track);
        m_view3d->setTime(m_clock->time());
    } else {
        statusBar()->showMessage(
            tr("No platform pose was found for the planned lengths at t = %1 s: the "
               "pose charts and the 3D view show none.")
                .arg(QLocale().toString(tracked.failedAt, 'f', 2)),
            8000);
    }
    emit poseTrackShown();
}

void MainWindow::updatePlatformView()
{
    const Project &project = m_document->project();
    m_view3d->setPlatform(project.platform.geometry, project.platform.limits);
    QString path, node;
    if (project.scene) {
        path = resolveScenePath(*project.scene, m_document->filePath());
        node = project.scene->platformNode;
    }
    if (path != m_viewScenePath || node != m_viewSceneNode) {
        m_viewScenePath = path;
        m_viewSceneNode = node;
        m_view3d->setScene(path, node);
    }
}

void MainWindow::onDocumentChanged()
{
    // The limit lines always show the document's limits, plan or no plan; the summary measures
    // against them and their margin.
    m_charts->setLimits(m_document->project().platform.limits);
    m_summary->setLimitMargin(m_document->project().platform.limits,
                              m_document->project().platform.limitUsePercent);
    const bool stale = m_shown && m_shown->generation != m_document->generation();
    m_summary->setOutOfDate(!m_shown || stale);
    if (stale) {
        markOutOfDate(tr("Out of date: the document changed after this plan was made. Plan "
                         "again (F5) to update it."));
        m_model->setPlannedArrivals({}); // the arrival column shows no stale times as current
    }
    updateExportAction();
    updatePlatformSummary();
    updatePlatformView();
    if (m_autoReplanAction->isChecked() && m_policy->canPlan())
        m_replanTimer->start();
    else if (m_runner->isRunning())
        m_runner->cancel(); // its result would be stale anyway
}

void MainWindow::onProgress(const PlanProgress &progress)
{
    if (progress.generation != m_document->generation())
        return;
    // The numbers follow every report (<= 25/s); redrawing four charts of six curves costs far
    // more, so the curves of the current iterate follow at most every kIterateRedrawMs.
    if (progress.iterate &&
        (!m_iterateDrawn.isValid() || m_iterateDrawn.elapsed() >= kIterateRedrawMs)) {
        m_charts->showIterate(progress.iterate, m_document->project().platform.limits);
        m_iterateDrawn.start();
    }
    m_summary->showProgress(progress.evaluation, progress.objective, progress.worstViolation,
                            progress.stage);
    m_progress->setValue(std::max(
        m_progress->value(), static_cast<int>(std::lround(progress.fraction * kProgressSteps))));
    m_statusLabel->setText(
        tr("%1: step %2").arg(SummaryStrip::stageName(progress.stage)).arg(progress.evaluation));
}

void MainWindow::onSearchFinished(const SearchOutcome &outcome)
{
    if (outcome.generation != m_document->generation()) {
        m_statusLabel->setText(tr("A search for an older version of the document was dropped."));
        return;
    }
    const planner::ShortestTime &r = outcome.result;
    // The charts show the plan they showed before the search (its probes are not drawn); a
    // plan that was running when the search began has been dropped, and its last iterate, still
    // labelled as the solver's current step, gives way to the plan before it.
    if (m_charts->showsIterate()) {
        showPlanBeforeRun(tr("Not planned"));
    } else {
        m_summary->setOutOfDate(!m_shown);
        if (m_shown)
            m_summary->showResult(*m_shown->result, *m_shown->input);
    }
    switch (r.status) {
    case planner::PlanStatus::Ok: {
        m_fixTime = roundUpTime(r.totalTime);
        const QString t = number(m_fixTime, kTimeDecimals);
        m_fixAction->setText(tr("Set T = %1 s").arg(t));
        m_fixAction->setEnabled(true);
        showIssue(tr("The shortest feasible total time found is %1 s; the velocity bound T_min "
                     "is %2 s.")
                      .arg(t, number(m_policy->tMin().value_or(0.0), kTimeDecimals)),
                  false, tr("Set T = %1 s").arg(t));
        m_statusLabel->setText(tr("Shortest feasible time found: %1 s.").arg(t));
        break;
    }
    case planner::PlanStatus::Cancelled:
        m_statusLabel->setText(tr("Search cancelled: no time is offered."));
        break;
    case planner::PlanStatus::Infeasible:
        showIssue(tr("No total time with a plan within every limit was found."), true);
        m_statusLabel->setText(tr("No feasible total time found."));
        break;
    case planner::PlanStatus::InputError:
        showIssue(describeInputError(r.inputError), true);
        m_statusLabel->setText(tr("Not searched."));
        break;
    }
}

void MainWindow::showPlanBeforeRun(const QString &noPlan)
{
    // The plan shown before the run comes back; it is out of date unless the document is as it
    // was when that plan was made.
    if (m_shown) {
        m_charts->setPlan(m_shown->result, m_shown->input);
        m_charts->setLimits(m_document->project().platform.limits);
        showMotion();
        m_summary->showResult(*m_shown->result, *m_shown->input);
        m_model->setPlannedArrivals(m_shown->generation == m_document->generation()
                                        ? m_shown->result->arrivalTimes
                                        : std::vector<double>{});
        if (m_shown->generation != m_document->generation())
            markOutOfDate(tr("Out of date: planning was cancelled, and the document changed "
                             "after this plan was made."));
    } else {
        m_charts->clear();
        m_charts->setLimits(m_document->project().platform.limits);
        showMotion();
        m_summary->clear(noPlan);
    }
}

void MainWindow::onFinished(const PlanOutcome &outcome)
{
    if (outcome.generation != m_document->generation()) {
        // Planned for an older version of the document: not shown (a replan follows the edit).
        m_statusLabel->setText(tr("An out-of-date plan was dropped."));
        return;
    }
    const planner::PlanResult &r = *outcome.result;
    if (r.status == planner::PlanStatus::Cancelled) {
        showPlanBeforeRun(tr("Cancelled"));
        m_statusLabel->setText(tr("Planning cancelled."));
        updateExportAction();
        emit planShown();
        return;
    }
    // An input the planner refuses (a boundary beyond a limit, ...) leaves the plan shown before
    // on display, marked out of date, as plan() does for an input the model refuses.
    const bool keepOld =
        r.status == planner::PlanStatus::InputError && m_shown && !m_shown->result->spline.empty();
    if (!keepOld) {
        m_shown = outcome;
        m_charts->setPlan(outcome.result, outcome.input);
        m_charts->setLimits(m_document->project().platform.limits);
        showMotion();
        m_summary->showResult(r, *outcome.input);
        if (!outcome.segments)
            m_model->setPlannedArrivals(r.arrivalTimes);
    }
    QString segmentIssue;
    if (outcome.segments) {
        // The session: a band per segment on the charts, each block's status and planned width,
        // the selected segment's fit, the verdict over all segments.
        const auto &plans = *outcome.segments;
        const auto &segments = m_document->project().segments;
        const std::vector<QString> messages = segmentMessages(plans, segments);
        std::vector<SegmentBand> bands;
        for (std::size_t i = 0; i < plans.size(); ++i) {
            const QString name = i < segments.size() ? segments[i].name : QString();
            const bool sampled =
                i < segments.size() && (segments[i].kind == SegmentKind::Generator ||
                                        segments[i].kind == SegmentKind::Washout);
            bands.push_back({name, plans[i].leadInStart, plans[i].start, plans[i].end,
                             !messages[i].isEmpty(), sampled});
        }
        segmentIssue = describeSessionFailure(outcome.sessionProblem, plans, segments, r);
        if (!keepOld)
            m_charts->setSegmentBands(bands);
        m_timeline->setPlans(plans, messages);
        const int current = m_timeline->currentSegment();
        m_segmentForm->setPlan(
            current >= 0 && current < int(plans.size())
                ? std::optional<planner::SegmentPlan>(plans[std::size_t(current)])
                : std::nullopt,
            current >= 0 && current < int(messages.size()) ? messages[std::size_t(current)]
                                                           : QString());
        m_summary->showSession(plans, messages);
        updateChartCues();
    } else {
        m_charts->setSegmentBands({});
    }
    updateExportAction();
    m_fixAction->setEnabled(false);
    m_fixTime = 0.0;
    if (r.status == planner::PlanStatus::Ok) {
        hideIssue();
        m_statusLabel->setText(tr("Planned in %1 ms (%2).")
                                   .arg(number(r.solveMs, 0), QString::fromStdString(r.algorithm)));
    } else if (r.status == planner::PlanStatus::Infeasible) {
        QString fix;
        if (std::isfinite(r.minFeasibleTime)) {
            m_fixTime = roundUpTime(r.minFeasibleTime);
            fix = tr("Use T = %1 s").arg(number(m_fixTime, kTimeDecimals));
            m_fixAction->setText(tr("Use the smallest feasible total time (%1 s)")
                                     .arg(number(m_fixTime, kTimeDecimals)));
            m_fixAction->setEnabled(true);
        }
        showIssue(segmentIssue.isEmpty() ? describePlanFailure(r) : segmentIssue, true, fix);
        m_statusLabel->setText(tr("No plan within the limits."));
    } else {
        showIssue(!outcome.error.isEmpty() ? outcome.error
                  : segmentIssue.isEmpty() ? describePlanFailure(r)
                                           : segmentIssue,
                  true);
        m_statusLabel->setText(tr("Not planned."));
        if (keepOld)
            markOutOfDate(tr("Out of date: the document as it is now cannot be planned (the "
                             "message above says why)."));
    }
    emit planShown();
}

std::vector<QString> MainWindow::segmentMessages(const std::vector<planner::SegmentPlan> &plans,
                                                 const std::vector<Segment> &segments)
{
    // The model's wording of each failed segment alone ("Segment 2 ("Quake"): ...").
    std::vector<QString> messages;
    for (std::size_t i = 0; i < plans.size(); ++i) {
        if (plans[i].problem == planner::SegmentPlan::Problem::None) {
            messages.emplace_back();
            continue;
        }
        std::vector<planner::SegmentPlan> one(plans.size());
        one[i] = plans[i];
        messages.push_back(
            describeSessionFailure(planner::SessionResult::Problem::Segment, one, segments, {}));
    }
    return messages;
}

void MainWindow::onSegmentSelected(int index)
{
    const auto &segments = m_document->project().segments;
    if (index >= 0 && index < int(segments.size()) &&
        segments[std::size_t(index)].kind == SegmentKind::ViaPoints)
        m_document->setActiveSegment(index); // the table and the policy edit its script
    m_segmentForm->setSegmentIndex(index);
    const bool planned =
        m_shown && m_shown->segments && m_shown->segments->size() == segments.size();
    m_segmentForm->setPlan(
        planned && index >= 0
            ? std::optional<planner::SegmentPlan>((*m_shown->segments)[std::size_t(index)])
            : std::nullopt,
        planned && index >= 0 ? segmentMessages(*m_shown->segments, segments)[std::size_t(index)]
                              : QString());
    updateSessionPanels();
}

void MainWindow::updateSessionPanels()
{
    const auto &segments = m_document->project().segments;
    const int index = m_timeline->currentSegment();
    const bool session = !segments.empty();
    const bool script = !session || (index >= 0 && index < int(segments.size()) &&
                                     segments[std::size_t(index)].kind == SegmentKind::ViaPoints);
    m_segmentBox->setVisible(session);
    m_pointsBox->setVisible(script);
    m_policyBox->setVisible(script);
    if (m_segmentForm->segmentIndex() != index)
        m_segmentForm->setSegmentIndex(index);
}

void MainWindow::updateChartCues()
{
    const Project &project = m_document->project();
    // A session's scene switches fire where their segments start in the plan on display.
    if (m_shown && m_shown->segments && m_shown->segments->size() == project.segments.size())
        m_charts->setCues(sessionCues(project, *m_shown->segments));
    else
        m_charts->setCues(project.scene ? project.scene->cues : std::vector<SceneCue>{});
}

void MainWindow::updateExportAction()
{
    // Only a feasible plan of the document as it is now may be exported (it is verified again
    // before anything is written); anything else says why.
    QString reason;
    if (!m_shown)
        reason = tr("Nothing to export yet: plan the motion first (F5).");
    else if (m_shown->generation != m_document->generation())
        reason = tr("The plan is out of date: the document changed after it was made. Plan "
                    "again (F5) before exporting.");
    else if (m_shown->result->status == planner::PlanStatus::Infeasible)
        reason = tr("The plan breaks a limit: only a plan within every limit can be exported.");
    else if (m_shown->result->status != planner::PlanStatus::Ok)
        reason = tr("The document could not be planned: there is no plan to export.");
    else if (m_exporter && m_exporter->isRunning())
        reason = tr("An export is running.");
    m_exportBlockReason = reason;
    m_exportMotionAction->setEnabled(reason.isEmpty());
    m_exportMotionAction->setToolTip(
        reason.isEmpty() ? tr("Write the planned motion for the platform controller or the VR "
                              "scene")
                         : reason);
    m_exportMotionAction->setStatusTip(reason);
    m_exportShortcut->setEnabled(!reason.isEmpty());
}

void MainWindow::exportMotion()
{
    if (!m_exportMotionAction->isEnabled())
        return;
    const Project &project = m_document->project();
    QString sceneText;
    if (project.scene) {
        sceneText = tr("%1, platform node \u201c%2\u201d")
                        .arg(project.scene->file, project.scene->platformNode);
    }
    ExportDialog dialog(m_document->filePath(), sceneText, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    exportMotionTo(dialog.outputPath(), dialog.format(), dialog.rateHz());
}

bool MainWindow::exportMotionTo(const QString &path, MotionFormat format, double rateHz)
{
    updateExportAction();
    if (!m_exportMotionAction->isEnabled()) {
        statusBar()->showMessage(m_exportBlockReason, 8000);
        return false;
    }
    if (!m_exporter) {
        m_exporter = new MotionExporter(this);
        connect(m_exporter, &MotionExporter::finished, this,
                [this](bool ok, bool cancelled, const QString &message) {
                    updateExportAction();
                    if (ok || cancelled) {
                        statusBar()->showMessage(message, 8000);
                    } else {
                        statusBar()->showMessage(tr("Export failed: %1").arg(message));
                        auto *box = new QMessageBox(QMessageBox::Warning, tr("Export failed"),
                                                    message, QMessageBox::Ok, this);
                        box->setAttribute(Qt::WA_DeleteOnClose);
                        box->open();
                    }
                    emit motionExported(ok, message);
                });
    }
    ExportRequest request;
    request.project = m_document->project();
    request.projectPath = m_document->filePath();
    request.input = m_shown->input;
    request.result = m_shown->result;
    request.target.format = format;
    request.target.outputPath = path;
    request.rateHz = rateHz;
    m_exporter->start(request);
    updateExportAction();
    statusBar()->showMessage(tr("Exporting to %1\u2026").arg(path));
    return true;
}

void MainWindow::setAutosaveEnabled(bool on)
{
    m_autosaver->setEnabled(on);
}

QString MainWindow::recoveryFilePath() const
{
    return m_autosaver->filePath();
}

bool MainWindow::offerRecovery()
{
    std::vector<RecoverySlot::Leftover> leftovers = RecoverySlot::leftovers(recoveryFolder());
    if (leftovers.empty())
        return false;
    auto *dialog = new RecoveryDialog(std::move(leftovers), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::finished, this, [this, dialog] {
        std::vector<RecoverySlot::Leftover> chosen = dialog->takeRecovered();
        int opened = 0;
        for (RecoverySlot::Leftover &leftover : chosen) {
            // The first in this window while it holds nothing of the user's; the others beside.
            const bool untouched = m_document->filePath().isEmpty() && m_document->isClean() &&
                                   m_document->undoStack()->count() == 0;
            MainWindow *target = this;
            if (!untouched || opened > 0) {
                target = new MainWindow;
                target->setAttribute(Qt::WA_DeleteOnClose);
                target->setAutosaveEnabled(m_autosaver->isEnabled());
                target->setAutoReplan(m_autoReplanAction->isChecked());
                target->move(pos() + QPoint(32, 32) * (opened + 1));
            }
            QString error;
            if (!target->recover(leftover, &error)) {
                if (target != this)
                    target->deleteLater();
                QMessageBox::warning(this, tr("Recover unsaved work"), error);
                continue;
            }
            ++opened;
            target->show();
        }
    });
    dialog->open();
    return true;
}

bool MainWindow::recover(RecoverySlot::Leftover &leftover, QString *error)
{
    auto project = readRecoveryProject(leftover.slot->filePath(), error);
    if (!project)
        return false;
    const RecoveryInfo &info = leftover.info;
    replaceDocument(std::move(*project), info.originalPath);
    // The original file as it was when the document last read or wrote it: a change since then
    // is offered for reload, and a save over it asks first.
    m_diskWatcher->track(info.originalPath, info.original);
    m_document->undoStack()->resetClean(); // modified: nothing of it is in the user's file
    m_autosaver->adopt(std::move(leftover.slot), info.changedAt);
    updateTitle();
    statusBar()->showMessage(
        tr("Recovered \u201c%1\u201d as it was at %2. It is not saved yet.")
            .arg(m_document->displayName(),
                 QLocale().toString(info.changedAt.toLocalTime(), QLocale::ShortFormat)),
        8000);
    if (m_autoReplanAction->isChecked() && m_policy->canPlan())
        m_replanTimer->start();
    return true;
}

QString MainWindow::diskNoticeText() const
{
    return m_diskNotice->isHidden() ? QString() : m_diskText->text();
}

void MainWindow::onChangedOnDisk()
{
    const QString name = m_document->displayName();
    if (!QFileInfo::exists(m_document->filePath())) {
        showDiskNotice(tr("\u201c%1\u201d was deleted or renamed by another program. Save writes "
                          "it again.")
                           .arg(name),
                       false, tr("&Dismiss"));
        return;
    }
    if (m_document->isClean()) {
        // Nothing here to lose: the window follows the file, as an editor does with a file it
        // has no changes to.
        QString error;
        if (loadFile(m_document->filePath(), &error)) {
            statusBar()->showMessage(
                tr("\u201c%1\u201d was changed by another program and has been reloaded.")
                    .arg(name),
                8000);
            return;
        }
        showDiskNotice(tr("\u201c%1\u201d was changed by another program and cannot be read now: "
                          "%2")
                           .arg(name, error),
                       true, tr("&Dismiss"));
        return;
    }
    showDiskNotice(tr("\u201c%1\u201d was changed by another program. Reload it to see that "
                      "version (the changes made here are lost), or keep your changes (saving "
                      "then asks before writing over the other version).")
                       .arg(name),
                   true, tr("Keep my &changes"));
}

void MainWindow::showDiskNotice(const QString &text, bool canReload, const QString &dismissText)
{
    m_diskText->setText(text);
    m_reloadButton->setVisible(canReload);
    m_dismissDiskButton->setText(dismissText);
    m_diskNotice->show();
}

void MainWindow::reloadFromDisk()
{
    QString error;
    if (!loadFile(m_document->filePath(), &error)) {
        showDiskNotice(
            tr("\u201c%1\u201d cannot be reloaded: %2").arg(m_document->displayName(), error), true,
            tr("&Dismiss"));
        return;
    }
    statusBar()->showMessage(tr("Reloaded %1.").arg(m_document->displayName()), 8000);
}

bool MainWindow::confirmSaveOverNewer()
{
    const QString path = m_document->filePath();
    if (m_diskWatcher->path() != QFileInfo(path).absoluteFilePath() ||
        !m_diskWatcher->isChangedOnDisk() || !QFileInfo::exists(path))
        return true; // as the document last saw it, or gone (then it is written again)
    QMessageBox box(QMessageBox::Warning, tr("Save project"),
                    tr("\u201c%1\u201d was changed by another program after it was opened here.")
                        .arg(m_document->displayName()),
                    QMessageBox::Cancel, this);
    box.setInformativeText(tr("Save over it? The other program's changes are lost."));
    QPushButton *over = box.addButton(tr("&Save over it"), QMessageBox::AcceptRole);
    box.setDefaultButton(QMessageBox::Cancel);
    box.exec();
    return box.clickedButton() == over;
}

} // namespace bs::widgets
