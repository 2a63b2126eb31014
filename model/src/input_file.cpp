// The one opener and the one bounded read of the model's outside files (input_file.h).
#include "input_file.h"

#include <algorithm>
#include <cerrno>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace bs::detail {

namespace {

bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

QString notRegular(const QString &path)
{
    return InputFile::tr("%1: is not a regular file (a device, a pipe or a socket cannot be read "
                         "as a file)")
        .arg(path);
}

QString cannotRead(const QString &path, const QString &reason)
{
    return InputFile::tr("%1: cannot be read (%2)").arg(path, reason);
}

//! What `info` shows that a reader must refuse, else empty.
QString refusal(const QString &path, const struct stat &info, qint64 maxBytes)
{
    if (S_ISDIR(info.st_mode))
        return InputFile::tr("%1: is a folder, not a file").arg(path);
    if (!S_ISREG(info.st_mode))
        return notRegular(path);
    if (maxBytes > 0 && qint64(info.st_size) > maxBytes)
        return InputFile::tr("%1: the file is %2 MiB, more than the %3 MiB allowed")
            .arg(path)
            .arg(double(info.st_size) / (1024.0 * 1024.0), 0, 'f', 1)
            .arg(double(maxBytes) / (1024.0 * 1024.0), 0, 'f', 1);
    return {};
}

} // namespace

QString tooLargeMessage(const QString &path, qint64 maxBytes)
{
    return InputFile::tr("%1: the file is larger than the %2 MiB allowed")
        .arg(path)
        .arg(double(maxBytes) / (1024.0 * 1024.0), 0, 'f', 1);
}

qint64 InputFile::readData(char *data, qint64 maxSize)
{
    if (m_maxBytes <= 0 || handle() < 0)
        return QFile::readData(data, maxSize);
    // The descriptor's own offset: QFile reads it with read(2), and the bound holds whatever
    // seeks the reader makes.
    const off_t at = ::lseek(handle(), 0, SEEK_CUR);
    if (at < 0)
        return QFile::readData(data, maxSize);
    if (qint64(at) >= m_maxBytes) {
        // One byte more than the bound tells a file at the bound from one beyond it.
        char extra = 0;
        const ssize_t more = ::pread(handle(), &extra, 1, at);
        if (more <= 0)
            return more == 0 ? 0 : QFile::readData(data, maxSize);
        m_pastBound = true;
        setErrorString(tooLargeMessage(fileName(), m_maxBytes));
        return -1;
    }
    return QFile::readData(data, std::min(maxSize, m_maxBytes - qint64(at)));
}

qint64 InputFile::readLineData(char *data, qint64 maxSize)
{
    // Through readData() (QFileDevice may read lines from the descriptor directly).
    return QIODevice::readLineData(data, maxSize); // NOLINT(bugprone-parent-virtual-call)
}

bool openInputFile(InputFile &file, const QString &path, qint64 maxBytes, QString *error)
{
    file.m_maxBytes = maxBytes;
    file.m_pastBound = false;
    file.setFileName(path);
    if (path.startsWith(QLatin1Char(':'))) {
        // A Qt resource: compiled in, a regular file by construction.
        if (!file.open(QIODevice::ReadOnly))
            return fail(error, cannotRead(path, file.errorString()));
        if (maxBytes > 0 && file.size() > maxBytes) {
            file.close();
            return fail(error, tooLargeMessage(path, maxBytes));
        }
        return true;
    }
    const QByteArray native = QFile::encodeName(path);
    struct stat info
    {
    };
    if (::stat(native.constData(), &info) != 0)
        return fail(error, cannotRead(path, qt_error_string(errno)));
    if (QString why = refusal(path, info, maxBytes); !why.isEmpty())
        return fail(error, why);
    // Non-blocking: should the path have become a FIFO since stat(), open() still returns.
    const int fd = ::open(native.constData(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        return fail(error, cannotRead(path, qt_error_string(errno)));
    QString why;
    if (::fstat(fd, &info) != 0)
        why = cannotRead(path, qt_error_string(errno));
    else
        why = refusal(path, info, maxBytes);
    const int flags = ::fcntl(fd, F_GETFL);
    if (why.isEmpty() && (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) < 0))
        why = cannotRead(path, qt_error_string(errno));
    if (why.isEmpty() && !file.open(fd, QIODevice::ReadOnly, QFileDevice::AutoCloseHandle))
        why = cannotRead(path, file.errorString());
    if (!why.isEmpty()) {
        if (!file.isOpen())
            ::close(fd);
        file.close();
        return fail(error, why);
    }
    return true;
}

std::optional<QByteArray> readInputFile(const QString &path, qint64 maxBytes, QString *error)
{
    InputFile file;
    if (!openInputFile(file, path, maxBytes, error))
        return std::nullopt;
    // In pieces up to the bound, not by the size the file system states (0 for a pseudo-file).
    QByteArray data;
    data.reserve(qsizetype(std::min<qint64>(file.size(), maxBytes > 0 ? maxBytes : file.size())));
    char piece[65536];
    for (;;) {
        const qint64 read = file.read(piece, sizeof piece);
        if (read == 0)
            break;
        if (read < 0) {
            fail(error, file.pastBound() ? tooLargeMessage(path, maxBytes)
                                         : cannotRead(path, file.errorString()));
            return std::nullopt;
        }
        data.append(piece, qsizetype(read));
    }
    return data;
}

bool checkInputFile(const QString &path, qint64 maxBytes, QString *error)
{
    InputFile file;
    return openInputFile(file, path, maxBytes, error);
}

} // namespace bs::detail
