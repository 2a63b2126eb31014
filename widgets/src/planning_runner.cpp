#include "widgets/planning_runner.h"

#include <QElapsedTimer>
#include <QPointer>
#include <QThread>

namespace bs::widgets {

//! The state one run shares between the GUI thread and its worker thread.
struct PlanningRunner::Run
{
    quint64 generation = 0;
    std::atomic<bool> cancel{false};
};

PlanningRunner::PlanningRunner(QObject *parent)
    : QObject(parent)
{
    qRegisterMetaType<PlanProgress>();
    qRegisterMetaType<PlanOutcome>();
}

PlanningRunner::~PlanningRunner()
{
    if (m_current)
        m_current->cancel = true;
    for (QThread *thread : std::as_const(m_threads)) {
        thread->wait();
        delete thread;
    }
}

quint64 PlanningRunner::runningGeneration() const
{
    return m_current ? m_current->generation : 0;
}

void PlanningRunner::start(const planner::PlanInput &input, quint64 generation)
{
    const bool wasRunning = isRunning();
    if (m_current)
        m_current->cancel = true; // its thread ends soon; its signals are ignored below

    auto run = std::make_shared<Run>();
    run->generation = generation;
    m_current = run;
    auto copy = std::make_shared<const planner::PlanInput>(input);
    QPointer<PlanningRunner> self(this);

    QThread *thread = QThread::create([self, run, copy] {
        QElapsedTimer sinceReport;
        sinceReport.start();
        bool reported = false;
        auto onProgress = [&](const planner::Progress &p) {
            // Throttled here, in the worker: building the iterate costs a spline solve.
            if (reported && sinceReport.elapsed() < kProgressIntervalMs)
                return;
            if (run->cancel)
                return;
            reported = true;
            sinceReport.restart();
            PlanProgress report;
            report.generation = run->generation;
            report.evaluation = p.evaluation;
            report.objective = p.objective;
            report.worstViolation = p.worstViolation;
            report.stage = QString::fromUtf8(p.stage);
            if (p.iterate)
                report.iterate = std::make_shared<const planner::JointSpline>(p.iterate());
            QMetaObject::invokeMethod(
                self,
                [self, run, report] {
                    if (self && self->m_current == run)
                        emit self->progress(report);
                },
                Qt::QueuedConnection);
        };
        PlanOutcome outcome;
        outcome.generation = run->generation;
        outcome.input = copy;
        outcome.result = std::make_shared<const planner::PlanResult>(
            planner::plan(*copy, onProgress, &run->cancel));
        QMetaObject::invokeMethod(
            self,
            [self, run, outcome] {
                if (self)
                    self->onRunFinished(run, outcome);
            },
            Qt::QueuedConnection);
    });
    m_threads << thread;
    connect(thread, &QThread::finished, this, [this, thread] {
        m_threads.removeOne(thread);
        thread->deleteLater();
    });
    thread->start();
    emit started(generation);
    if (!wasRunning)
        emit runningChanged(true);
}

void PlanningRunner::cancel()
{
    if (m_current)
        m_current->cancel = true;
}

void PlanningRunner::onRunFinished(const std::shared_ptr<Run> &run, const PlanOutcome &outcome)
{
    if (run != m_current)
        return; // superseded by a newer start(): nobody waits for this one
    m_current.reset();
    emit finished(outcome);
    emit runningChanged(false);
}

} // namespace bs::widgets
