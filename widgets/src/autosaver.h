// The window's autosave (issue 14): a delay after the first change since the last write, a copy of
// the document goes to the window's recovery file (model/recovery.h), never to the user's file.
// The project is copied on the GUI thread (0.3 ms for 72 000 via points); it is serialised and
// written atomically on the autosave thread (0.7 s and 26 ms for those: docs/benchmarks.md). The
// writes and removals run one after another, in order, so a removal is never undone by a write
// still in flight.
#pragma once

#include "gui_handover.h"
#include "model/recovery.h"

#include <QDateTime>
#include <QObject>

#include <memory>

class QTimer;

namespace bs {
class Document;
}

namespace bs::widgets {

class DiskWatcher;

class Autosaver : public QObject
{
    Q_OBJECT

public:
    //! Autosaves `document`; `original` says what its file looked like when last read or written.
    Autosaver(Document *document, const DiskWatcher *original, QObject *parent = nullptr);
    ~Autosaver() override; //!< waits for the write or removal in flight

    //! Off (the default) nothing is written; turned off, the recovery file goes.
    void setEnabled(bool on);
    bool isEnabled() const { return m_enabled; }
    //! How long after the first change since the last write the next write starts [ms].
    void setDelayMs(int ms);
    //! Takes over a crash's leftover: its file is the recovery file of the recovered document,
    //! changed at `changedAt`, until the next write.
    void adopt(std::unique_ptr<RecoverySlot> slot, const QDateTime &changedAt);
    //! Deletes the recovery file (after the write in flight): a save, a clean close.
    void discard();
    //! The recovery file ("" before the first write). It exists only while there is something to
    //! recover.
    QString filePath() const;

signals:
    //! A write ended: `ok`, or `message` says why not.
    void written(bool ok, const QString &message);

private:
    void onChanged();
    void write();

    Document *m_document = nullptr;
    const DiskWatcher *m_original = nullptr;
    QTimer *m_timer = nullptr;
    detail::Workers m_workers; //!< the write in flight (one at a time)
    std::unique_ptr<RecoverySlot> m_slot;
    QDateTime m_changedAt;
    bool m_enabled = false;
    bool m_writing = false;     //!< a write is in flight
    QString m_removeAfterWrite; //!< a recovery file discarded while it was being written
    bool m_again = false;       //!< the delay ended meanwhile: write again when it is done
    bool m_failed = false;      //!< the last write failed (said once, not at every retry)
};

} // namespace bs::widgets
