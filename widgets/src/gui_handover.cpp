#include "gui_handover.h"

#include <QCoreApplication>
#include <QMetaObject>
#include <QObject>

#include <algorithm>
#include <deque>
#include <mutex>

namespace bs::widgets::detail {

namespace {

//! Lives in the GUI thread; one queued drain() per task, so that a nested event loop (a modal
//! dialog shown by a task) runs later tasks as Qt's own queue would.
class HandOver : public QObject
{
    Q_OBJECT

public:
    void push(std::function<void()> task)
    {
        {
            const std::lock_guard lock(m_mutex);
            m_tasks.push_back(std::move(task));
        }
        // By name: the queued call is built inside Qt and carries no data of ours.
        QMetaObject::invokeMethod(this, "drain", Qt::QueuedConnection);
    }

public slots:
    void drain()
    {
        std::function<void()> task;
        {
            const std::lock_guard lock(m_mutex);
            if (m_tasks.empty())
                return;
            task = std::move(m_tasks.front());
            m_tasks.pop_front();
        }
        task();
    }

private:
    std::mutex m_mutex;
    std::deque<std::function<void()>> m_tasks;
};

HandOver *g_handOver = nullptr;

//! Creates the hand-over in the GUI thread as the application starts, before any worker thread
//! exists (so that its creation is ordered before every use, for ThreadSanitizer as for the
//! language); it lives as long as the process, since a task may be posted while the application
//! shuts down.
void createHandOver()
{
    if (!g_handOver)
        g_handOver = new HandOver;
}
Q_COREAPP_STARTUP_FUNCTION(createHandOver)

} // namespace

void postToGui(std::function<void()> task)
{
    Q_ASSERT(g_handOver); // created with the application
    g_handOver->push(std::move(task));
}

Workers::Workers()
    : m_alive(std::make_shared<Alive>(Alive{this}))
{}

void Workers::waitForDone()
{
    // A task already posted for one of these threads finds no owner and leaves it alone.
    m_alive->owner = nullptr;
    m_alive = std::make_shared<Alive>(Alive{this});
    for (QThread *thread : m_threads) {
        thread->wait();
        delete thread;
    }
    m_threads.clear();
}

bool Workers::finish(QThread *thread)
{
    const auto it = std::find(m_threads.begin(), m_threads.end(), thread);
    if (it == m_threads.end())
        return false;
    m_threads.erase(it);
    thread->wait(); // it has posted its result and is about to end
    delete thread;
    return true;
}

} // namespace bs::widgets::detail

#include "gui_handover.moc"
