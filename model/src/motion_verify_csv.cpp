// Verification of the motion CSV: its header, the checksum of the sample lines as written, then
// the shared sample checks on the lengths.
#include "motion_verify_samples.h"

#include <QCryptographicHash>
#include <QMap>

#include <algorithm>
#include <cmath>

namespace bs::verify {

namespace {

class CsvVerifier : public SampleVerifier
{
public:
    using SampleVerifier::SampleVerifier;

    MotionCheck run(const QByteArray &bytes)
    {
        m_check.kind = QStringLiteral("csv");
        QMap<QByteArray, QByteArray> header;
        qsizetype pos = 0;
        while (pos < bytes.size() && bytes.at(pos) == '#') {
            qsizetype end = bytes.indexOf('\n', pos);
            if (end < 0)
                return fail(MotionVerifyText::tr("the header is truncated"));
            const QByteArray line = bytes.mid(pos + 1, end - pos - 1).trimmed();
            const qsizetype colon = line.indexOf(':');
            if (colon > 0 && line.left(colon).trimmed() != "cue")
                header.insert(line.left(colon).trimmed(), line.mid(colon + 1).trimmed());
            pos = end + 1;
        }
        const QByteArray data = bytes.mid(pos);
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
        if (header.contains("limit_use_percent")) {
            if (!headerNumbers("limit_use_percent", 1, v))
                v = {NAN};
            if (auto r = applyLimitUse(QStringLiteral("limit_use_percent"), v[0]))
                return *r;
        }

        m_check.samplesSha256 =
            QString::fromLatin1(QCryptographicHash::hash(data, QCryptographicHash::Sha256).toHex());
        if (auto r = checkChecksum(QStringLiteral("sha256"),
                                   QString::fromLatin1(header.value("sha256"))))
            return *r;
        m_samples.clear();
        const QList<QByteArray> rows = data.split('\n');
        for (qsizetype r = 0; r < rows.size(); ++r) {
            if (rows[r].isEmpty() && r + 1 == rows.size())
                break;
            const QList<QByteArray> cells = rows[r].split(',');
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
            if (!ok)
                return fail(
                    MotionVerifyText::tr("line %1 of the samples: must be 7 numbers (t, L1..L6)")
                        .arg(r + 1));
            m_samples.push_back(s);
        }
        m_check.samples = qint64(m_samples.size());
        if (double(m_samples.size()) != declaredCount)
            return fail(badField(QStringLiteral("samples"),
                                 MotionVerifyText::tr("%1 samples, but the header says %2")
                                     .arg(m_samples.size())
                                     .arg(num(declaredCount))));
        if (auto r = checkSampleTimes(kSampleRounding + 1e-12 * m_total))
            return *r;
        if (auto r = checkSampleValues(false))
            return *r;
        if (auto r = checkFiniteDifferences())
            return *r;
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

MotionCheck verifyMotionCsv(const QString &path, const QByteArray &bytes)
{
    return CsvVerifier(path).run(bytes);
}

} // namespace bs::verify
