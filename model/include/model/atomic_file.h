// The one routine that saves a file: projects, motion files, CSVs, glTF scenes and reports.
#pragma once

#include <QByteArray>
#include <QIODevice>
#include <QString>

#include <functional>

namespace bs {

//! Writes `data` to `path` atomically (QSaveFile): on failure nothing is left behind and `error`
//! says why ("<path>: cannot write the file: <reason>").
bool writeFileAtomically(const QString &path, const QByteArray &data, QString *error);

//! Writes `path` atomically by `write`, which writes the contents to the (seekable) file as it
//! makes them, so that a large file is never held in memory; when `write` returns false or the
//! file cannot be written, nothing is left behind and `error` says why, as above.
bool writeFileAtomically(const QString &path, const std::function<bool(QIODevice &file)> &write,
                         QString *error);

//! Writes all `size` bytes of `data` to `device`, again after a short write: a write that stops
//! short (a full disk) sets no reason, the next one fails with the system's ("No space left on
//! device"), which the device's errorString() then gives. False when not all could be written.
bool writeFully(QIODevice &device, const char *data, qint64 size);

} // namespace bs
