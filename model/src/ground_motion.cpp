// Ground acceleration records (model/ground_motion.h).
#include "model/ground_motion.h"

#include "delimited_text.h"
#include "input_file.h"

#include <QCoreApplication>
#include <QFile>
#include <QRegularExpression>
#include <QStringList>

#include <cmath>
#include <vector>

namespace bs {

namespace {

struct GroundMotionText
{
    Q_DECLARE_TR_FUNCTIONS(bs::GroundMotion)
};

//! The next line of `reader` as text without surrounding white space; false at the end or on an
//! error (then reader.failed()).
bool nextLine(detail::LineReader &reader, QString &line)
{
    QByteArrayView bytes;
    if (!reader.next(bytes))
        return false;
    line = QString::fromUtf8(bytes).trimmed();
    return true;
}

std::optional<double> number(const QString &text)
{
    return detail::finiteNumber(text.toUtf8());
}

std::optional<planner::GroundMotion> fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return std::nullopt;
}

std::optional<planner::GroundMotion> readAt2(QFile &file, const QString &path, QString *error)
{
    detail::LineReader reader(file, kGroundMotionMaxLineLength);
    QString line;
    for (int header = 1; header <= 4; ++header) {
        if (!nextLine(reader, line))
            return fail(error, reader.failed()
                                   ? reader.failure(path)
                                   : GroundMotionText::tr("%1: the file ends after %2 of the 4 "
                                                          "header lines")
                                         .arg(path)
                                         .arg(reader.number()));
    }
    // NGA-West2: "NPTS=  5000, DT=   .0050 SEC"; the older NGA files: "5000    .0050    NPTS, DT".
    static const QRegularExpression named(
        QStringLiteral("NPTS\\s*=\\s*([^\\s,]*)\\s*,?\\s*DT\\s*=\\s*([^\\s,]*)"),
        QRegularExpression::CaseInsensitiveOption);
    static const QRegularExpression leading(QStringLiteral("^(\\S+)\\s+(\\S+)\\s+NPTS"),
                                            QRegularExpression::CaseInsensitiveOption);
    QRegularExpressionMatch match = named.match(line);
    if (!match.hasMatch())
        match = leading.match(line);
    if (!match.hasMatch())
        return fail(error, GroundMotionText::tr("%1: line 4: expected \"NPTS= n, DT= step SEC\", "
                                                "got \"%2\"")
                               .arg(path, line.left(80)));
    bool nptsOk = false;
    const qlonglong npts = match.captured(1).toLongLong(&nptsOk);
    if (!nptsOk || npts < 4 || npts > kGroundMotionMaxSamples)
        return fail(error, GroundMotionText::tr("%1: line 4: NPTS must be a whole number from 4 "
                                                "to %2, got \"%3\"")
                               .arg(path)
                               .arg(kGroundMotionMaxSamples)
                               .arg(match.captured(1)));
    const std::optional<double> dt = number(match.captured(2));
    if (!dt || *dt <= 0.0)
        return fail(error, GroundMotionText::tr("%1: line 4: DT must be a positive number, got "
                                                "\"%2\"")
                               .arg(path, match.captured(2)));
    planner::GroundMotion motion;
    motion.dt = *dt;
    // Every value takes two bytes at least: a hostile NPTS cannot reserve more than the file holds.
    motion.acceleration.reserve(std::size_t(std::min<qint64>(npts, file.size() / 2)));
    static const QRegularExpression space(QStringLiteral("\\s+"));
    while (nextLine(reader, line)) {
        if (line.isEmpty())
            continue;
        for (const QString &field : line.split(space, Qt::SkipEmptyParts)) {
            const std::optional<double> value = number(field);
            if (!value)
                return fail(error, GroundMotionText::tr("%1: line %2: not a number, got \"%3\"")
                                       .arg(path)
                                       .arg(reader.number())
                                       .arg(field.left(40)));
            if (qsizetype(motion.acceleration.size()) == npts)
                return fail(error, GroundMotionText::tr("%1: line %2: more values than NPTS = %3, "
                                                        "got \"%4\"")
                                       .arg(path)
                                       .arg(reader.number())
                                       .arg(npts)
                                       .arg(field.left(40)));
            motion.acceleration.push_back(*value * kStandardGravity);
        }
    }
    if (reader.failed())
        return fail(error, reader.failure(path));
    if (qsizetype(motion.acceleration.size()) < npts)
        return fail(error, GroundMotionText::tr("%1: line %2: the file ends after %3 of the "
                                                "NPTS = %4 values")
                               .arg(path)
                               .arg(reader.number())
                               .arg(motion.acceleration.size())
                               .arg(npts));
    return motion;
}

std::optional<planner::GroundMotion> readCsv(QFile &file, const QString &path, bool inG,
                                             QString *error)
{
    detail::LineReader reader(file, kGroundMotionMaxLineLength);
    std::vector<double> times, values;
    std::vector<qsizetype> lineNumbers;
    char separator = 0;
    bool first = true;
    std::vector<QByteArrayView> fields;
    QByteArrayView untrimmed;
    while (reader.next(untrimmed)) {
        const QByteArrayView line = untrimmed.trimmed();
        if (line.isEmpty())
            continue;
        if (separator == 0)
            separator = detail::separatorOf(line, ";\t,");
        detail::splitCells(line, separator, fields);
        const std::optional<double> t = detail::finiteNumber(fields[0]);
        const std::optional<double> a =
            fields.size() > 1 ? detail::finiteNumber(fields[1]) : std::nullopt;
        // A header is a first line that does not start with a number.
        const bool header = first && !t;
        first = false;
        if (header)
            continue;
        if (fields.size() != 2)
            return fail(error, GroundMotionText::tr("%1: line %2: expected 2 values (time [s] and "
                                                    "acceleration), got %3")
                                   .arg(path)
                                   .arg(reader.number())
                                   .arg(fields.size()));
        if (!t || !a) {
            return fail(error, GroundMotionText::tr("%1: line %2: not a number, got \"%3\"")
                                   .arg(path)
                                   .arg(reader.number())
                                   .arg(detail::cellText(!t ? fields[0] : fields[1])));
        }
        if (qsizetype(times.size()) == kGroundMotionMaxSamples)
            return fail(error, GroundMotionText::tr("%1: line %2: more than %3 samples")
                                   .arg(path)
                                   .arg(reader.number())
                                   .arg(kGroundMotionMaxSamples));
        if (!times.empty() && !(*t > times.back()))
            return fail(error, GroundMotionText::tr("%1: line %2: the time must increase, got %3 s "
                                                    "after %4 s")
                                   .arg(path)
                                   .arg(reader.number())
                                   .arg(*t)
                                   .arg(times.back()));
        times.push_back(*t);
        values.push_back(inG ? *a * kStandardGravity : *a);
        lineNumbers.push_back(reader.number());
    }
    if (reader.failed())
        return fail(error, reader.failure(path));
    if (times.size() < 4)
        return fail(error, GroundMotionText::tr("%1: a record needs at least 4 samples, got %2")
                               .arg(path)
                               .arg(times.size()));
    // Even sampling: every time within 1 % of a step of its place on the mean step's grid.
    const double dt = (times.back() - times.front()) / double(times.size() - 1);
    for (std::size_t k = 0; k < times.size(); ++k) {
        const double expected = times.front() + double(k) * dt;
        if (std::abs(times[k] - expected) > 0.01 * dt)
            return fail(error, GroundMotionText::tr("%1: line %2: the samples must be evenly "
                                                    "spaced (every %3 s), but the time is %4 s "
                                                    "instead of %5 s")
                                   .arg(path)
                                   .arg(lineNumbers[k])
                                   .arg(dt)
                                   .arg(times[k])
                                   .arg(expected));
    }
    planner::GroundMotion motion;
    motion.dt = dt;
    motion.acceleration = std::move(values);
    return motion;
}

} // namespace

std::optional<planner::GroundMotion> loadGroundMotion(const QString &path, bool csvInG,
                                                      QString *error)
{
    detail::InputFile file;
    if (!detail::openInputFile(file, path, kGroundMotionMaxBytes, error))
        return std::nullopt;
    if (path.endsWith(QLatin1String(".at2"), Qt::CaseInsensitive))
        return readAt2(file, path, error);
    return readCsv(file, path, csvInG, error);
}

} // namespace bs
