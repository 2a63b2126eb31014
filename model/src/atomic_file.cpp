#include "model/atomic_file.h"

#include <QCoreApplication>
#include <QSaveFile>

namespace bs {

bool writeFileAtomically(const QString &path, const QByteArray &data, QString *error)
{
    return writeFileAtomically(
        path, [&data](QIODevice &file) { return writeFully(file, data.constData(), data.size()); },
        error);
}

bool writeFully(QIODevice &device, const char *data, qint64 size)
{
    for (qint64 done = 0; done < size;) {
        const qint64 written = device.write(data + done, size - done);
        if (written <= 0)
            return false;
        done += written;
    }
    return true;
}

namespace {

//! QFileDevice::flush() as writeFully() writes: a flush that stops short sets no reason, the next
//! attempt fails with the system's.
bool flushFully(QSaveFile &file)
{
    return file.flush() || file.flush();
}

} // namespace

bool writeFileAtomically(const QString &path, const std::function<bool(QIODevice &file)> &write,
                         QString *error)
{
    QSaveFile file(path);
    auto failed = [&](const char *what) {
        if (error)
            *error = QCoreApplication::translate("bs::File", what).arg(path, file.errorString());
        file.cancelWriting();
        return false;
    };
    if (!file.open(QIODevice::WriteOnly))
        return failed(QT_TRANSLATE_NOOP("bs::File", "%1: cannot write the file: %2"));
    // flush() before commit(): commit() closes the file, which clears the reason of a failed
    // write ("No space left on device") to "Unknown error".
    if (!write(file) || !flushFully(file) || file.error() != QFileDevice::NoError)
        return failed(QT_TRANSLATE_NOOP("bs::File", "%1: cannot write the file: %2"));
    if (!file.commit())
        return failed(QT_TRANSLATE_NOOP("bs::File", "%1: cannot save the file: %2"));
    return true;
}

} // namespace bs
