#include "autosaver.h"

#include "disk_watcher.h"
#include "model/atomic_file.h"
#include "model/document.h"

#include <QFile>
#include <QFileInfo>
#include <QTimer>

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
    m_workers.waitForDone();
    if (!m_removeAfterWrite.isEmpty())
        QFile::remove(m_removeAfterWrite);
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
    // Removing a file is quick; only a write in flight must end first, or it would bring the
    // file back.
    if (m_writing)
        m_removeAfterWrite = m_slot->filePath();
    else
        QFile::remove(m_slot->filePath());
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
    // A copy: the document goes on changing on the GUI thread meanwhile.
    m_workers.run(
        [path = m_slot->filePath(), info, project = m_document->project()] {
            Written result;
            result.ok = writeFileAtomically(
                path, recoveryFileContents(info, serializeProject(project)), &result.error);
            return result;
        },
        [this](const Written &result) {
            m_writing = false;
            if (!m_removeAfterWrite.isEmpty()) {
                QFile::remove(m_removeAfterWrite);
                m_removeAfterWrite.clear();
            }
            const bool sayIt = result.ok || !m_failed;
            m_failed = !result.ok;
            if (sayIt)
                emit written(result.ok, result.error);
            if (m_again) {
                m_again = false;
                write();
            }
        });
}

} // namespace bs::widgets
