#include "disk_watcher.h"

#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QTimer>

namespace bs::widgets {

namespace {

//! Another program may write a file in several steps: it is compared once they have settled [ms].
constexpr int kSettleMs = 200;

} // namespace

DiskWatcher::DiskWatcher(QObject *parent)
    : QObject(parent)
    , m_watcher(new QFileSystemWatcher(this))
    , m_settle(new QTimer(this))
{
    m_settle->setObjectName(QStringLiteral("settleTimer"));
    m_settle->setSingleShot(true);
    m_settle->setInterval(kSettleMs);
    connect(m_settle, &QTimer::timeout, this, &DiskWatcher::settle);
    connect(m_watcher, &QFileSystemWatcher::fileChanged, this, [this] {
        watch(); // a replaced file is no longer watched
        m_settle->start();
    });
    connect(m_watcher, &QFileSystemWatcher::directoryChanged, this, [this] {
        watch(); // the file may be back under its name
        m_settle->start();
    });
}

void DiskWatcher::track(const QString &path)
{
    track(path, DiskStamp::of(path));
}

void DiskWatcher::track(const QString &path, const DiskStamp &known)
{
    const QString absolute = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
    if (absolute != m_path) {
        if (!m_watcher->files().isEmpty())
            m_watcher->removePaths(m_watcher->files());
        if (!m_watcher->directories().isEmpty())
            m_watcher->removePaths(m_watcher->directories());
        m_path = absolute;
    }
    // The same file kept watched: the notifications of the window's own save still come, and
    // find the file as the document wrote it.
    m_known = known;
    m_reported = known;
    watch();
    if (isChangedOnDisk())
        m_settle->start(); // changed since `known`: reported once the event loop runs
}

bool DiskWatcher::isChangedOnDisk() const
{
    return !m_path.isEmpty() && DiskStamp::of(m_path) != m_known;
}

void DiskWatcher::acknowledge()
{
    m_reported = DiskStamp::of(m_path);
}

void DiskWatcher::watch()
{
    if (m_path.isEmpty())
        return;
    const QString folder = QFileInfo(m_path).absolutePath();
    if (!m_watcher->directories().contains(folder))
        m_watcher->addPath(folder);
    if (!m_watcher->files().contains(m_path) && QFileInfo::exists(m_path))
        m_watcher->addPath(m_path);
}

void DiskWatcher::settle()
{
    if (m_path.isEmpty())
        return;
    const DiskStamp now = DiskStamp::of(m_path);
    if (now == m_known || now == m_reported)
        return; // our own save, or a change the user has seen
    m_reported = now;
    emit changedOnDisk();
}

} // namespace bs::widgets
