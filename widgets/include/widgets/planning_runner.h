// Runs planner::plan() off the GUI thread. The input is copied into the run, progress comes back
// by queued signals at most ~25 times a second (with the current iterate, for the charts), a run
// is cancelled through an atomic flag, and every signal carries the document generation the run
// was started for, so that the window can drop what belongs to an older document.
#pragma once

#include "planner/plan.h"

#include <QMetaType>
#include <QObject>

#include <atomic>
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
    QString stage;
    std::shared_ptr<const planner::JointSpline> iterate; //!< the current iterate (may be empty)
};

//! A finished run (also a cancelled one).
struct PlanOutcome
{
    quint64 generation = 0;
    std::shared_ptr<const planner::PlanInput> input;
    std::shared_ptr<const planner::PlanResult> result;
};

class PlanningRunner : public QObject
{
    Q_OBJECT

public:
    //! At most one progress signal per this many milliseconds (25 per second).
    static constexpr int kProgressIntervalMs = 40;

    explicit PlanningRunner(QObject *parent = nullptr);
    //! Cancels a running plan and waits for its thread.
    ~PlanningRunner() override;

    //! Starts planning a copy of `input`; a run still going is cancelled (its result is dropped).
    void start(const planner::PlanInput &input, quint64 generation);
    //! Asks the current run to stop; it ends promptly with PlanStatus::Cancelled.
    void cancel();
    bool isRunning() const { return m_current != nullptr; }
    quint64 runningGeneration() const;

signals:
    void started(quint64 generation);
    void progress(const bs::widgets::PlanProgress &progress);
    void finished(const bs::widgets::PlanOutcome &outcome);
    //! isRunning() changed.
    void runningChanged(bool running);

private:
    struct Run;
    void onRunFinished(const std::shared_ptr<Run> &run, const PlanOutcome &outcome);

    std::shared_ptr<Run> m_current;
    QList<QThread *> m_threads;
};

} // namespace bs::widgets

Q_DECLARE_METATYPE(bs::widgets::PlanProgress)
Q_DECLARE_METATYPE(bs::widgets::PlanOutcome)
