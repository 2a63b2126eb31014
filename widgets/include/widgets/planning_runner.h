// Runs planner::plan(), planner::planSession() or planner::shortestFeasibleTime() off the GUI
// thread. The input is copied
// into the run, progress comes back by queued signals at most ~25 times a second (with a copy of
// the current iterate, for the charts), a run is cancelled through an atomic flag, and every
// signal carries the document generation the run was started for, so that the window can drop
// what belongs to an older document. An exception inside a run becomes an error result.
#pragma once

#include "model/project.h"
#include "planner/plan.h"
#include "planner/session.h"

#include <QMetaType>
#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>

class QThread;

namespace bs::widgets {

//! One progress report of a run, as the GUI thread receives it.
struct PlanProgress
{
    quint64 generation = 0;
    int evaluation = 0;
    double objective = 0.0;
    double worstViolation = 0.0;
    planner::PlanStage stage = planner::PlanStage::FirstSolve;
    double fraction = 0.0; //!< share of the run done, 0..1; never decreases within a run
    //! A copy of the current iterate, built in the worker during the planner's callback (the
    //! only time Progress::iterate may be called); empty when the stage has none.
    std::shared_ptr<const planner::JointSpline> iterate;
};

//! A finished run (also a cancelled one). For a session, `input` and `result` are the joined
//! problem and its plan (SessionResult::input and ::result: charts, summary and export take
//! them as any plan) and `segments` says what became of each segment; null for a single script.
struct PlanOutcome
{
    quint64 generation = 0;
    std::shared_ptr<const planner::PlanInput> input;
    std::shared_ptr<const planner::PlanResult> result;
    std::shared_ptr<const std::vector<planner::SegmentPlan>> segments;
    //! A session the model could not resolve into the planner's terms: one line naming the
    //! file, the segment, the field and the value (toSessionInput); "" otherwise.
    QString error;
    //! A session's problem as a whole (SessionResult::problem).
    planner::SessionResult::Problem sessionProblem = planner::SessionResult::Problem::None;
};

//! A finished shortest-time search (also a cancelled one).
struct SearchOutcome
{
    quint64 generation = 0;
    planner::ShortestTime result;
};

class PlanningRunner : public QObject
{
    Q_OBJECT

public:
    //! At most one progress signal per this many milliseconds (25 per second), and one for
    //! each new stage.
    static constexpr int kProgressIntervalMs = 40;

    explicit PlanningRunner(QObject *parent = nullptr);
    //! Cancels a running plan and waits for its thread.
    ~PlanningRunner() override;

    //! Starts planning a copy of `input`; a run still going is cancelled (its result is dropped).
    void start(const planner::PlanInput &input, quint64 generation);
    //! Plans a copy of the session `project` with the rules of start(): on the worker, the
    //! model resolves it (toSessionInput: records and recordings read relative to
    //! `projectPath`, generators sampled, which may take longer than the GUI thread may wait),
    //! then planner::planSession() plans it. finished() follows with PlanOutcome::segments set,
    //! or with PlanOutcome::error when the project could not be resolved.
    void startSession(const Project &project, const QString &projectPath, const QString &source,
                      quint64 generation);
    //! Starts planner::shortestFeasibleTime() on a copy of `input` (the search starts at its
    //! total time); like start(), it replaces a run still going. searchFinished() follows.
    void startSearch(const planner::PlanInput &input, quint64 generation);
    //! The current run is a shortest-time search.
    bool isSearching() const;
    //! Asks the current run to stop; it ends promptly with PlanStatus::Cancelled.
    void cancel();
    bool isRunning() const { return m_current != nullptr; }
    //! What start() runs on the worker: planner::plan unless replaced (tests replace it with one
    //! that throws, to check that an exception becomes an error result).
    using PlanFunction = std::function<planner::PlanResult(
        const planner::PlanInput &, const planner::ProgressCallback &, const std::atomic<bool> *)>;
    void setPlanFunction(PlanFunction function) { m_plan = std::move(function); }
    //! What startSession() runs on the worker: planner::planSession unless replaced (tests).
    using SessionFunction = std::function<planner::SessionResult(const planner::SessionInput &,
                                                                 const planner::ProgressCallback &,
                                                                 const std::atomic<bool> *)>;
    void setSessionFunction(SessionFunction function) { m_session = std::move(function); }
    quint64 runningGeneration() const;

signals:
    void started(quint64 generation);
    void progress(const bs::widgets::PlanProgress &progress);
    void finished(const bs::widgets::PlanOutcome &outcome);
    void searchFinished(const bs::widgets::SearchOutcome &outcome);
    //! isRunning() changed.
    void runningChanged(bool running);

private:
    struct Run;
    //! Runs `work` on a new thread as the current run; `work` gets the throttled progress
    //! callback and the cancel flag and returns what to deliver on the GUI thread.
    void launch(quint64 generation, bool search,
                std::function<std::function<void()>(const planner::ProgressCallback &,
                                                    const std::atomic<bool> *)>
                    work);
    void onRunFinished(const std::shared_ptr<Run> &run, const std::function<void()> &deliver);

    PlanFunction m_plan =
        [](const planner::PlanInput &input, const planner::ProgressCallback &progress,
           const std::atomic<bool> *cancel) { return planner::plan(input, progress, cancel); };
    SessionFunction m_session = [](const planner::SessionInput &input,
                                   const planner::ProgressCallback &progress,
                                   const std::atomic<bool> *cancel) {
        return planner::planSession(input, progress, cancel);
    };
    std::shared_ptr<Run> m_current;
    QList<QThread *> m_threads;
};

} // namespace bs::widgets

Q_DECLARE_METATYPE(bs::widgets::PlanProgress)
Q_DECLARE_METATYPE(bs::widgets::PlanOutcome)
Q_DECLARE_METATYPE(bs::widgets::SearchOutcome)
