// Notices a change of the document's file by another program (issue 14). It watches the file and
// its folder (an atomic save replaces the file, which ends a watch on it; an editor may delete
// and write it anew), waits for the writes to settle, and compares the file with what the
// document last read or wrote (DiskStamp), so that the window's own saves are never reported.
#pragma once

#include "model/recovery.h"

#include <QObject>

class QFileSystemWatcher;
class QTimer;

namespace bs::widgets {

class DiskWatcher : public QObject
{
    Q_OBJECT

public:
    explicit DiskWatcher(QObject *parent = nullptr);

    //! Watches `path` ("" for none) as the document has it now: just read or written.
    void track(const QString &path);
    //! Watches `path`, which the document last saw as `known` (a recovered document): a later
    //! change is reported at once.
    void track(const QString &path, const DiskStamp &known);
    QString path() const { return m_path; }
    //! The file as the document last read or wrote it.
    DiskStamp known() const { return m_known; }
    //! The file on disk is not the one the document last read or wrote: changed, replaced or
    //! deleted by another program.
    bool isChangedOnDisk() const;
    //! The user keeps the document as it is: the file as it is now is not reported again (a
    //! save over it still asks first).
    void acknowledge();

signals:
    //! The file changed on disk (or went away) and the change was not reported before.
    void changedOnDisk();

private:
    void watch();
    void settle();

    QFileSystemWatcher *m_watcher = nullptr;
    QTimer *m_settle = nullptr;
    QString m_path;
    DiskStamp m_known, m_reported;
};

} // namespace bs::widgets
