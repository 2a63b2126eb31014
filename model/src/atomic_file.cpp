#include "model/atomic_file.h"

#include <QCoreApplication>
#include <QSaveFile>

namespace bs {

bool writeFileAtomically(const QString &path, const QByteArray &data, QString *error)
{
    return writeFileAtomically(
        path, [&data](QIODevice &file) { return file.write(data) == data.size(); }, error);
}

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
    if (!write(file))
        return failed(QT_TRANSLATE_NOOP("bs::File", "%1: cannot write the file: %2"));
    if (!file.commit())
        return failed(QT_TRANSLATE_NOOP("bs::File", "%1: cannot save the file: %2"));
    return true;
}

} // namespace bs
