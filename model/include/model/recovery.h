// Crash recovery: one recovery file per open document with unsaved changes, in
// <AppDataLocation>/recovery (recoveryFolder()), never beside or over the user's file.
//
// A window owns a RecoverySlot: "<pid>-<n>.recovery" and its lock "<pid>-<n>.lock" (QLockFile,
// held while the window lives), so that windows and processes running at once never write each
// other's files. The window writes the recovery file atomically after changes and removes it on a
// save or a clean close; a recovery file whose lock is not held by a running process is a crash's
// (or a kill's) leftover, offered at the next start (RecoverySlot::leftovers()).
//
// The file: one line of JSON with what the offer shows and what recovering needs (RecoveryInfo),
// then the project exactly as serializeProject() writes it.
#pragma once

#include "model/project.h"

#include <QByteArray>
#include <QDateTime>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

class QLockFile;

namespace bs {

//! What a file on disk looked like when the document last read or wrote it: a change by another
//! program shows as another stamp.
struct DiskStamp
{
    QDateTime modified; //!< last modification (invalid: no such file)
    qint64 size = -1;   //!< [bytes]; -1: no such file
    static DiskStamp of(const QString &path);
    bool exists() const { return size >= 0; }
    bool operator==(const DiskStamp &) const = default;
};

//! What a recovery file records beside the project.
struct RecoveryInfo
{
    QString originalPath; //!< the project's file; empty for a document never saved
    QString displayName;  //!< the document's name in the window ("surf.json", "Untitled")
    QDateTime changedAt;  //!< when the document was last changed (UTC)
    //! The original file as the document last loaded or saved it: a later change by another
    //! program makes a Save of the recovered document ask first.
    DiskStamp original;
};

//! <AppDataLocation>/recovery (QStandardPaths), where the recovery files live.
QString recoveryFolder();

//! The contents of a recovery file: `info` as one line of JSON, then `project` (the bytes
//! serializeProject() gave).
QByteArray recoveryFileContents(const RecoveryInfo &info, const QByteArray &project);

//! The first line of a recovery file; on failure nullopt and `error` names the file and why.
std::optional<RecoveryInfo> readRecoveryInfo(const QString &path, QString *error);
//! The project in a recovery file (parseProject(), messages naming the recovery file).
std::optional<Project> readRecoveryProject(const QString &path, QString *error);

//! One document's recovery file and the lock that says its owner still runs.
class RecoverySlot
{
public:
    //! A new slot in `folder` (made when missing), locked by this process; null when the folder
    //! cannot be made or no lock can be taken (`error` says why).
    static std::unique_ptr<RecoverySlot> create(const QString &folder, QString *error);

    //! A crash's leftover: a recovery file whose owner no longer runs, now locked by this process
    //! (so that another process starting at the same time does not offer it too).
    struct Leftover
    {
        std::unique_ptr<RecoverySlot> slot;
        RecoveryInfo info;
        QString error; //!< why the file cannot be read ("" when it can)
    };
    //! Every leftover in `folder`, the most recently changed first. Stale locks without a
    //! recovery file are removed on the way.
    static std::vector<Leftover> leftovers(const QString &folder);

    ~RecoverySlot(); //!< releases the lock; a recovery file left behind is a leftover then
    RecoverySlot(const RecoverySlot &) = delete;
    RecoverySlot &operator=(const RecoverySlot &) = delete;

    //! The recovery file (it exists only while the document has something to recover).
    QString filePath() const { return m_filePath; }
    //! Deletes the recovery file and keeps the lock: the slot can be written again.
    void removeFile() const;

private:
    RecoverySlot(std::unique_ptr<QLockFile> lock, QString filePath);
    std::unique_ptr<QLockFile> m_lock;
    QString m_filePath;
};

} // namespace bs
