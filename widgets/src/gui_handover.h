// The hand-over of a worker thread's result or progress to the GUI thread (internal): the one
// way the widgets' workers (planning, export, the 3D view's scene, the pose track, a segment's
// preview) reach the GUI.
//
// Qt's event queue would carry a queued call as well, but Debian's Qt is not built for
// ThreadSanitizer, which cannot see the queue's locking and would report every hand-over as a
// race (the tsan preset). Here the task passes through a std::mutex that ThreadSanitizer sees,
// so that everything the worker wrote before the hand-over is ordered before the task runs, and a
// real race around it is still reported.
#pragma once

#include <QThread>

#include <functional>
#include <memory>
#include <type_traits>
#include <vector>

namespace bs::widgets::detail {

//! Runs `task` on the GUI thread's event loop, later, in the order of the calls; callable from
//! any thread. A task that needs its receiver checks it itself (a QPointer captured by value).
void postToGui(std::function<void()> task);

//! The worker threads of one owner on the GUI thread (a dialog, a view): run() does `work` on a
//! thread of its own and hands its result to `done` on the GUI thread (through postToGui), in the
//! order the work finishes. The owner drops stale results itself (a generation number). When the
//! owner goes, so does this: its destructor waits for the threads still running and drops their
//! results, so `done` may use the owner freely. Threads are started by pthread_create and joined
//! by wait(), which ThreadSanitizer sees; Qt's thread pool hands work over in ways it does not.
//! `work` must not throw (the readers and writers it runs report failures in their result).
class Workers
{
public:
    Workers();
    ~Workers() { waitForDone(); }
    Workers(const Workers &) = delete;
    Workers &operator=(const Workers &) = delete;

    template <typename Work, typename Done> void run(Work work, Done done)
    {
        using Result = std::invoke_result_t<Work &>;
        QThread *thread = QThread::create([alive = m_alive, work, done]() mutable {
            auto result = std::make_shared<Result>(work());
            QThread *self = QThread::currentThread();
            postToGui([alive, self, result, done]() mutable {
                // Gone: the owner waited for this thread, deleted it and wants no result.
                if (alive->owner && alive->owner->finish(self))
                    done(std::move(*result));
            });
        });
        m_threads.push_back(thread);
        thread->start();
    }

    //! The number of threads still running or whose result is not yet handed over.
    int count() const { return int(m_threads.size()); }

    //! Waits for every thread; their results are dropped.
    void waitForDone();

private:
    struct Alive
    {
        Workers *owner;
    };

    bool finish(QThread *thread); //!< joins and deletes it; false if it is not one of ours

    std::shared_ptr<Alive> m_alive;
    std::vector<QThread *> m_threads;
};

} // namespace bs::widgets::detail
