#include "model/recovery.h"

#include "input_file.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QSet>
#include <QStandardPaths>

#include <algorithm>

namespace bs {

namespace {

constexpr QLatin1StringView kFormat("balance-studio-recovery");
constexpr int kVersion = 1;
constexpr QLatin1StringView kFileSuffix(".recovery");
constexpr QLatin1StringView kLockSuffix(".lock");
//! The info line is short (two paths, a name, two times); a longer first line is not ours.
constexpr qint64 kMaxInfoBytes = 64 * 1024;
//! A project file's bound (64 MiB, docs/project-format.md) and the info line.
constexpr qint64 kMaxRecoveryBytes = qint64(64) * 1024 * 1024 + kMaxInfoBytes;

//! The lock files this process holds (a leftover of an earlier process with the same PID, as in
//! a container or a Flatpak sandbox, looks to QLockFile as if its owner still ran).
QSet<QString> &heldLocks()
{
    static QSet<QString> held;
    return held;
}

QString lockPathOf(const QString &recoveryPath)
{
    return recoveryPath.chopped(kFileSuffix.size()) + kLockSuffix;
}

std::unique_ptr<QLockFile> newLock(const QString &path)
{
    auto lock = std::make_unique<QLockFile>(path);
    lock->setStaleLockTime(0); // held for the window's life: stale only when its owner is gone
    return lock;
}

//! Takes the lock of a leftover: its owner no longer runs (QLockFile checks the PID and the
//! program), or it is this process's PID but not one of its own locks.
bool lockLeftover(QLockFile &lock)
{
    if (lock.tryLock(0))
        return true;
    qint64 pid = 0;
    QString host, app;
    if (lock.error() != QLockFile::LockFailedError || !lock.getLockInfo(&pid, &host, &app))
        return false;
    if (pid != QCoreApplication::applicationPid() || heldLocks().contains(lock.fileName()))
        return false;
    return lock.removeStaleLockFile() && lock.tryLock(0);
}

//! Opens a recovery file for reading: the one opener's checks, within kMaxRecoveryBytes.
bool openRecovery(detail::InputFile &file, const QString &path, QString *error)
{
    return detail::openInputFile(file, path, kMaxRecoveryBytes, error);
}

QString timeText(const QDateTime &time)
{
    return time.isValid() ? time.toUTC().toString(Qt::ISODateWithMs) : QString();
}

} // namespace

DiskStamp DiskStamp::of(const QString &path)
{
    const QFileInfo info(path);
    if (!info.isFile())
        return {};
    return {info.lastModified().toUTC(), info.size()};
}

QString recoveryFolder()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("recovery"));
}

QByteArray recoveryFileContents(const RecoveryInfo &info, const QByteArray &project)
{
    QJsonObject line{{QStringLiteral("format"), kFormat},
                     {QStringLiteral("version"), kVersion},
                     {QStringLiteral("original_path"), info.originalPath},
                     {QStringLiteral("display_name"), info.displayName},
                     {QStringLiteral("changed_at"), timeText(info.changedAt)},
                     {QStringLiteral("original_modified"), timeText(info.original.modified)},
                     {QStringLiteral("original_size"), info.original.size}};
    // Compact JSON escapes every line break inside a string: the info is one line.
    return QJsonDocument(line).toJson(QJsonDocument::Compact) + '\n' + project;
}

std::optional<RecoveryInfo> readRecoveryInfo(const QString &path, QString *error)
{
    detail::InputFile file;
    if (!openRecovery(file, path, error))
        return std::nullopt;
    const QByteArray text = file.readLine(kMaxInfoBytes);
    QJsonParseError parseError;
    const QJsonObject line = QJsonDocument::fromJson(text, &parseError).object();
    const QDateTime changed =
        QDateTime::fromString(line.value(QStringLiteral("changed_at")).toString(), Qt::ISODate);
    if (parseError.error != QJsonParseError::NoError ||
        line.value(QStringLiteral("format")).toString() != kFormat ||
        line.value(QStringLiteral("version")).toInt() != kVersion || !changed.isValid()) {
        if (error)
            *error = QCoreApplication::translate("bs::Recovery",
                                                 "%1: not a recovery file of this version")
                         .arg(path);
        return std::nullopt;
    }
    RecoveryInfo info;
    info.originalPath = line.value(QStringLiteral("original_path")).toString();
    info.displayName = line.value(QStringLiteral("display_name")).toString();
    info.changedAt = changed;
    info.original.modified = QDateTime::fromString(
        line.value(QStringLiteral("original_modified")).toString(), Qt::ISODateWithMs);
    info.original.size =
        static_cast<qint64>(line.value(QStringLiteral("original_size")).toDouble(-1));
    if (!info.original.modified.isValid() || info.original.size < 0)
        info.original = {};
    return info;
}

std::optional<Project> readRecoveryProject(const QString &path, QString *error)
{
    detail::InputFile file;
    if (!openRecovery(file, path, error))
        return std::nullopt;
    file.readLine(kMaxInfoBytes);
    const QByteArray project = file.read(kMaxRecoveryBytes);
    if (file.pastBound()) {
        if (error)
            *error = detail::tooLargeMessage(path, kMaxRecoveryBytes);
        return std::nullopt;
    }
    if (file.error() != QFileDevice::NoError) {
        if (error)
            *error = QCoreApplication::translate("bs::Recovery", "%1: cannot read the file: %2")
                         .arg(path, file.errorString());
        return std::nullopt;
    }
    return parseProject(project, path, error);
}

RecoverySlot::RecoverySlot(std::unique_ptr<QLockFile> lock, QString filePath)
    : m_lock(std::move(lock))
    , m_filePath(std::move(filePath))
{
    heldLocks().insert(m_lock->fileName());
}

RecoverySlot::~RecoverySlot()
{
    heldLocks().remove(m_lock->fileName());
}

std::unique_ptr<RecoverySlot> RecoverySlot::create(const QString &folder, QString *error)
{
    if (!QDir().mkpath(folder)) {
        if (error)
            *error = QCoreApplication::translate("bs::Recovery", "%1: cannot make the folder")
                         .arg(folder);
        return nullptr;
    }
    // "<pid>-<n>": unique among this process's documents; a name already on disk (a leftover of
    // an earlier process with the same PID) is skipped, so that it is never written over.
    static int counter = 0;
    const QDir dir(folder);
    for (int attempt = 0; attempt < 1000; ++attempt) {
        const QString base =
            QStringLiteral("%1-%2").arg(QCoreApplication::applicationPid()).arg(++counter);
        const QString file = dir.filePath(base + kFileSuffix);
        const QString lockPath = dir.filePath(base + kLockSuffix);
        if (QFileInfo::exists(file) || QFileInfo::exists(lockPath))
            continue;
        auto lock = newLock(lockPath);
        if (lock->tryLock(0))
            return std::unique_ptr<RecoverySlot>(new RecoverySlot(std::move(lock), file));
        if (lock->error() != QLockFile::LockFailedError)
            break; // PermissionError, UnknownError: the folder cannot be written
    }
    if (error)
        *error = QCoreApplication::translate("bs::Recovery",
                                             "%1: cannot write a recovery file in the folder")
                     .arg(folder);
    return nullptr;
}

std::vector<RecoverySlot::Leftover> RecoverySlot::leftovers(const QString &folder)
{
    std::vector<Leftover> found;
    const QDir dir(folder);
    const QStringList files = dir.entryList({QLatin1String("*") + kFileSuffix}, QDir::Files);
    for (const QString &name : files) {
        const QString file = dir.filePath(name);
        auto lock = newLock(lockPathOf(file));
        if (!lockLeftover(*lock))
            continue; // its window is still open, or another process just took it
        Leftover leftover;
        leftover.slot.reset(new RecoverySlot(std::move(lock), file));
        if (auto info = readRecoveryInfo(file, &leftover.error))
            leftover.info = std::move(*info);
        else
            leftover.info.displayName = name;
        found.push_back(std::move(leftover));
    }
    // A lock left without its recovery file (a kill after a save): nothing to offer, removed.
    const QStringList locks = dir.entryList({QLatin1String("*") + kLockSuffix}, QDir::Files);
    for (const QString &name : locks) {
        const QString base = name.chopped(kLockSuffix.size());
        if (QFileInfo::exists(dir.filePath(base + kFileSuffix)))
            continue;
        auto lock = newLock(dir.filePath(name));
        if (lockLeftover(*lock))
            lock->unlock(); // removes the file
    }
    std::stable_sort(found.begin(), found.end(), [](const Leftover &a, const Leftover &b) {
        return a.info.changedAt > b.info.changedAt;
    });
    return found;
}

void RecoverySlot::removeFile() const
{
    QFile::remove(m_filePath);
}

} // namespace bs
