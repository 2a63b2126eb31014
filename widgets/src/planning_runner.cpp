#include "widgets/planning_runner.h"

#include "gui_handover.h"

#include "model/session_input.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QPointer>
#include <QThread>

#include <exception>

namespace bs::widgets {

//! The state one run shares between the GUI thread and its worker thread.
struct PlanningRunner::Run
{
    quint64 generation = 0;
    bool search = false;
    std::atomic<bool> cancel{false};
};

namespace {

//! What an exception inside a run says, in the user's language.
QString failure(const std::exception_ptr &error)
{
    try {
        std::rethrow_exception(error);
    } catch (const std::exception &e) {
        return QCoreApplication::translate("bs::widgets::PlanningRunner",
                                           "The planner stopped with an internal error: %1")
            .arg(QString::fromLocal8Bit(e.what()));
    } catch (...) {
        return QCoreApplication::translate("bs::widgets::PlanningRunner",
                                           "The planner stopped with an unknown internal error.");
    }
}

} // namespace

PlanningRunner::PlanningRunner(QObject *parent)
    : QObject(parent)
{
    qRegisterMetaType<PlanProgress>();
    qRegisterMetaType<PlanOutcome>();
    qRegisterMetaType<SearchOutcome>();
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

bool PlanningRunner::isSearching() const
{
    return m_current && m_current->search;
}

void PlanningRunner::start(const planner::PlanInput &input, quint64 generation)
{
    auto copy = std::make_shared<const planner::PlanInput>(input);
    QPointer<PlanningRunner> self(this);
    launch(generation, false,
           [self, copy, generation,
            plan = m_plan](const planner::ProgressCallback &progress,
                           const std::atomic<bool> *cancel) -> std::function<void()> {
               PlanOutcome outcome;
               outcome.generation = generation;
               outcome.input = copy;
               try {
                   outcome.result =
                       std::make_shared<const planner::PlanResult>(plan(*copy, progress, cancel));
               } catch (...) {
                   planner::PlanResult error;
                   error.status = planner::PlanStatus::InputError;
                   error.message = failure(std::current_exception()).toStdString();
                   outcome.result = std::make_shared<const planner::PlanResult>(std::move(error));
               }
               return [self, outcome] {
                   if (self)
                       emit self->finished(outcome);
               };
           });
}

void PlanningRunner::startSession(const Project &project, const QString &projectPath,
                                  const QString &source, quint64 generation)
{
    auto copy = std::make_shared<const Project>(project);
    QPointer<PlanningRunner> self(this);
    launch(generation, false,
           [self, copy, projectPath, source, generation,
            session = m_session](const planner::ProgressCallback &progress,
                                 const std::atomic<bool> *cancel) -> std::function<void()> {
               PlanOutcome outcome;
               outcome.generation = generation;
               try {
                   QString error;
                   const auto input = toSessionInput(*copy, projectPath, source, &error);
                   if (!input) {
                       planner::PlanResult refused;
                       refused.status = planner::PlanStatus::InputError;
                       refused.message = error.toStdString();
                       outcome.error = error;
                       outcome.input = std::make_shared<const planner::PlanInput>();
                       outcome.result =
                           std::make_shared<const planner::PlanResult>(std::move(refused));
                   } else {
                       planner::SessionResult r = session(*input, progress, cancel);
                       outcome.input =
                           std::make_shared<const planner::PlanInput>(std::move(r.input));
                       outcome.result =
                           std::make_shared<const planner::PlanResult>(std::move(r.result));
                       outcome.segments = std::make_shared<const std::vector<planner::SegmentPlan>>(
                           std::move(r.segments));
                       outcome.sessionProblem = r.problem;
                   }
               } catch (...) {
                   planner::PlanResult error;
                   error.status = planner::PlanStatus::InputError;
                   error.message = failure(std::current_exception()).toStdString();
                   outcome.input = std::make_shared<const planner::PlanInput>();
                   outcome.result = std::make_shared<const planner::PlanResult>(std::move(error));
                   outcome.segments = std::make_shared<const std::vector<planner::SegmentPlan>>();
               }
               return [self, outcome] {
                   if (self)
                       emit self->finished(outcome);
               };
           });
}

void PlanningRunner::startSearch(const planner::PlanInput &input, quint64 generation)
{
    auto copy = std::make_shared<const planner::PlanInput>(input);
    QPointer<PlanningRunner> self(this);
    launch(generation, true,
           [self, copy, generation](const planner::ProgressCallback &progress,
                                    const std::atomic<bool> *cancel) -> std::function<void()> {
               SearchOutcome outcome;
               outcome.generation = generation;
               try {
                   outcome.result = planner::shortestFeasibleTime(*copy, progress, cancel);
               } catch (...) {
                   outcome.result = {};
                   outcome.result.status = planner::PlanStatus::InputError;
                   outcome.result.message = failure(std::current_exception()).toStdString();
               }
               return [self, outcome] {
                   if (self)
                       emit self->searchFinished(outcome);
               };
           });
}

void PlanningRunner::launch(quint64 generation, bool search,
                            std::function<std::function<void()>(const planner::ProgressCallback &,
                                                                const std::atomic<bool> *)>
                                work)
{
    const bool wasRunning = isRunning();
    if (m_current)
        m_current->cancel = true; // its thread ends soon; its signals are ignored below

    auto run = std::make_shared<Run>();
    run->generation = generation;
    run->search = search;
    m_current = run;
    QPointer<PlanningRunner> self(this);

    QThread *thread = QThread::create([self, run, work = std::move(work)] {
        QElapsedTimer sinceReport;
        sinceReport.start();
        bool reported = false;
        planner::PlanStage lastStage = planner::PlanStage::FirstSolve;
        auto onProgress = [&](const planner::Progress &p) {
            // Throttled here, in the worker: building the iterate costs a spline solve. A new
            // stage is always reported (the shortest-time search may take only milliseconds).
            if (reported && p.stage == lastStage && sinceReport.elapsed() < kProgressIntervalMs)
                return;
            if (run->cancel)
                return;
            reported = true;
            lastStage = p.stage;
            sinceReport.restart();
            PlanProgress report;
            report.generation = run->generation;
            report.evaluation = p.evaluation;
            report.objective = p.objective;
            report.worstViolation = p.worstViolation;
            report.stage = p.stage;
            report.fraction = p.fraction;
            // Progress::iterate refers to the planner's working state: build the copy now,
            // during the callback, and send only the copy.
            if (p.iterate)
                report.iterate = std::make_shared<const planner::JointSpline>(p.iterate());
            detail::postToGui([self, run, report] {
                if (self && self->m_current == run)
                    emit self->progress(report);
            });
        };
        // work() turns what the planner throws into an error result.
        const std::function<void()> deliver = work(onProgress, &run->cancel);
        detail::postToGui([self, run, deliver] {
            if (self)
                self->onRunFinished(run, deliver);
        });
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

void PlanningRunner::onRunFinished(const std::shared_ptr<Run> &run,
                                   const std::function<void()> &deliver)
{
    if (run != m_current)
        return; // superseded by a newer start(): nobody waits for this one
    m_current.reset();
    deliver();
    emit runningChanged(false);
}

} // namespace bs::widgets
