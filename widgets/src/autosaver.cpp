#include "autosaver.h"

#include "disk_watcher.h"
#include "model/atomic_file.h"
#include "model/document.h"

#include <QFile>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

namespace bs::widgets {

namespace {

struct Written
{
    bool ok = false;
    QString error;
};

} // namespace

Autosaver::Autosaver(Document *document, const DiskWatcher *original, QObject *parent)
    : QObject(parent)
    , m_document(document)
    , m_original(original)
    , m_timer(new QTimer(this))
{
    m_thread.setMaxThreadCount(1);
    m_timer->setObjectName(QStringLiteral("autosaveTimer"));
    m_timer->setSingleShot(true);
    connect(m_timer, &QTimer::timeout, this, &Autosaver::write);
    connect(m_document, &Document::changed, this, &Autosaver::onChanged);
    connect(m_document, &Document::cleanChanged, this, [this](bool clean) {
        if (clean)
            discard(); // saved, or undone to what was saved: nothing to recover
    });
}

Autosaver::~Autosaver()
{
    m_thread.waitForDone();
}

void Autosaver::setEnabled(bool on)
{
    m_enabled = on;
    if (!on)
        discard();
    else if (!m_document->isClean())
        m_timer->start();
}

void Autosaver::setDelayMs(int ms)
{
    m_timer->setInterval(ms);
}

void Autosaver::adopt(std::unique_ptr<RecoverySlot> slot, const QDateTime &changedAt)
{
    discard();
    m_slot = std::move(slot);
    m_changedAt = changedAt;
}

void Autosaver::discard()
{
    m_timer->stop();
    m_again = false;
    if (!m_slot)
        return;
    const QString path = m_slot->filePath();
    m_thread.start([path] { QFile::remove(path); });
}

QString Autosaver::filePath() const
{
    return m_slot ? m_slot->filePath() : QString();
}

void Autosaver::onChanged()
{
    // Sent before the undo stack moves on (so isClean() is not known yet): write() checks.
    m_changedAt = QDateTime::currentDateTimeUtc();
    // Not restarted by later changes: while the user keeps editing, a copy still goes out every
    // delay.
    if (m_enabled && !m_timer->isActive())
        m_timer->start();
}

void Autosaver::write()
{
    if (!m_enabled || m_document->isClean())
        return;
    if (m_writing) {
        m_again = true;
        return;
    }
    if (!m_slot) {
        QString error;
        m_slot = RecoverySlot::create(recoveryFolder(), &error);
        if (!m_slot) {
            emit written(false, error);
            return;
        }
    }
    const QString original = m_document->filePath().isEmpty()
                                 ? QString()
                                 : QFileInfo(m_document->filePath()).absoluteFilePath();
    RecoveryInfo info{original, m_document->displayName(), m_changedAt,
                      m_original->path() == original ? m_original->known() : DiskStamp{}};
    m_writing = true;
    auto *watcher = new QFutureWatcher<Written>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher] {
        watcher->deleteLater();
        m_writing = false;
        const Written result = watcher->result();
        const bool sayIt = result.ok || !m_failed;
        m_failed = !result.ok;
        if (sayIt)
            emit written(result.ok, result.error);
        if (m_again) {
            m_again = false;
            write();
        }
    });
    // A copy: the document goes on changing on the GUI thread meanwhile.
    watcher->setFuture(QtConcurrent::run(&m_thread, [path = m_slot->filePath(), info,
                                                     project = m_document->project()] {
        Written result;
        result.ok = writeFileAtomically(path, recoveryFileContents(info, serializeProject(project)),
                                        &result.error);
        return result;
    }));
}

} // namespace bs::widgets
