// The one way the model opens a file that comes from outside (internal): projects, motion files,
// recordings, ground motion, scenes, imported via points. A file is opened only when it is a
// regular file within its documented size bound, and no read ever takes more than that bound
// (plus the one byte that shows a file grew past it), whatever the file system says its size is.
#pragma once

#include <QByteArray>
#include <QCoreApplication>
#include <QFile>
#include <QString>

#include <optional>

namespace bs::detail {

//! A file opened by openInputFile(): reads stop at its bound, so that a file that grows while it
//! is read, or a pseudo-file whose size says 0, is refused instead of read without end.
class InputFile : public QFile
{
    Q_DECLARE_TR_FUNCTIONS(bs::InputFile)

public:
    InputFile() = default;
    //! The bound given to openInputFile() [bytes]; -1 before.
    qint64 maxBytes() const { return m_maxBytes; }
    //! True when a read stopped at the bound (the file has more than maxBytes() bytes).
    bool pastBound() const { return m_pastBound; }

protected:
    qint64 readData(char *data, qint64 maxSize) override;
    qint64 readLineData(char *data, qint64 maxSize) override;

private:
    friend bool openInputFile(InputFile &file, const QString &path, qint64 maxBytes,
                              QString *error);
    qint64 m_maxBytes = -1;
    bool m_pastBound = false;
};

//! Opens `path` into `file` for reading. Refuses, with "<path>: <why>", a folder, anything that
//! is not a regular file (a FIFO, /dev/zero, a socket: checked before open() and again on the
//! open descriptor, which is opened non-blocking so that a FIFO without a writer cannot hang),
//! a file that cannot be opened (with the system's reason) and a file larger than `maxBytes`
//! (> 0), all before a byte is read. Qt resource paths (":/...") are read as they are.
bool openInputFile(InputFile &file, const QString &path, qint64 maxBytes, QString *error);

//! The whole of `path`, opened by openInputFile() and read by one bounded read (at most
//! `maxBytes` + 1 bytes), or nullopt with `error` naming the file and why.
std::optional<QByteArray> readInputFile(const QString &path, qint64 maxBytes, QString *error);

//! openInputFile() without keeping the file open: for readers that open the path themselves
//! (Assimp).
bool checkInputFile(const QString &path, qint64 maxBytes, QString *error);

//! "<path>: the file is larger than <bound>" in the words every reader uses.
QString tooLargeMessage(const QString &path, qint64 maxBytes);

} // namespace bs::detail
