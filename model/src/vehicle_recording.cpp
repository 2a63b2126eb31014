// The vehicle recording of a washout segment (model/vehicle_recording.h).
#include "model/vehicle_recording.h"

#include "delimited_text.h"
#include "input_file.h"

#include <QCoreApplication>
#include <QFile>

#include <cmath>
#include <numbers>

namespace bs {

namespace {

struct VehicleRecordingText
{
    Q_DECLARE_TR_FUNCTIONS(bs::VehicleRecording)
};

constexpr int kColumns = 7;
const char *const kColumnNames[kColumns] = {"time_s", "ax", "ay", "az", "p", "q", "r"};

bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

bool isSample(QByteArrayView line)
{
    return !line.isEmpty() && !line.startsWith('#');
}

} // namespace

std::optional<std::vector<planner::VehicleSample>> loadVehicleRecording(const QString &path,
                                                                        QString *error)
{
    detail::InputFile file;
    if (!detail::openInputFile(file, path, kVehicleRecordingMaxBytes, error))
        return std::nullopt;
    // The samples are counted before any value is parsed.
    qsizetype dataLines = 0;
    {
        detail::LineReader counter(file, kVehicleRecordingMaxLineLength);
        QByteArrayView line;
        while (counter.next(line)) {
            if (isSample(line.trimmed()))
                ++dataLines;
        }
        if (counter.failed()) {
            fail(error, counter.failure(path));
            return std::nullopt;
        }
    }
    if (dataLines > kVehicleRecordingMaxSamples + 1) {
        fail(error, VehicleRecordingText::tr(
                        "%1: %2 lines of samples, more than the %3 a vehicle recording may "
                        "hold")
                        .arg(path)
                        .arg(dataLines)
                        .arg(kVehicleRecordingMaxSamples));
        return std::nullopt;
    }
    file.seek(0);
    detail::LineReader lines(file, kVehicleRecordingMaxLineLength);

    std::vector<planner::VehicleSample> samples;
    samples.reserve(std::size_t(dataLines));
    char separator = 0;
    bool first = true;
    std::vector<QByteArrayView> cells;
    QByteArrayView untrimmed;
    while (lines.next(untrimmed)) {
        const QByteArrayView line = untrimmed.trimmed();
        const qsizetype lineNumber = lines.number();
        if (!isSample(line))
            continue;
        if (separator == 0)
            separator = detail::separatorOf(line, "\t;,");
        detail::splitCells(line, separator, cells);
        if (first) {
            first = false;
            // A header is a first line that does not start with a number.
            if (!detail::number(cells.front())) {
                bool matches = cells.size() == std::size_t(kColumns);
                for (int c = 0; matches && c < kColumns; ++c)
                    matches =
                        cells[std::size_t(c)].compare(kColumnNames[c], Qt::CaseInsensitive) == 0;
                if (!matches) {
                    fail(error, VehicleRecordingText::tr("%1, line %2: the header must be "
                                                         "\"time_s,ax,ay,az,p,q,r\", got \"%3\"")
                                    .arg(path)
                                    .arg(lineNumber)
                                    .arg(QString::fromUtf8(
                                        line.first(std::min<qsizetype>(line.size(), 200)))));
                    return std::nullopt;
                }
                continue;
            }
        }
        if (cells.size() != kColumns) {
            fail(error, VehicleRecordingText::tr(
                            "%1, line %2: %3 values, expected 7 (time_s, ax, ay, az, p, q, r "
                            "separated by \"%4\")")
                            .arg(path)
                            .arg(lineNumber)
                            .arg(cells.size())
                            .arg(separator == '\t' ? QStringLiteral("\\t")
                                                   : QString(QLatin1Char(separator))));
            return std::nullopt;
        }
        std::array<double, kColumns> v{};
        for (int c = 0; c < kColumns; ++c) {
            const QByteArrayView cell = cells[std::size_t(c)];
            const std::optional<double> value = detail::finiteNumber(cell);
            if (!value) {
                fail(error,
                     VehicleRecordingText::tr("%1, line %2, column %3 (%4): \"%5\" is not a number")
                         .arg(path)
                         .arg(lineNumber)
                         .arg(c + 1)
                         .arg(QLatin1String(kColumnNames[c]), detail::cellText(cell)));
                return std::nullopt;
            }
            v[std::size_t(c)] = *value;
            const double bound = c == 0   ? kVehicleRecordingMaxTime
                                 : c <= 3 ? kVehicleRecordingMaxForce
                                          : kVehicleRecordingMaxRate;
            if (std::abs(v[std::size_t(c)]) > bound) {
                fail(error, VehicleRecordingText::tr(
                                "%1, line %2, column %3 (%4): %5 is beyond the bound %6")
                                .arg(path)
                                .arg(lineNumber)
                                .arg(c + 1)
                                .arg(QLatin1String(kColumnNames[c]))
                                .arg(v[std::size_t(c)])
                                .arg(bound));
                return std::nullopt;
            }
        }
        if (!samples.empty() && !(v[0] > samples.back().time)) {
            fail(error, VehicleRecordingText::tr(
                            "%1, line %2, column 1 (time_s): %3 s is not after the previous "
                            "time, %4 s")
                            .arg(path)
                            .arg(lineNumber)
                            .arg(v[0])
                            .arg(samples.back().time));
            return std::nullopt;
        }
        if (!samples.empty() && v[0] - samples.front().time > kVehicleRecordingMaxDuration) {
            fail(error, VehicleRecordingText::tr(
                            "%1, line %2, column 1 (time_s): %3 s is more than %4 s after "
                            "the first sample")
                            .arg(path)
                            .arg(lineNumber)
                            .arg(v[0])
                            .arg(kVehicleRecordingMaxDuration));
            return std::nullopt;
        }
        planner::VehicleSample s;
        s.time = v[0];
        constexpr double kRad = std::numbers::pi / 180.0;
        for (std::size_t k = 0; k < 3; ++k) {
            s.specificForce[k] = v[1 + k];
            s.angularVelocity[k] = v[4 + k] * kRad;
        }
        samples.push_back(s);
    }
    if (lines.failed()) {
        fail(error, lines.failure(path));
        return std::nullopt;
    }
    if (samples.size() < 2) {
        fail(error, VehicleRecordingText::tr(
                        "%1: a vehicle recording needs at least 2 samples, the file has %2")
                        .arg(path)
                        .arg(samples.size()));
        return std::nullopt;
    }
    return samples;
}

} // namespace bs
