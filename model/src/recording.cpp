// The recording reader (model/recording.h; the format is docs/recording-format.md).
#include "model/recording.h"

#include "delimited_text.h"

#include <QCoreApplication>
#include <QFile>
#include <QRegularExpression>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace bs {

namespace {

struct RecordingText
{
    Q_DECLARE_TR_FUNCTIONS(bs::Recording)
};

// The columns a recording needs besides its time: per joint (planner::Joint order) PosX, PosY,
// PosZ, then the trunk's roll and pitch.
constexpr int kPositions = 3 * planner::kJoints;
constexpr int kNeeded = kPositions + 2;
constexpr int kRoll = kPositions;
constexpr int kPitch = kPositions + 1;
const char *const kJointNames[planner::kJoints] = {"LHip",  "RHip",   "LKnee",
                                                   "RKnee", "LAnkle", "RAnkle"};
const char *const kAxisNames[3] = {"PosX", "PosY", "PosZ"};

QByteArray neededName(int k)
{
    if (k == kRoll)
        return "Trunk.Roll";
    if (k == kPitch)
        return "Trunk.Pitch";
    return QByteArray(kJointNames[k / 3]) + '.' + kAxisNames[k % 3];
}

//! Seconds and other values in messages: as many digits as the file is likely to have.
QString text(double value)
{
    return QString::number(value, 'g', 12);
}

//! One data line as read: its values in the file's units, and whether it is a missing sample.
struct Row
{
    double time = 0.0;
    std::array<double, kNeeded> values{}; //!< NaN where the cell is NaN or empty
    qsizetype line = 0;
    QString missing; //!< why the frame is missing (in the user's language), empty when complete
};

//! A frame in the platform's axes [mm, rad] from D-Flow's (X right, Y up, Z backward): x = -Z,
//! y = -X, z = Y (docs/recording-format.md, "Axes").
planner::BodyFrame platformFrame(const std::array<double, kNeeded> &v, double toMm)
{
    planner::BodyFrame frame;
    for (int j = 0; j < planner::kJoints; ++j) {
        const double X = v[std::size_t(3 * j)], Y = v[std::size_t(3 * j + 1)],
                     Z = v[std::size_t(3 * j + 2)];
        frame.joints[std::size_t(j)] = Eigen::Vector3d(-Z, -X, Y) * toMm;
    }
    constexpr double kRad = std::numbers::pi / 180.0;
    frame.trunkRoll = v[kRoll] * kRad;
    frame.trunkPitch = v[kPitch] * kRad;
    return frame;
}

planner::BodyFrame interpolate(const planner::BodyFrame &a, const planner::BodyFrame &b, double u)
{
    planner::BodyFrame f;
    for (std::size_t j = 0; j < std::size_t(planner::kJoints); ++j)
        f.joints[j] = a.joints[j] + u * (b.joints[j] - a.joints[j]);
    f.trunkRoll = a.trunkRoll + u * (b.trunkRoll - a.trunkRoll);
    f.trunkPitch = a.trunkPitch + u * (b.trunkPitch - a.trunkPitch);
    return f;
}

//! Same values, NaN equal to NaN: a duplicated line.
bool sameValues(const std::array<double, kNeeded> &a, const std::array<double, kNeeded> &b)
{
    for (std::size_t k = 0; k < a.size(); ++k) {
        if (!(a[k] == b[k] || (std::isnan(a[k]) && std::isnan(b[k]))))
            return false;
    }
    return true;
}

class Reader
{
public:
    explicit Reader(const QString &path)
        : m_path(path)
    {}
    std::optional<Recording> read(QString *error);

private:
    bool fail(const QString &message)
    {
        m_error = message;
        return false;
    }
    bool comment(QByteArrayView body, qsizetype line);
    bool header(QByteArrayView line, qsizetype number);
    bool row(QByteArrayView line, qsizetype number);
    //! `message` with the file, the line, the column's number and name for %1 to %4.
    QString at(const QString &message, qsizetype line, int column) const;
    std::optional<Recording> finish();

    const QString &m_path;
    QString m_error;
    Recording m_recording;
    // The header.
    qsizetype m_headerLine = 0;
    char m_separator = ',';
    qsizetype m_columns = 0;
    int m_timeColumn = -1;
    std::array<int, kNeeded> m_column{}; //!< the file's column (from 0) of each needed value
    QList<QString> m_names;              //!< the header's names as written
    // Units: from a "# units:" line before the first sample.
    qsizetype m_unitsLine = 0;
    // The samples.
    std::vector<Row> m_rows;
    std::vector<std::size_t> m_pendingEvents; //!< events waiting for the next sample's time
    std::vector<QByteArrayView> m_cells;
    std::array<double, kNeeded> m_lastComplete{};
    bool m_haveComplete = false;
};

QString Reader::at(const QString &message, qsizetype line, int column) const
{
    return message.arg(m_path, QString::number(line), QString::number(column + 1),
                       m_names.value(column));
}

bool Reader::comment(QByteArrayView body, qsizetype line)
{
    const QString text = QString::fromUtf8(body).trimmed();
    static const QRegularExpression units(QStringLiteral("^units\\s*:\\s*(.*)$"),
                                          QRegularExpression::CaseInsensitiveOption);
    static const QRegularExpression eventWord(QStringLiteral("^event\\b"),
                                              QRegularExpression::CaseInsensitiveOption);
    static const QRegularExpression event(
        QStringLiteral("^EVENT\\s+([A-F])\\s*-\\s*COUNT\\s+([0-9]{1,9})$"),
        QRegularExpression::CaseInsensitiveOption);
    if (const QRegularExpressionMatch m = units.match(text); m.hasMatch()) {
        const QString value = m.captured(1).trimmed();
        const QString unit = value.toLower();
        if (unit != QLatin1String("m") && unit != QLatin1String("mm"))
            return fail(RecordingText::tr("%1, line %2: unknown units \"%3\" (the units line reads "
                                          "\"# units: m\" or \"# units: mm\")")
                            .arg(m_path)
                            .arg(line)
                            .arg(value.left(40)));
        if (!m_rows.empty())
            return fail(RecordingText::tr("%1, line %2: the units line \"%3\" must come before "
                                          "the first sample (line %4)")
                            .arg(m_path)
                            .arg(line)
                            .arg(text.left(40))
                            .arg(m_rows.front().line));
        const bool mm = unit == QLatin1String("mm");
        if (m_unitsLine > 0 && mm != m_recording.millimetres)
            return fail(RecordingText::tr("%1, line %2: the units \"%3\" contradict those of "
                                          "line %4")
                            .arg(m_path)
                            .arg(line)
                            .arg(value)
                            .arg(m_unitsLine));
        m_recording.millimetres = mm;
        m_unitsLine = line;
        return true;
    }
    if (eventWord.match(text).hasMatch()) {
        const QRegularExpressionMatch m = event.match(text);
        if (!m.hasMatch())
            return fail(RecordingText::tr("%1, line %2: an event reads \"# EVENT A - COUNT 1\" "
                                          "with a letter from A to F, got \"%3\"")
                            .arg(m_path)
                            .arg(line)
                            .arg(text.left(40)));
        RecordingEvent e;
        e.name = m.captured(1).toUpper();
        e.count = m.captured(2).toInt();
        e.line = line;
        m_pendingEvents.push_back(m_recording.events.size());
        m_recording.events.push_back(e);
    }
    return true;
}

bool Reader::header(QByteArrayView line, qsizetype number)
{
    m_headerLine = number;
    m_separator = detail::separatorOf(line, "\t,");
    detail::splitCells(line, m_separator, m_cells);
    m_columns = qsizetype(m_cells.size());
    if (detail::number(m_cells.front()))
        return fail(RecordingText::tr("%1, line %2: no header: the first line that is not a "
                                      "comment names the columns (time_s or TimeStamp, "
                                      "LHip.PosX, ..., Trunk.Pitch), got \"%3\"")
                        .arg(m_path)
                        .arg(number)
                        .arg(detail::cellText(line)));
    m_column.fill(-1);
    for (qsizetype c = 0; c < m_columns; ++c) {
        const QByteArrayView name = m_cells[std::size_t(c)];
        m_names.push_back(QString::fromUtf8(name));
        int *slot = nullptr;
        if (name.compare("time_s", Qt::CaseInsensitive) == 0 ||
            name.compare("TimeStamp", Qt::CaseInsensitive) == 0) {
            slot = &m_timeColumn;
        } else {
            for (int k = 0; k < kNeeded && !slot; ++k) {
                if (name.compare(neededName(k), Qt::CaseInsensitive) == 0)
                    slot = &m_column[std::size_t(k)];
            }
        }
        if (!slot)
            continue; // a column the reader does not need (FrameNumber, markers, forces)
        if (*slot >= 0)
            return fail(RecordingText::tr("%1, line %2: columns %3 (%4) and %5 (%6) name the "
                                          "same value")
                            .arg(m_path)
                            .arg(number)
                            .arg(*slot + 1)
                            .arg(m_names.value(*slot))
                            .arg(c + 1)
                            .arg(m_names.back()));
        *slot = int(c);
    }
    if (m_timeColumn < 0)
        return fail(RecordingText::tr("%1, line %2: the header has no time column (time_s or "
                                      "TimeStamp)")
                        .arg(m_path)
                        .arg(number));
    for (int k = 0; k < kNeeded; ++k) {
        if (m_column[std::size_t(k)] < 0)
            return fail(RecordingText::tr("%1, line %2: the header has no column \"%3\" (a "
                                          "recording has the six joints' PosX, PosY and PosZ, "
                                          "Trunk.Roll and Trunk.Pitch)")
                            .arg(m_path)
                            .arg(number)
                            .arg(QString::fromLatin1(neededName(k))));
    }
    return true;
}

bool Reader::row(QByteArrayView line, qsizetype number)
{
    detail::splitCells(line, m_separator, m_cells);
    if (qsizetype(m_cells.size()) != m_columns)
        return fail(RecordingText::tr("%1, line %2: %3 cells, but the header (line %4) has %5")
                        .arg(m_path)
                        .arg(number)
                        .arg(m_cells.size())
                        .arg(m_headerLine)
                        .arg(m_columns));
    if (qsizetype(m_rows.size()) == kRecordingMaxFrames)
        return fail(RecordingText::tr("%1, line %2: more than %3 samples")
                        .arg(m_path)
                        .arg(number)
                        .arg(kRecordingMaxFrames));
    Row r;
    r.line = number;
    const QByteArrayView timeCell = m_cells[std::size_t(m_timeColumn)];
    const std::optional<double> time = detail::number(timeCell);
    if (!time)
        return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): \"%5\" is not a number"),
                       number, m_timeColumn)
                        .arg(detail::cellText(timeCell)));
    if (!std::isfinite(*time))
        return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): the time must be a "
                                         "finite number, got \"%5\""),
                       number, m_timeColumn)
                        .arg(detail::cellText(timeCell)));
    r.time = *time;
    const double toMetres = m_recording.millimetres ? 0.001 : 1.0;
    const QString unit = m_recording.millimetres ? QStringLiteral("mm") : QStringLiteral("m");
    for (int k = 0; k < kNeeded; ++k) {
        const int c = m_column[std::size_t(k)];
        const QByteArrayView cell = m_cells[std::size_t(c)];
        double &v = r.values[std::size_t(k)];
        if (cell.isEmpty()) {
            v = std::numeric_limits<double>::quiet_NaN();
            if (r.missing.isEmpty())
                r.missing = RecordingText::tr("empty cell in %1 (column %2)")
                                .arg(m_names.value(c))
                                .arg(c + 1);
            continue;
        }
        const std::optional<double> value = detail::number(cell);
        if (!value)
            return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): \"%5\" is not a number"),
                           number, c)
                            .arg(detail::cellText(cell)));
        v = *value;
        if (std::isnan(v)) {
            if (r.missing.isEmpty())
                r.missing =
                    RecordingText::tr("NaN in %1 (column %2)").arg(m_names.value(c)).arg(c + 1);
            continue;
        }
        if (k < kPositions) {
            if (!(std::abs(v * toMetres) <= kRecordingMaxCoordinateM))
                return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): %5 %6 is "
                                                 "farther than %7 m from the origin"),
                               number, c)
                                .arg(detail::cellText(cell), unit)
                                .arg(kRecordingMaxCoordinateM));
        } else if (!(std::abs(v) <= kRecordingMaxTiltDeg)) {
            return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): %5 degrees is more "
                                             "than the %6 degrees a trunk may tilt"),
                           number, c)
                            .arg(detail::cellText(cell))
                            .arg(kRecordingMaxTiltDeg));
        }
    }
    // Events take the time of the first sample after them.
    for (const std::size_t e : m_pendingEvents)
        m_recording.events[e].time = r.time;
    m_pendingEvents.clear();
    if (!m_rows.empty()) {
        const Row &previous = m_rows.back();
        if (r.time < previous.time)
            return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): the time %5 s is "
                                             "before the previous sample's, %6 s (line %7)"),
                           number, m_timeColumn)
                            .arg(detail::cellText(timeCell), text(previous.time))
                            .arg(previous.line));
        if (r.time == previous.time) {
            if (!sameValues(r.values, previous.values))
                return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): the time %5 s "
                                                 "is that of line %6, with other values"),
                               number, m_timeColumn)
                                .arg(detail::cellText(timeCell))
                                .arg(previous.line));
            // A duplicated line: dropped, and said so.
            RecordingGap gap;
            gap.from = gap.to = r.time;
            gap.firstLine = gap.lastLine = number;
            gap.reason = RecordingText::tr("a duplicate of line %1, dropped").arg(previous.line);
            m_recording.gaps.push_back(gap);
            return true;
        }
        if (r.time - m_rows.front().time > kRecordingMaxDuration)
            return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): %5 s is more than "
                                             "%6 s after the first sample (line %7)"),
                           number, m_timeColumn)
                            .arg(detail::cellText(timeCell))
                            .arg(kRecordingMaxDuration)
                            .arg(m_rows.front().line));
    }
    if (r.missing.isEmpty()) {
        // D-Flow holds a frame it did not get at the last one's values.
        if (m_haveComplete && r.values == m_lastComplete)
            r.missing = RecordingText::tr("repeated frame");
        m_lastComplete = r.values;
        m_haveComplete = true;
    }
    m_rows.push_back(std::move(r));
    return true;
}

std::optional<Recording> Reader::read(QString *error)
{
    const auto failed = [&]() -> std::optional<Recording> {
        if (error)
            *error = m_error;
        return std::nullopt;
    };
    m_recording.path = m_path;
    QFile file;
    if (!detail::openTextFile(file, m_path, kRecordingMaxBytes, &m_error))
        return failed();
    detail::LineReader lines(file, kRecordingMaxLineLength);
    QByteArrayView line;
    while (lines.next(line)) {
        const QByteArrayView trimmed = line.trimmed();
        if (trimmed.isEmpty())
            continue;
        if (trimmed.startsWith('#')) {
            if (!comment(trimmed.sliced(1), lines.number()))
                return failed();
            continue;
        }
        // Not trimmed: a leading empty cell is a cell.
        if (!(m_headerLine == 0 ? header(line, lines.number()) : row(line, lines.number())))
            return failed();
    }
    if (lines.failed()) {
        m_error = lines.failure(m_path);
        return failed();
    }
    if (m_headerLine == 0) {
        m_error =
            lines.number() == 0
                ? RecordingText::tr("%1: the file is empty: a recording has a header line "
                                    "and at least 2 samples")
                      .arg(m_path)
                : RecordingText::tr("%1: no header: every line is a comment or empty").arg(m_path);
        return failed();
    }
    std::optional<Recording> recording = finish();
    if (!recording)
        return failed();
    return recording;
}

std::optional<Recording> Reader::finish()
{
    const std::size_t n = m_rows.size();
    if (n < 2) {
        m_error = RecordingText::tr("%1: a recording needs at least 2 samples after its header "
                                    "(line %2), the file has %3")
                      .arg(m_path)
                      .arg(m_headerLine)
                      .arg(n);
        return std::nullopt;
    }
    // The median step, and what is a jump in time (docs/recording-format.md, "Missing samples").
    std::vector<double> steps(n - 1);
    for (std::size_t i = 1; i < n; ++i)
        steps[i - 1] = m_rows[i].time - m_rows[i - 1].time;
    std::nth_element(steps.begin(), steps.begin() + std::ptrdiff_t(steps.size() / 2), steps.end());
    const double median = steps[steps.size() / 2];
    steps = {};
    const double jump = 1.5 * median;
    m_recording.rateHz = 1.0 / median;

    // A recording begins and ends with a complete frame: nothing to bridge from or to.
    if (!m_rows.front().missing.isEmpty()) {
        std::size_t last = 0;
        while (last + 1 < n && !m_rows[last + 1].missing.isEmpty())
            ++last;
        m_error =
            RecordingText::tr("%1, lines %2 to %3 (%4 s to %5 s): the recording begins "
                              "without a complete frame: %6")
                .arg(m_path)
                .arg(m_rows.front().line)
                .arg(m_rows[last].line)
                .arg(text(m_rows.front().time), text(m_rows[last].time), m_rows.front().missing);
        return std::nullopt;
    }
    if (!m_rows.back().missing.isEmpty()) {
        std::size_t first = n - 1;
        while (!m_rows[first - 1].missing.isEmpty())
            --first;
        m_error =
            RecordingText::tr("%1, lines %2 to %3 (%4 s to %5 s): the recording ends "
                              "without a complete frame: %6")
                .arg(m_path)
                .arg(m_rows[first].line)
                .arg(m_rows.back().line)
                .arg(text(m_rows[first].time), text(m_rows.back().time), m_rows[first].missing);
        return std::nullopt;
    }

    const double toMm = m_recording.millimetres ? 1.0 : 1000.0;
    Recording &out = m_recording;
    out.time.reserve(n);
    out.frames.reserve(n);
    out.time.push_back(m_rows.front().time);
    out.frames.push_back(platformFrame(m_rows.front().values, toMm));
    std::vector<RecordingGap> gaps;
    std::size_t g = 0; // the last complete row
    for (std::size_t h = 1; h < n; ++h) {
        if (!m_rows[h].missing.isEmpty())
            continue;
        bool jumped = false;
        for (std::size_t k = g; k < h && !jumped; ++k)
            jumped = m_rows[k + 1].time - m_rows[k].time > jump;
        const planner::BodyFrame frame = platformFrame(m_rows[h].values, toMm);
        if (h == g + 1 && !jumped) {
            out.time.push_back(m_rows[h].time);
            out.frames.push_back(frame);
            g = h;
            continue;
        }
        // A run of missing samples between rows g and h.
        const double from = m_rows[g].time, to = m_rows[h].time;
        RecordingGap gap;
        gap.from = from;
        gap.to = to;
        const bool rows = h > g + 1;
        gap.firstLine = rows ? m_rows[g + 1].line : m_rows[g].line;
        gap.lastLine = rows ? m_rows[h - 1].line : m_rows[h].line;
        if (rows) {
            gap.reason = m_rows[g + 1].missing;
        } else {
            gap.reason = RecordingText::tr("a jump in time from %1 s to %2 s (the median step is "
                                           "%3 s)")
                             .arg(text(from), text(to), text(median));
        }
        // Within a microsecond: times are written with 6 decimals.
        if (to - from > kRecordingMaxGapS + 1e-6) {
            m_error = RecordingText::tr("%1, lines %2 to %3: no complete frame for %4 s (from %5 "
                                        "s to %6 s: %7), more than the %8 s the reader bridges")
                          .arg(m_path)
                          .arg(gap.firstLine)
                          .arg(gap.lastLine)
                          .arg(text(to - from), text(from), text(to), gap.reason)
                          .arg(kRecordingMaxGapS);
            return std::nullopt;
        }
        const planner::BodyFrame start = out.frames.back();
        const auto fill = [&](double t) {
            if (qsizetype(out.time.size()) >= kRecordingMaxFrames)
                return false;
            out.time.push_back(t);
            out.frames.push_back(interpolate(start, frame, (t - from) / (to - from)));
            ++gap.frames;
            return true;
        };
        bool fits = true;
        for (std::size_t k = g; k < h && fits; ++k) {
            if (k > g)
                fits = fill(m_rows[k].time);
            const double step = m_rows[k + 1].time - m_rows[k].time;
            if (step > jump) {
                const double missing = std::round(step / median) - 1.0;
                const int count = int(std::clamp(missing, 1.0, double(kRecordingMaxFrames)));
                for (int j = 1; j <= count && fits; ++j)
                    fits = fill(m_rows[k].time + step * double(j) / double(count + 1));
            }
        }
        if (!fits) {
            m_error = RecordingText::tr("%1, line %2: more than %3 samples")
                          .arg(m_path)
                          .arg(gap.lastLine)
                          .arg(kRecordingMaxFrames);
            return std::nullopt;
        }
        out.time.push_back(to);
        out.frames.push_back(frame);
        gaps.push_back(gap);
        g = h;
    }
    // Dropped duplicates were noted while reading; the gaps in the order of their lines.
    gaps.insert(gaps.end(), out.gaps.begin(), out.gaps.end());
    std::stable_sort(gaps.begin(), gaps.end(), [](const RecordingGap &a, const RecordingGap &b) {
        return a.firstLine < b.firstLine;
    });
    out.gaps = std::move(gaps);
    // An event after the last sample: at the last sample's time.
    for (const std::size_t e : m_pendingEvents)
        out.events[e].time = out.time.back();
    return std::move(out);
}

} // namespace

std::optional<Recording> loadRecording(const QString &path, QString *error)
{
    return Reader(path).read(error);
}

} // namespace bs
