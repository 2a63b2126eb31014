// The recording reader (model/recording.h; the format is docs/recording-format.md).
#include "model/recording.h"

#include "delimited_text.h"
#include "input_file.h"
#include "model/pipeline.h"

#include <QCoreApplication>
#include <QFile>
#include <QRegularExpression>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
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

//! Why a sample is missing: the first needed column whose cell is NaN or empty, or a repeated
//! frame. Kept small: a recording may have millions of samples.
struct Missing
{
    enum Kind : std::uint8_t
    {
        None,
        Nan,
        Empty,
        Repeated,
    };
    Kind kind = None;
    int column = -1; //!< the file's, from 0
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
    //! Why sample `i` is missing, in the user's language.
    QString reason(std::size_t i) const;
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
    // The samples: their frames (NaN where missing) in m_recording.frames, and these.
    std::vector<double> m_times;
    std::vector<qsizetype> m_lines;
    std::vector<Missing> m_missing;
    std::array<double, kNeeded> m_previous{};     //!< the last sample's values, as in the file
    std::array<double, kNeeded> m_lastComplete{}; //!< those of the last complete sample
    bool m_haveComplete = false;
    std::vector<std::size_t> m_pendingEvents; //!< events waiting for the next sample's time
    std::vector<QByteArrayView> m_cells;
};

QString Reader::reason(std::size_t i) const
{
    const Missing &m = m_missing[i];
    switch (m.kind) {
    case Missing::Nan:
        return RecordingText::tr("NaN in %1 (column %2)")
            .arg(m_names.value(m.column))
            .arg(m.column + 1);
    case Missing::Empty:
        return RecordingText::tr("empty cell in %1 (column %2)")
            .arg(m_names.value(m.column))
            .arg(m.column + 1);
    case Missing::Repeated:
        return RecordingText::tr("repeated frame");
    case Missing::None:
        break;
    }
    return {};
}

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
        if (!m_lines.empty())
            return fail(RecordingText::tr("%1, line %2: the units line \"%3\" must come before "
                                          "the first sample (line %4)")
                            .arg(m_path)
                            .arg(line)
                            .arg(text.left(40))
                            .arg(m_lines.front()));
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
    // A project, a motion file or a glTF scene given as a recording: named for what it is.
    if (m_timeColumn < 0 && line.trimmed().startsWith('{')) {
        QString what = describeNonProjectFile(m_path);
        if (what.isEmpty() && loadProject(m_path, nullptr))
            what = RecordingText::tr("a Balance Studio project");
        if (!what.isEmpty())
            return fail(RecordingText::tr("%1: this is %2, not a recording").arg(m_path, what));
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
    if (qsizetype(m_times.size()) == kRecordingMaxFrames)
        return fail(RecordingText::tr("%1, line %2: more than %3 samples")
                        .arg(m_path)
                        .arg(number)
                        .arg(kRecordingMaxFrames));
    const QByteArrayView timeCell = m_cells[std::size_t(m_timeColumn)];
    const std::optional<double> parsedTime = detail::number(timeCell);
    if (!parsedTime)
        return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): \"%5\" is not a number"),
                       number, m_timeColumn)
                        .arg(detail::cellText(timeCell)));
    if (!std::isfinite(*parsedTime))
        return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): the time must be a "
                                         "finite number, got \"%5\""),
                       number, m_timeColumn)
                        .arg(detail::cellText(timeCell)));
    const double time = *parsedTime;
    std::array<double, kNeeded> values{};
    Missing missing;
    const double toMetres = m_recording.millimetres ? 0.001 : 1.0;
    const QString unit = m_recording.millimetres ? QStringLiteral("mm") : QStringLiteral("m");
    for (int k = 0; k < kNeeded; ++k) {
        const int c = m_column[std::size_t(k)];
        const QByteArrayView cell = m_cells[std::size_t(c)];
        double &v = values[std::size_t(k)];
        if (cell.isEmpty()) {
            v = std::numeric_limits<double>::quiet_NaN();
            if (missing.kind == Missing::None)
                missing = {Missing::Empty, c};
            continue;
        }
        const std::optional<double> value = detail::number(cell);
        if (!value)
            return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): \"%5\" is not a number"),
                           number, c)
                            .arg(detail::cellText(cell)));
        v = *value;
        if (std::isnan(v)) {
            if (missing.kind == Missing::None)
                missing = {Missing::Nan, c};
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
        m_recording.events[e].time = time;
    m_pendingEvents.clear();
    if (!m_times.empty()) {
        const double previous = m_times.back();
        if (time < previous)
            return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): the time %5 s is "
                                             "before the previous sample's, %6 s (line %7)"),
                           number, m_timeColumn)
                            .arg(detail::cellText(timeCell), text(previous))
                            .arg(m_lines.back()));
        if (time == previous) {
            if (!sameValues(values, m_previous))
                return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): the time %5 s "
                                                 "is that of line %6, with other values"),
                               number, m_timeColumn)
                                .arg(detail::cellText(timeCell))
                                .arg(m_lines.back()));
            // A duplicated line: dropped, and said so.
            RecordingGap gap;
            gap.from = gap.to = time;
            gap.firstLine = gap.lastLine = number;
            gap.reason = RecordingText::tr("a duplicate of line %1, dropped").arg(m_lines.back());
            m_recording.gaps.push_back(gap);
            return true;
        }
        if (time - m_times.front() > kRecordingMaxDuration)
            return fail(at(RecordingText::tr("%1, line %2, column %3 (%4): %5 s is more than "
                                             "%6 s after the first sample (line %7)"),
                           number, m_timeColumn)
                            .arg(detail::cellText(timeCell))
                            .arg(kRecordingMaxDuration)
                            .arg(m_lines.front()));
    }
    if (missing.kind == Missing::None) {
        // D-Flow holds a frame it did not get at the last one's values.
        if (m_haveComplete && values == m_lastComplete)
            missing.kind = Missing::Repeated;
        m_lastComplete = values;
        m_haveComplete = true;
    }
    m_previous = values;
    m_times.push_back(time);
    m_lines.push_back(number);
    m_missing.push_back(missing);
    m_recording.frames.push_back(platformFrame(values, m_recording.millimetres ? 1.0 : 1000.0));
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
    detail::InputFile file;
    if (!detail::openInputFile(file, m_path, kRecordingMaxBytes, &m_error))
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
    const std::size_t n = m_times.size();
    if (n < 2) {
        m_error = RecordingText::tr("%1: a recording needs at least 2 samples after its header "
                                    "(line %2), the file has %3")
                      .arg(m_path)
                      .arg(m_headerLine)
                      .arg(n);
        return std::nullopt;
    }
    const std::vector<double> &t = m_times;
    const auto isMissing = [&](std::size_t i) { return m_missing[i].kind != Missing::None; };
    // The median step, and what is a jump in time (docs/recording-format.md, "Missing samples").
    std::vector<double> steps(n - 1);
    for (std::size_t i = 1; i < n; ++i)
        steps[i - 1] = t[i] - t[i - 1];
    std::nth_element(steps.begin(), steps.begin() + std::ptrdiff_t(steps.size() / 2), steps.end());
    const double median = steps[steps.size() / 2];
    steps = {};
    const double jump = 1.5 * median;
    // The frames missing in a jump of `step` (at least 1; the frame bound is checked below).
    const auto jumpFrames = [&](double step) {
        return qsizetype(
            std::clamp(std::round(step / median) - 1.0, 1.0, double(kRecordingMaxFrames)));
    };
    m_recording.rateHz = 1.0 / median;

    // A recording begins and ends with a complete frame: nothing to bridge from or to.
    if (isMissing(0)) {
        std::size_t last = 0;
        while (last + 1 < n && isMissing(last + 1))
            ++last;
        m_error = RecordingText::tr("%1, lines %2 to %3 (%4 s to %5 s): the recording begins "
                                    "without a complete frame: %6")
                      .arg(m_path)
                      .arg(m_lines.front())
                      .arg(m_lines[last])
                      .arg(text(t.front()), text(t[last]), reason(0));
        return std::nullopt;
    }
    if (isMissing(n - 1)) {
        std::size_t first = n - 1;
        while (isMissing(first - 1))
            --first;
        m_error = RecordingText::tr("%1, lines %2 to %3 (%4 s to %5 s): the recording ends "
                                    "without a complete frame: %6")
                      .arg(m_path)
                      .arg(m_lines[first])
                      .arg(m_lines.back())
                      .arg(text(t[first]), text(t.back()), reason(first));
        return std::nullopt;
    }

    // The runs of missing samples, each between two complete samples g and h.
    struct Run
    {
        std::size_t g, h;
    };
    std::vector<Run> runs;
    std::vector<RecordingGap> gaps;
    qsizetype inserted = 0; // frames the jumps add
    std::size_t g = 0;
    for (std::size_t h = 1; h < n; ++h) {
        if (isMissing(h))
            continue;
        qsizetype added = 0;
        for (std::size_t k = g; k < h; ++k) {
            if (t[k + 1] - t[k] > jump)
                added += jumpFrames(t[k + 1] - t[k]);
        }
        if (h == g + 1 && added == 0) {
            g = h;
            continue;
        }
        RecordingGap gap;
        gap.from = t[g];
        gap.to = t[h];
        const bool rows = h > g + 1;
        gap.firstLine = m_lines[rows ? g + 1 : g];
        gap.lastLine = m_lines[rows ? h - 1 : h];
        gap.frames = int(qsizetype(h - g - 1) + added);
        gap.reason = rows ? reason(g + 1)
                          : RecordingText::tr("a jump in time from %1 s to %2 s (the median "
                                              "step is %3 s)")
                                .arg(text(gap.from), text(gap.to), text(median));
        // Within a microsecond: times are written with 6 decimals.
        if (gap.to - gap.from > kRecordingMaxGapS + 1e-6) {
            m_error = RecordingText::tr("%1, lines %2 to %3: no complete frame for %4 s (from %5 "
                                        "s to %6 s: %7), more than the %8 s the reader bridges")
                          .arg(m_path)
                          .arg(gap.firstLine)
                          .arg(gap.lastLine)
                          .arg(text(gap.to - gap.from), text(gap.from), text(gap.to), gap.reason)
                          .arg(kRecordingMaxGapS);
            return std::nullopt;
        }
        inserted += added;
        if (qsizetype(n) + inserted > kRecordingMaxFrames) {
            m_error = RecordingText::tr("%1, line %2: more than %3 samples")
                          .arg(m_path)
                          .arg(gap.lastLine)
                          .arg(kRecordingMaxFrames);
            return std::nullopt;
        }
        runs.push_back({g, h});
        gaps.push_back(gap);
        g = h;
    }

    // Linear interpolation between the complete samples around each run, at the missing
    // samples' own times and, in a jump, at evenly spaced times.
    std::vector<planner::BodyFrame> &frames = m_recording.frames;
    const auto bridge = [&](const Run &run, const auto &output) {
        const planner::BodyFrame a = frames[run.g], b = frames[run.h];
        const double from = t[run.g], to = t[run.h];
        const auto put = [&](double time) {
            output(time, interpolate(a, b, (time - from) / (to - from)));
        };
        for (std::size_t k = run.g; k < run.h; ++k) {
            if (k > run.g)
                put(t[k]);
            const double step = t[k + 1] - t[k];
            if (step > jump) {
                const qsizetype count = jumpFrames(step);
                for (qsizetype j = 1; j <= count; ++j)
                    put(t[k] + step * double(j) / double(count + 1));
            }
        }
    };
    if (inserted == 0) {
        // In place: the missing samples are where their lines were.
        for (const Run &run : runs) {
            std::size_t k = run.g;
            bridge(run, [&](double, const planner::BodyFrame &f) { frames[++k] = f; });
        }
        m_recording.time = std::move(m_times);
    } else {
        std::vector<double> time;
        std::vector<planner::BodyFrame> filled;
        time.reserve(n + std::size_t(inserted));
        filled.reserve(n + std::size_t(inserted));
        auto run = runs.begin();
        for (std::size_t i = 0; i < n; ++i) {
            if (isMissing(i))
                continue;
            if (run != runs.end() && run->h == i) {
                bridge(*run, [&](double when, const planner::BodyFrame &f) {
                    time.push_back(when);
                    filled.push_back(f);
                });
                ++run;
            }
            time.push_back(t[i]);
            filled.push_back(frames[i]);
        }
        m_recording.time = std::move(time);
        frames = std::move(filled);
    }
    // Dropped duplicates were noted while reading; the gaps in the order of their lines.
    gaps.insert(gaps.end(), m_recording.gaps.begin(), m_recording.gaps.end());
    std::stable_sort(gaps.begin(), gaps.end(), [](const RecordingGap &x, const RecordingGap &y) {
        return x.firstLine < y.firstLine;
    });
    m_recording.gaps = std::move(gaps);
    // An event after the last sample: at the last sample's time.
    for (const std::size_t e : m_pendingEvents)
        m_recording.events[e].time = m_recording.time.back();
    return std::move(m_recording);
}

} // namespace

std::optional<Recording> loadRecording(const QString &path, QString *error)
{
    return Reader(path).read(error);
}

} // namespace bs
