// The JSON motion file read in pieces (motion_verify_json_reader.h): the verifier's own reading,
// shared with no writer.
#include "motion_verify_json_reader.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string_view>
#include <vector>

namespace bs::verify {

namespace {

constexpr qint64 kChunk = qint64(1) << 20;
//! Nesting inside samples.data deeper than this is refused (Qt refuses deep nesting too).
constexpr int kMaxDepth = 512;

//! A file read in chunks from `start` to `end`, byte by byte, knowing each byte's offset.
class Input
{
public:
    Input(QIODevice &device, qint64 start, qint64 end)
        : m_device(device)
        , m_base(start)
        , m_end(end)
    {
        m_buffer.resize(static_cast<std::size_t>(kChunk));
        m_ok = device.seek(start);
    }

    int peek()
    {
        if (m_pos == m_size && !refill())
            return -1;
        return static_cast<unsigned char>(m_buffer[m_pos]);
    }
    int get()
    {
        const int c = peek();
        if (c >= 0)
            ++m_pos;
        return c;
    }
    qint64 offset() const { return m_base + qint64(m_pos); }
    bool readError() const { return !m_ok; }
    //! The bytes read and not yet taken (none at the end of a chunk).
    const char *cursor() const { return m_buffer.data() + m_pos; }
    const char *limit() const { return m_buffer.data() + m_size; }
    void advance(std::size_t n) { m_pos += n; }

private:
    bool refill()
    {
        m_base += qint64(m_size);
        m_pos = m_size = 0;
        const qint64 want = std::min(kChunk, m_end - m_base);
        if (!m_ok || want <= 0)
            return false;
        const qint64 got = m_device.read(m_buffer.data(), want);
        if (got <= 0) {
            m_ok = got == 0;
            return false;
        }
        m_size = std::size_t(got);
        return true;
    }

    QIODevice &m_device;
    std::vector<char> m_buffer;
    std::size_t m_pos = 0, m_size = 0;
    qint64 m_base, m_end;
    bool m_ok = true;
};

//! The bytes that matter inside samples.data when only its extent is looked for.
constexpr std::array<bool, 256> kStructural = [] {
    std::array<bool, 256> table{};
    for (unsigned char c : std::string_view("\"[]{},"))
        table[c] = true;
    return table;
}();

bool isSpace(int c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool isDigit(int c)
{
    return c >= '0' && c <= '9';
}

//! Qt's parser reads as a number any value that is not a string, an array, an object or a
//! literal (and refuses it as an illegal number when it is none).
bool isNumberStart(int c)
{
    return c >= 0 && c != '"' && c != '[' && c != '{' && c != 't' && c != 'f' && c != 'n';
}

//! A key as Qt reads it (its escapes decoded).
QByteArray keyText(const QByteArray &raw)
{
    if (!raw.contains('\\'))
        return raw;
    const QJsonDocument doc = QJsonDocument::fromJson("[\"" + raw + "\"]");
    return doc.array().at(0).toString().toUtf8();
}

//! The strict reader of samples.data's elements.
class RowReader
{
public:
    RowReader(Input &in, const std::function<void(const JsonRow &)> &row)
        : m_in(in)
        , m_row(row)
    {
        m_number.reserve(64);
        m_current.canonical.reserve(512);
    }

    //! The array, from its '['.
    bool readArray()
    {
        if (m_in.get() != '[')
            return error(QJsonParseError::IllegalValue);
        skipSpace();
        if (m_in.peek() == ']') {
            m_in.get();
            return true;
        }
        for (;;) {
            if (!readRow())
                return false;
            skipSpace();
            const int c = m_in.get();
            if (c == ']')
                return true;
            if (c < 0)
                return error(QJsonParseError::UnterminatedArray);
            if (c != ',')
                return error(QJsonParseError::MissingValueSeparator, -1);
            skipSpace();
        }
    }

    QJsonParseError parseError() const { return m_error; }

private:
    bool error(QJsonParseError::ParseError kind, int back = 0)
    {
        m_error.error = m_in.readError() ? QJsonParseError::IllegalValue : kind;
        m_error.offset =
            int(std::min<qint64>(m_in.offset() + back, qint64(std::numeric_limits<int>::max())));
        return false;
    }

    void skipSpace()
    {
        while (isSpace(m_in.peek()))
            m_in.get();
    }

    //! One element of samples.data: a row of numbers, or any other value (named by the caller).
    bool readRow()
    {
        JsonRow &row = m_current;
        row.size = 0;
        row.firstBad = -1;
        row.canonical.clear();
        if (m_in.peek() != '[') {
            row.size = -1;
            if (!readValue(0))
                return false;
            m_row(row);
            return true;
        }
        m_in.get();
        skipSpace();
        if (m_in.peek() == ']') {
            m_in.get();
            m_row(row);
            return true;
        }
        for (;;) {
            if (isNumberStart(m_in.peek())) {
                double value = 0.0;
                bool canonical = false;
                std::string_view text;
                if (!readNumber(value, canonical, text))
                    return false;
                if (!std::isfinite(value) && row.firstBad < 0)
                    row.firstBad = row.size;
                if (row.size < JsonRow::kMaxValues)
                    row.values[std::size_t(row.size)] = value;
                if (row.firstBad < 0) {
                    if (row.size > 0)
                        row.canonical += ',';
                    // A number already in the canonical form is its own text (it has at most
                    // 15 significant digits, so it reads back to a double that "%.6f" writes
                    // as the same text); any other is formatted.
                    if (canonical)
                        row.canonical += text;
                    else
                        row.canonical += canonicalSampleText(value);
                }
            } else {
                if (row.firstBad < 0)
                    row.firstBad = row.size;
                if (!readValue(1))
                    return false;
            }
            ++row.size;
            skipSpace();
            const int next = m_in.get();
            if (next == ']')
                break;
            if (next < 0)
                return error(QJsonParseError::UnterminatedArray);
            if (next != ',')
                return error(QJsonParseError::MissingValueSeparator, -1);
            skipSpace();
        }
        if (row.firstBad < 0)
            row.canonical += '\n';
        m_row(row);
        return true;
    }

    //! A number as Qt's parser reads one: -?(0|[0-9]*)(.[0-9]*)?([eE][+-]?[0-9]*)?, which must
    //! then convert to a double as a whole (so "1.", ".5" and "1.e5" are numbers, "1e", "." and
    //! "-" are not, and "01" is 0 followed by 1). Its text in `text` (valid until the next read).
    //! `canonical`: written as samples are (-?d.dddddd with 1 to 9 digits before the point, not
    //! "-0.000000").
    bool readNumber(double &value, bool &canonical, std::string_view &text)
    {
        // Almost every number lies within the chunk read: scanned and converted in place.
        const char *first = m_in.cursor(), *limit = m_in.limit();
        const char *p = first;
        if (p < limit && *p == '-')
            ++p;
        const char *digits = p;
        if (p < limit && *p == '0')
            ++p;
        else
            while (p < limit && isDigit(*p))
                ++p;
        const long whole = p - digits;
        long fraction = -1;
        if (p < limit && *p == '.') {
            const char *point = ++p;
            while (p < limit && isDigit(*p))
                ++p;
            fraction = p - point;
        }
        if (p == limit || *p == 'e' || *p == 'E') // across chunks, or an exponent: rare
            return readNumberSlowly(value, canonical, text);
        text = std::string_view(first, std::size_t(p - first));
        canonical = fraction == 6 && whole >= 1 && whole <= 9 && text != "-0.000000";
        if (canonical) {
            // d.dddddd is the integer N of its digits over 10^6, both exact doubles (N < 10^15
            // < 2^53), and IEEE division rounds correctly: the same double as from_chars.
            std::int64_t micro = 0;
            for (const char *q = digits; q < p; ++q)
                if (*q != '.')
                    micro = 10 * micro + (*q - '0');
            value = double(micro) / 1e6;
            if (*first == '-')
                value = -value;
        } else if (!convert(text, value)) {
            return error(QJsonParseError::IllegalNumber);
        }
        m_in.advance(text.size());
        return true;
    }

    //! readNumber() byte by byte, across chunks.
    bool readNumberSlowly(double &value, bool &canonical, std::string_view &text)
    {
        m_number.clear();
        auto take = [this] { m_number += char(m_in.get()); };
        if (m_in.peek() == '-')
            take();
        int whole = 0, fraction = -1;
        bool exponent = false;
        if (m_in.peek() == '0') {
            take();
            whole = 1;
        } else {
            for (; isDigit(m_in.peek()); ++whole)
                take();
        }
        if (m_in.peek() == '.') {
            take();
            for (fraction = 0; isDigit(m_in.peek()); ++fraction)
                take();
        }
        if (m_in.peek() == 'e' || m_in.peek() == 'E') {
            exponent = true;
            take();
            if (m_in.peek() == '+' || m_in.peek() == '-')
                take();
            while (isDigit(m_in.peek()))
                take();
        }
        if (m_in.peek() < 0)
            return error(QJsonParseError::TerminationByNumber);
        text = m_number;
        if (!convert(text, value))
            return error(QJsonParseError::IllegalNumber);
        canonical = !exponent && fraction == 6 && whole >= 1 && whole <= 9 && text != "-0.000000";
        return true;
    }

    //! The double a JSON number's text stands for, correctly rounded (from_chars). A number
    //! beyond the doubles, too large or too small, is refused, as Qt's parser refuses it.
    static bool convert(std::string_view text, double &value)
    {
        const char *first = text.data(), *last = first + text.size();
        const auto [end, ec] = std::from_chars(first, last, value);
        return ec == std::errc() && end == last;
    }

    //! Any JSON value, checked and skipped.
    bool readValue(int depth)
    {
        if (depth > kMaxDepth)
            return error(QJsonParseError::DeepNesting);
        const int c = m_in.peek();
        if (isNumberStart(c)) {
            double value = 0.0;
            bool canonical = false;
            std::string_view text;
            return readNumber(value, canonical, text);
        }
        if (c == '"')
            return readString();
        if (c == '[' || c == '{') {
            const bool object = c == '{';
            const char close = object ? '}' : ']';
            m_in.get();
            skipSpace();
            if (m_in.peek() == close) {
                m_in.get();
                return true;
            }
            for (;;) {
                if (object) {
                    if (m_in.peek() != '"')
                        return error(QJsonParseError::IllegalValue);
                    if (!readString())
                        return false;
                    skipSpace();
                    if (m_in.get() != ':')
                        return error(QJsonParseError::MissingNameSeparator, -1);
                    skipSpace();
                }
                if (!readValue(depth + 1))
                    return false;
                skipSpace();
                const int next = m_in.get();
                if (next == close)
                    return true;
                if (next < 0)
                    return error(object ? QJsonParseError::UnterminatedObject
                                        : QJsonParseError::UnterminatedArray);
                if (next != ',')
                    return error(QJsonParseError::MissingValueSeparator, -1);
                skipSpace();
            }
        }
        for (const char *literal : {"true", "false", "null"}) {
            if (c != literal[0])
                continue;
            for (const char *p = literal; *p; ++p)
                if (m_in.get() != *p)
                    return error(QJsonParseError::IllegalValue, -1);
            return true;
        }
        if (c < 0)
            return error(QJsonParseError::IllegalValue);
        return error(QJsonParseError::IllegalValue);
    }

    //! A string as Qt's parser reads it: well-formed UTF-8, \u with four hex digits; Qt also
    //! takes raw control characters and a backslash before any other ASCII character.
    bool readString()
    {
        m_in.get(); // '"'
        for (;;) {
            const int c = m_in.get();
            if (c < 0)
                return error(QJsonParseError::UnterminatedString);
            if (c == '"')
                return true;
            if (c == '\\') {
                const int e = m_in.get();
                if (e < 0)
                    return error(QJsonParseError::UnterminatedString);
                if (e >= 0x80)
                    return error(QJsonParseError::IllegalUTF8String, -1);
                if (e == 'u')
                    for (int i = 0; i < 4; ++i)
                        if (!std::isxdigit(m_in.get()))
                            return error(QJsonParseError::IllegalEscapeSequence, -1);
                continue;
            }
            if (c < 0x80)
                continue;
            // UTF-8: a lead byte and its continuation bytes (no overlong or surrogate forms).
            int more = 0;
            int min = 0;
            if (c >= 0xC2 && c <= 0xDF) {
                more = 1;
            } else if (c >= 0xE0 && c <= 0xEF) {
                more = 2;
                min = c == 0xE0 ? 0xA0 : 0x80;
            } else if (c >= 0xF0 && c <= 0xF4) {
                more = 3;
                min = c == 0xF0 ? 0x90 : 0x80;
            } else {
                return error(QJsonParseError::IllegalUTF8String, -1);
            }
            for (int i = 0; i < more; ++i) {
                const int b = m_in.get();
                int low = 0x80, high = 0xBF;
                if (i == 0 && min != 0)
                    low = min;
                if (i == 0 && c == 0xED)
                    high = 0x9F;
                if (i == 0 && c == 0xF4)
                    high = 0x8F;
                if (b < low || b > high)
                    return error(QJsonParseError::IllegalUTF8String, -1);
            }
        }
    }

    Input &m_in;
    const std::function<void(const JsonRow &)> &m_row;
    JsonRow m_current;
    std::string m_number;
    QJsonParseError m_error{};
};

} // namespace

JsonSamplesLocation locateJsonSamples(QIODevice &file)
{
    JsonSamplesLocation where;
    const qint64 start = file.pos();
    std::vector<char> chunk(static_cast<std::size_t>(kChunk));
    std::vector<char> stack; // '{' or '[' per open container
    bool expectKey = false;  // in an object, the next string is a key
    bool inString = false, escaped = false, keyString = false;
    QByteArray key, rootKey, samplesKey;
    // Inside samples.data: its nesting, and the commas and content at its top level.
    int skipDepth = 0;
    bool skipString = false, skipEscaped = false, skipContent = false;
    qint64 commas = 0;
    qint64 offset = start;
    for (;;) {
        const qint64 got = file.read(chunk.data(), kChunk);
        if (got < 0) {
            where.readError = true;
            return where;
        }
        if (got == 0)
            break;
        const qint64 chunkStart = offset;
        for (qint64 i = 0; i < got; ++i) {
            if (skipDepth > 0 && skipContent && !skipString) {
                // The bulk of the file: numbers, skipped up to the next byte that matters.
                while (i < got && !kStructural[static_cast<unsigned char>(chunk[std::size_t(i)])])
                    ++i;
                if (i == got)
                    break;
            }
            offset = chunkStart + i;
            const char c = chunk[std::size_t(i)];
            if (skipDepth > 0) {
                // samples.data: only strings, nesting and the top level's commas matter.
                if (skipString) {
                    if (skipEscaped)
                        skipEscaped = false;
                    else if (c == '\\')
                        skipEscaped = true;
                    else if (c == '"')
                        skipString = false;
                    continue;
                }
                if (c == '"') {
                    skipString = true;
                } else if (c == '[' || c == '{') {
                    ++skipDepth;
                } else if (c == ']' || c == '}') {
                    if (--skipDepth == 0) {
                        where.elements = skipContent ? commas + 1 : 0;
                        where.dataEnd = offset + 1;
                        where.skeleton += ']';
                        continue;
                    }
                } else if (c == ',' && skipDepth == 1) {
                    ++commas;
                }
                if (!isSpace(c))
                    skipContent = true;
                continue;
            }
            where.skeleton += c;
            if (inString) {
                if (escaped) {
                    escaped = false;
                } else if (c == '\\') {
                    escaped = true;
                } else if (c == '"') {
                    inString = false;
                    if (keyString) {
                        const QByteArray text = keyText(key);
                        if (stack.size() == 1)
                            rootKey = text;
                        else if (stack.size() == 2)
                            samplesKey = text;
                    }
                    continue;
                }
                if (keyString && key.size() < 64)
                    key += c;
                continue;
            }
            switch (c) {
            case '"':
                inString = true;
                keyString = !stack.empty() && stack.back() == '{' && expectKey && stack.size() <= 2;
                key.clear();
                break;
            case ':':
                expectKey = false;
                break;
            case ',':
                expectKey = !stack.empty() && stack.back() == '{';
                break;
            case '{':
                stack.push_back('{');
                expectKey = true;
                if (stack.size() == 2)
                    samplesKey.clear();
                break;
            case '[':
                if (stack.size() == 2 && stack[0] == '{' && stack[1] == '{' && !expectKey &&
                    rootKey == "samples" && samplesKey == "data") {
                    if (where.dataStart >= 0) {
                        where.duplicate = true;
                    } else {
                        where.dataStart = offset;
                        where.skeletonDataStart = where.skeleton.size() - 1;
                        skipDepth = 1;
                        skipContent = false;
                        commas = 0;
                        break;
                    }
                }
                stack.push_back('[');
                expectKey = false;
                break;
            case '}':
            case ']':
                if (!stack.empty())
                    stack.pop_back();
                expectKey = false;
                break;
            default:
                break;
            }
        }
        offset = chunkStart + got;
    }
    return where;
}

qint64 fileOffset(const JsonSamplesLocation &where, qint64 skeletonOffset)
{
    if (where.dataStart < 0 || where.dataEnd < 0 || skeletonOffset <= where.skeletonDataStart)
        return skeletonOffset;
    return skeletonOffset + (where.dataEnd - where.dataStart) - 2;
}

bool readJsonRows(QIODevice &file, qint64 start, qint64 end,
                  const std::function<void(const JsonRow &row)> &row, QJsonParseError *error)
{
    Input in(file, start, end);
    RowReader reader(in, row);
    if (reader.readArray())
        return true;
    if (error)
        *error = reader.parseError();
    return false;
}

std::string canonicalSampleText(double value)
{
    char buffer[400];
    const int size = std::snprintf(buffer, sizeof buffer, "%.6f", value);
    std::string text(buffer, std::size_t(std::max(0, size)));
    bool zero = true;
    for (char c : text)
        zero = zero && (c == '-' || c == '0' || c == '.');
    if (zero && !text.empty() && text.front() == '-')
        text.erase(0, 1);
    return text;
}

} // namespace bs::verify
