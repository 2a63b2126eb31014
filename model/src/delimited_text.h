// The one reader of the model's delimited text files (internal): recordings, vehicle recordings
// and ground motion records. A file is opened by openInputFile() (input_file.h), read one bounded
// line at a time (never whole), split into trimmed cells at a separator
// and its numbers read in the C locale ('.' decimals), whatever the user's locale.
#pragma once

#include <QByteArray>
#include <QByteArrayView>
#include <QCoreApplication>
#include <QFile>
#include <QString>

#include <optional>
#include <vector>

namespace bs::detail {

//! One line of a text file at a time, with its number; a line longer than the bound is refused,
//! not read whole.
class LineReader
{
    Q_DECLARE_TR_FUNCTIONS(bs::DelimitedText)

public:
    //! `maxLength` [bytes] without the line's end.
    LineReader(QIODevice &device, qsizetype maxLength);
    //! The next line without its end ("\n" or "\r\n"), valid until the next call; false at the
    //! end of the device, on a read error or on a line longer than the bound (then failed()).
    bool next(QByteArrayView &line);
    //! The number of the line last read, from 1.
    qsizetype number() const { return m_number; }
    //! Why next() stopped early, naming `path` and the line; empty at the end of the device.
    QString failure(const QString &path) const;
    bool failed() const { return m_tooLong || m_readError; }

private:
    QIODevice &m_device;
    qsizetype m_maxLength;
    QByteArray m_buffer;
    qsizetype m_number = 0;
    bool m_tooLong = false;
    bool m_readError = false;
};

//! The first of `candidates` that `line` contains, else the last candidate.
char separatorOf(QByteArrayView line, QByteArrayView candidates);

//! `line` split at `separator` into `cells`, each without surrounding white space; views into
//! `line`. An empty line is one empty cell.
void splitCells(QByteArrayView line, char separator, std::vector<QByteArrayView> &cells);

//! `text` (surrounding white space ignored) as a C-locale number: '.' decimals, exponents; "inf"
//! and "NaN" (any case, any sign) are numbers too. Nullopt when it is not a number.
std::optional<double> number(QByteArrayView text);
//! number() when it is finite, else nullopt.
std::optional<double> finiteNumber(QByteArrayView text);

//! A cell for a message: at most 40 characters of it.
QString cellText(QByteArrayView cell);

} // namespace bs::detail
