// Verification of the motion CSV: its header, the checksum of the sample lines as written, then
// the shared sample checks on the lengths.
#include "motion_verify_samples.h"

#include "sha256.h"

#include <QFileDevice>
#include <QMap>

#include <algorithm>
#include <cmath>

namespace bs::verify {

namespace {

using detail::Sha256;

class CsvVerifier : public SampleVerifier
{
public:
    using SampleVerifier::SampleVerifier;

    MotionCheck run(QIODevice &file)
    {
        m_check.kind = QStringLiteral("csv");
        QMap<QByteArray, QByteArray> header;
        while (!file.atEnd() && file.peek(1) == "#") {
            const QByteArray raw = file.readLine();
            if (!raw.endsWith('\n'))
                return fail(MotionVerifyText::tr("the header is truncated"));
            const QByteArray line = raw.mid(1, raw.size() - 2).trimmed();
            const qsizetype colon = line.indexOf(':');
            const QByteArray key = line.left(colon).trimmed();
            if (colon <= 0 || key == "cue")
                continue;
            // As in a JSON file: a header that says two things is refused, not read by its last.
            if (header.contains(key))
                return fail(badField(QString::fromUtf8(key.left(60)),
                                     MotionVerifyText::tr("is given more than once")));
            header.insert(key, line.mid(colon + 1).trimmed());
        }
        if (header.value("format") != kCsvFormat)
            return fail(
                badField(QStringLiteral("format"),
                         MotionVerifyText::tr("must be \"%1\"").arg(QLatin1String(kCsvFormat))));
        if (header.value("version") != QByteArray::number(kVersion))
            return fail(badField(QStringLiteral("version"),
                                 MotionVerifyText::tr("this verifier reads version %1, got \"%2\"")
                                     .arg(kVersion)
                                     .arg(QString::fromUtf8(header.value("version")))));
        auto headerNumbers = [&](const char *key, int count, std::vector<double> &out) {
            const QList<QByteArray> parts = header.value(key).split(',');
            out.clear();
            if (parts.size() != count)
                return false;
            for (const QByteArray &p : parts) {
                bool ok = false;
                out.push_back(p.trimmed().toDouble(&ok));
                if (!ok || !std::isfinite(out.back()))
                    return false;
            }
            return true;
        };
        std::vector<double> v;
        for (const char *key : {"rate_hz", "total_time_s", "samples"})
            if (!headerNumbers(key, 1, v))
                return fail(badField(QLatin1String(key),
                                     MotionVerifyText::tr("a header number is missing")));
        headerNumbers("rate_hz", 1, v);
        m_rate = v[0];
        headerNumbers("total_time_s", 1, v);
        m_total = v[0];
        headerNumbers("samples", 1, v);
        const double declaredCount = v[0];
        if (!(m_rate >= 10.0 && m_rate <= 1000.0) || !(m_total > 0.0))
            return fail(
                badField(QStringLiteral("rate_hz"),
                         MotionVerifyText::tr("must be 10-1000 Hz with a positive total time")));
        m_check.rateHz = m_rate;
        m_check.totalTime = m_total;
        if (!headerNumbers("stroke_mm", 2, v) || !(v[0] < v[1]))
            return fail(
                badField(QStringLiteral("stroke_mm"), MotionVerifyText::tr("must be min,max")));
        m_limits.strokeMin = v[0];
        m_limits.strokeMax = v[1];
        if (!headerNumbers("velocity_limit_mm_s", kCylinders, v))
            return fail(badField(QStringLiteral("velocity_limit_mm_s"),
                                 MotionVerifyText::tr("must be 6 numbers")));
        std::copy(v.begin(), v.end(), m_limits.velocity.begin());
        if (!headerNumbers("acceleration_limit_mm_s2", kCylinders, v))
            return fail(badField(QStringLiteral("acceleration_limit_mm_s2"),
                                 MotionVerifyText::tr("must be 6 numbers")));
        std::copy(v.begin(), v.end(), m_limits.acceleration.begin());
        if (auto r = checkDeclaredBounds(
                {QStringLiteral("stroke_mm"), QStringLiteral("velocity_limit_mm_s"),
                 QStringLiteral("acceleration_limit_mm_s2"), QStringLiteral("total_time_s")}))
            return *r;
        if (header.contains("limit_use_percent")) {
            if (!headerNumbers("limit_use_percent", 1, v))
                v = {NAN};
            if (auto r = applyLimitUse(QStringLiteral("limit_use_percent"), v[0]))
                return *r;
        }

        // The data lines, one at a time: hashed exactly as they are, parsed, checked as they
        // come; the checks' first violations are reported in the order of docs/motion-format.md.
        // The header's count is only an expectation here (checked against the rows at the end):
        // clamped before the conversion, which is undefined beyond size_t (a header of 1e30).
        beginSamples(
            std::isfinite(declaredCount) ? std::size_t(std::clamp(declaredCount, 0.0, 1e15)) : 0,
            {kSampleRounding + 1e-12 * m_total, true, false, true});
        Sha256 hash;
        std::optional<MotionCheck> rowProblem;
        qint64 rows = 0;
        while (!file.atEnd()) {
            const QByteArray raw = file.readLine();
            hash.add(raw);
            const QByteArray row = raw.endsWith('\n') ? raw.chopped(1) : raw;
            ++rows;
            if (rowProblem)
                continue;
            const QList<QByteArray> cells = row.split(',');
            Sample s;
            bool ok = cells.size() == 1 + kCylinders;
            for (int c = 0; ok && c < cells.size(); ++c) {
                const double x = cells[c].toDouble(&ok);
                ok = ok && std::isfinite(x);
                if (c == 0)
                    s.time = x;
                else
                    s.length[c - 1] = x;
            }
            if (!ok) {
                rowProblem = fail(
                    MotionVerifyText::tr("line %1 of the samples: must be 7 numbers (t, L1..L6)")
                        .arg(rows));
                continue;
            }
            addSample(s);
        }
        if (const auto *device = qobject_cast<const QFileDevice *>(&file);
            device && device->error() != QFileDevice::NoError)
            return fail(MotionVerifyText::tr("cannot read the file: %1").arg(file.errorString()));
        m_check.samplesSha256 = QString::fromLatin1(hash.hex());
        if (auto r = checkChecksum(QStringLiteral("sha256"),
                                   QString::fromLatin1(header.value("sha256"))))
            return *r;
        if (rowProblem)
            return *rowProblem;
        m_check.samples = rows;
        if (double(rows) != declaredCount)
            return fail(badField(QStringLiteral("samples"),
                                 MotionVerifyText::tr("%1 samples, but the header says %2")
                                     .arg(rows)
                                     .arg(num(declaredCount))));
        endSamples();
        if (timeViolation())
            return *timeViolation();
        if (valueViolation())
            return *valueViolation();
        if (finiteDifferenceViolation())
            return *finiteDifferenceViolation();
        const QString scene = QString::fromUtf8(header.value("scene"));
        if (!scene.isEmpty() && scene != QLatin1String("none")) {
            if (auto r = checkSceneFile(scene, QString::fromLatin1(header.value("scene_sha256")),
                                        QString::fromUtf8(header.value("platform_node")), {}))
                return *r;
        }
        m_check.ok = true;
        return m_check;
    }
};

} // namespace

MotionCheck verifyMotionCsv(const QString &path, QIODevice &file)
{
    return CsvVerifier(path).run(file);
}

} // namespace bs::verify
