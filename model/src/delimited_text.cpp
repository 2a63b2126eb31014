// The one reader of the model's delimited text files (delimited_text.h).
#include "delimited_text.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bs::detail {

LineReader::LineReader(QIODevice &device, qsizetype maxLength)
    : m_device(device)
    , m_maxLength(maxLength)
    // The line, its "\r\n" and the terminating '\0' QIODevice::readLine writes.
    , m_buffer(maxLength + 3, Qt::Uninitialized)
{}

bool LineReader::next(QByteArrayView &line)
{
    if (failed() || m_device.atEnd())
        return false;
    const qint64 read = m_device.readLine(m_buffer.data(), m_buffer.size());
    ++m_number;
    if (read < 0) {
        m_readError = true;
        return false;
    }
    qsizetype size = qsizetype(read);
    const bool complete = (size > 0 && m_buffer[size - 1] == '\n') || m_device.atEnd();
    while (size > 0 && (m_buffer[size - 1] == '\n' || m_buffer[size - 1] == '\r'))
        --size;
    if (!complete || size > m_maxLength) {
        m_tooLong = true;
        return false;
    }
    line = QByteArrayView(m_buffer.constData(), size);
    return true;
}

QString LineReader::failure(const QString &path) const
{
    if (m_tooLong)
        return tr("%1: line %2 is longer than %3 characters")
            .arg(path)
            .arg(m_number)
            .arg(m_maxLength);
    if (m_readError)
        return tr("%1: line %2 cannot be read (%3)")
            .arg(path)
            .arg(m_number)
            .arg(m_device.errorString());
    return {};
}

char separatorOf(QByteArrayView line, QByteArrayView candidates)
{
    for (const char c : candidates) {
        if (line.contains(c))
            return c;
    }
    return candidates.back();
}

void splitCells(QByteArrayView line, char separator, std::vector<QByteArrayView> &cells)
{
    cells.clear();
    qsizetype from = 0;
    for (;;) {
        const qsizetype at = line.indexOf(separator, from);
        if (at < 0) {
            cells.push_back(line.sliced(from).trimmed());
            return;
        }
        cells.push_back(line.sliced(from, at - from).trimmed());
        from = at + 1;
    }
}

std::optional<double> number(QByteArrayView text)
{
    text = text.trimmed();
    bool ok = false;
    const double value = text.toDouble(&ok);
    if (ok)
        return value;
    // Qt reads "nan" only; MATLAB and D-Flow write "NaN".
    if (text.startsWith('-') || text.startsWith('+'))
        text = text.sliced(1);
    if (text.compare("nan", Qt::CaseInsensitive) == 0)
        return std::numeric_limits<double>::quiet_NaN();
    return std::nullopt;
}

std::optional<double> finiteNumber(QByteArrayView text)
{
    const std::optional<double> value = number(text);
    if (!value || !std::isfinite(*value))
        return std::nullopt;
    return value;
}

QString cellText(QByteArrayView cell)
{
    return QString::fromUtf8(cell.first(std::min<qsizetype>(cell.size(), 40)));
}

} // namespace bs::detail
