// The main window: via points, platform and time policy on the left; the summary strip and the
// four charts on the right; planning on a worker thread, replanning shortly after each edit.
#pragma once

#include "model/recovery.h"
#include "model/session.h"
#include "planner/forward_kinematics.h"
#include "widgets/motion_exporter.h"
#include "widgets/planning_runner.h"

#include <QElapsedTimer>
#include <QMainWindow>

#include <atomic>
#include <memory>
#include <optional>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QShortcut;
class QSplitter;
class QTimer;
class QUndoView;

namespace bs {
class Document;
class ViaPointModel;
} // namespace bs

namespace bs::widgets {

class AssessDialog;
class Autosaver;
class DiskWatcher;
class PlanCharts;
class PlatformView;
class PlaybackClock;
class SegmentForm;
class SessionTimeline;
class SummaryStrip;
class TimePolicyPanel;
class TransportBar;
class ViaPointEditor;
struct Preferences;

class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    //! Opens a project file; on failure the document is unchanged and `error` says why.
    bool openFile(const QString &path, QString *error = nullptr);

    //! Autosave (issue 14): while the document has unsaved changes, a copy goes to this window's
    //! recovery file (model/recovery.h) the Preferences' delay after a change; a save, undoing
    //! to what was saved, or a clean close removes it. Off by default (the headless screenshot);
    //! the program turns it on for its windows.
    void setAutosaveEnabled(bool on);
    //! The recovery file of this window ("" before its first autosave).
    QString recoveryFilePath() const;
    //! Offers the leftovers of a crash in the recovery folder (RecoveryDialog, window-modal).
    //! Each one the user recovers opens in a window, marked modified: the first in this one when
    //! it holds an untouched new document, the others in new windows (deleted on close). Returns
    //! false, showing nothing, when there are none.
    bool offerRecovery();
    //! Shows the document of a crash's leftover: modified, with its original file for Save (which
    //! is not touched), and the leftover as this window's recovery file. On failure the document
    //! is unchanged, the leftover kept, and `error` says why.
    bool recover(RecoverySlot::Leftover &leftover, QString *error = nullptr);
    //! The note above the window about the document's file changed on disk by another program:
    //! its Reload button and its text ("" while it is hidden).
    QPushButton *reloadButton() const { return m_reloadButton; }
    QString diskNoticeText() const;
    //! Starts planning the document as it is now. Returns false, and says why in place, when the
    //! input cannot be planned (T < T_min, a via point out of reach, ...).
    bool plan();
    void cancelPlan();
    void setAutoReplan(bool on);

    Document *document() const { return m_document; }
    ViaPointModel *viaPointModel() const { return m_model; }
    ViaPointEditor *viaPointEditor() const { return m_editor; }
    TimePolicyPanel *policyPanel() const { return m_policy; }
    PlanCharts *charts() const { return m_charts; }
    //! The session's timeline strip above the charts and the selected segment's form.
    SessionTimeline *timeline() const { return m_timeline; }
    SegmentForm *segmentForm() const { return m_segmentForm; }
    SummaryStrip *summary() const { return m_summary; }
    //! The one clock: the cursor time of the charts and the 3D view, and playback.
    PlaybackClock *clock() const { return m_clock; }
    TransportBar *transport() const { return m_transport; }
    //! The 3D view, in its dock (View > 3D view).
    PlatformView *platformView() const { return m_view3d; }
    //! View > 3D view: shows and hides its dock.
    QAction *platformViewAction() const { return m_view3dAction; }
    //! The platform pose along the plan on display, once computed off the GUI thread
    //! (poseTrackShown() follows every plan shown); null without one.
    std::shared_ptr<const planner::PoseTrack> poseTrack() const { return m_track; }
    //! A pose track is being computed for the plan on display.
    bool isPoseTrackPending() const { return m_trackPending; }
    PlanningRunner *runner() const { return m_runner; }
    //! The plan on display (the last finished one of a current document), if any.
    const std::optional<PlanOutcome> &shownPlan() const { return m_shown; }
    //! The text of the message above the charts ("" when there is none).
    QString issueText() const;
    QAction *planAction() const { return m_planAction; }
    QAction *cancelAction() const { return m_cancelAction; }
    QAction *fixAction() const { return m_fixAction; }
    //! Plan > Find the shortest feasible time (also the button beside T_min).
    QAction *findShortestTimeAction() const { return m_findTimeAction; }
    //! Starts the search for the shortest feasible total time on the worker; false, with the
    //! reason in the status bar, when the document cannot be searched. The result is offered
    //! as a one-click fix (fixAction()); a cancelled search offers nothing.
    bool findShortestTime();
    QAction *exportMotionAction() const { return m_exportMotionAction; }
    //! Why the motion cannot be exported now ("" when it can): also the export action's tooltip
    //! and status tip, and what the status bar says when its shortcut is pressed meanwhile.
    QString exportBlockReason() const { return m_exportBlockReason; }
    //! The status-bar label (planning stage and step, the last plan's time, ...).
    QString statusText() const;
    //! The progress bar shown while planning (0..kProgressSteps).
    QProgressBar *progressBar() const { return m_progress; }
    static constexpr int kProgressSteps = 1000;
    //! Edit > VR scene (opens the SceneDialog).
    QAction *sceneAction() const { return m_sceneAction; }
    //! File > Import recording (issue 13): opens a RecordingImportDialog (window-modal); on
    //! Import the recording's project replaces the document, unsaved, and is planned.
    QAction *importRecordingAction() const { return m_importRecordingAction; }
    //! Tools > Assess balance: shows the AssessDialog (one, kept while the window lives).
    QAction *assessAction() const { return m_assessAction; }
    //! The line under the platform summary naming the linked scene.
    QString sceneSummaryText() const;
    //! Exports the shown plan (File > Export motion without the dialog); motionExported()
    //! follows. False, with the reason in the status bar, when there is no current feasible plan.
    bool exportMotionTo(const QString &path, MotionFormat format, double rateHz);

    //! Why each segment of a session plan failed, in the user's language ("" where it did not).
    static std::vector<QString> segmentMessages(const std::vector<planner::SegmentPlan> &plans,
                                                const std::vector<Segment> &segments);

signals:
    //! A run ended and its result is shown (not emitted for a dropped, stale result).
    void planShown();
    //! The pose track of the plan on display is ready (also when it could not be computed, or
    //! there is no motion): the pose charts and the 3D view show it.
    void poseTrackShown();
    //! An export started by exportMotionTo() or the dialog ended.
    void motionExported(bool ok, const QString &message);
    //! An autosave to the recovery file ended: `ok`, or `message` says why not.
    void autosaved(bool ok, const QString &message);

protected:
    void showEvent(QShowEvent *event) override;
    void closeEvent(QCloseEvent *event) override;

private:
    void buildActions();
    void buildMenus();
    void buildLayout();
    void readSettings();
    void writeSettings();

    void newFromPreset(const QString &preset);
    //! openFile() without the recent-files list (a reload).
    bool loadFile(const QString &path, QString *error);
    //! The document's file changed on disk: reloaded quietly when the document has no changes,
    //! else offered for reload in the note above the window.
    void onChangedOnDisk();
    void showDiskNotice(const QString &text, bool canReload, const QString &dismissText);
    void reloadFromDisk();
    //! The document's file is newer on disk than the document's: asks before a save over it.
    bool confirmSaveOverNewer();
    void open();
    bool save();
    bool saveAs();
    bool maybeSave();
    void importCsv();
    void importRecording();
    void assess();
    //! Shows `project` as the document, of `filePath` (none after New from preset or an
    //! import): the old plan, charts, timeline and summary go.
    void replaceDocument(Project project, const QString &filePath = {});
    void exportPng();
    void exportCsv();
    void exportMotion();
    void updateExportAction();
    void editPlatform();
    void editBoundary();
    void editScene();
    void editPreferences();
    void about();

    void addRecentFile(const QString &path);
    void rebuildRecentMenu();
    void updateTitle();
    void updatePlatformSummary();
    void updateSceneSummary();
    void onDocumentChanged();
    //! The timeline selected segment `index`: its form, and its script in the table.
    void onSegmentSelected(int index);
    //! Which panels the left side shows: the segment form for a session, the via points and the
    //! time policy for a script (or a via_points segment).
    void updateSessionPanels();
    //! The scene's cues and, for a planned session, the segments' cues at their starts.
    void updateChartCues();
    void onProgress(const PlanProgress &progress);
    void onFinished(const PlanOutcome &outcome);
    void onSearchFinished(const SearchOutcome &outcome);
    //! The plan on display no longer matches the document: greyed charts with `reason`.
    void markOutOfDate(const QString &reason);
    //! After a plan run that was cancelled (or replaced by a search): the plan shown before it
    //! comes back, out of date unless the document is as it was then; without one, nothing,
    //! and the summary says `noPlan`.
    void showPlanBeforeRun(const QString &noPlan);
    //! The plan on display (m_shown) to the clock and the 3D view, and its pose track, computed
    //! on a worker thread, to the pose charts and the 3D view.
    void showMotion();
    //! The pose track of a plan, computed off the GUI thread (none when a pose was not found).
    struct Tracked
    {
        std::optional<planner::PoseTrack> track;
        double failedAt = 0.0; //!< [s] where no pose was found
    };
    //! Shows the pose track of run `run` unless a later plan replaced it.
    void showPoseTrack(quint64 run, const std::shared_ptr<const planner::JointSpline> &spline,
                       const planner::Geometry &geometry, Tracked tracked);
    //! The platform, its limits and the linked scene to the 3D view.
    void updatePlatformView();
    void showIssue(const QString &text, bool error, const QString &fixText = {});
    void hideIssue();

    Document *m_document = nullptr;
    ViaPointModel *m_model = nullptr;
    PlanningRunner *m_runner = nullptr;
    MotionExporter *m_exporter = nullptr;
    static constexpr qint64 kIterateRedrawMs = 200; //!< curves of a running plan: 5 redraws/s
    QElapsedTimer m_iterateDrawn;
    ViaPointEditor *m_editor = nullptr;
    TimePolicyPanel *m_policy = nullptr;
    PlanCharts *m_charts = nullptr;
    SummaryStrip *m_summary = nullptr;
    SessionTimeline *m_timeline = nullptr;
    SegmentForm *m_segmentForm = nullptr;
    QWidget *m_segmentBox = nullptr, *m_pointsBox = nullptr, *m_policyBox = nullptr;
    QLabel *m_platformSummary = nullptr;
    QLabel *m_reachSummary = nullptr;
    QLabel *m_sceneSummary = nullptr;
    QWidget *m_issue = nullptr;
    QWidget *m_diskNotice = nullptr;
    QLabel *m_diskText = nullptr;
    QPushButton *m_reloadButton = nullptr, *m_dismissDiskButton = nullptr;
    DiskWatcher *m_diskWatcher = nullptr;
    Autosaver *m_autosaver = nullptr;
    QLabel *m_issueText = nullptr;
    QPushButton *m_issueButton = nullptr;
    QSplitter *m_splitter = nullptr;
    PlaybackClock *m_clock = nullptr;
    TransportBar *m_transport = nullptr;
    PlatformView *m_view3d = nullptr;
    QDockWidget *m_viewDock = nullptr;
    QAction *m_view3dAction = nullptr;
    //! The pose track of the plan on display, the run computing it, and that run's cancel flag.
    std::shared_ptr<const planner::PoseTrack> m_track;
    quint64 m_trackRun = 0;
    bool m_trackPending = false;
    std::shared_ptr<std::atomic<bool>> m_trackCancel;
    QString m_viewScenePath, m_viewSceneNode; //!< the scene given to the 3D view
    QUndoView *m_undoView = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_statusLabel = nullptr;
    QTimer *m_replanTimer = nullptr;
    QMenu *m_recentMenu = nullptr;
    QMenu *m_newMenu = nullptr;

    QAction *m_openAction = nullptr, *m_saveAction = nullptr, *m_saveAsAction = nullptr,
            *m_importAction = nullptr, *m_exportPngAction = nullptr, *m_exportCsvAction = nullptr,
            *m_exportMotionAction = nullptr, *m_quitAction = nullptr, *m_undoAction = nullptr,
            *m_redoAction = nullptr, *m_platformAction = nullptr, *m_boundaryAction = nullptr,
            *m_preferencesAction = nullptr, *m_planAction = nullptr, *m_cancelAction = nullptr,
            *m_autoReplanAction = nullptr, *m_baselineAction = nullptr,
            *m_resetZoomAction = nullptr, *m_aboutAction = nullptr, *m_fixAction = nullptr,
            *m_historyAction = nullptr, *m_sceneAction = nullptr, *m_findTimeAction = nullptr,
            *m_importRecordingAction = nullptr, *m_assessAction = nullptr;
    AssessDialog *m_assessDialog = nullptr;
    //! Ctrl+E while the export action is disabled (a disabled action swallows its shortcut):
    //! says why in the status bar.
    QShortcut *m_exportShortcut = nullptr;
    QString m_exportBlockReason;

    std::optional<PlanOutcome> m_shown;
    std::unique_ptr<Preferences> m_preferences;
    double m_fixTime = 0.0;            //!< the total time the one-click fix sets [s]
    bool m_sizeSplitterOnShow = false; //!< first start: size the splitter at the final width
};

} // namespace bs::widgets
