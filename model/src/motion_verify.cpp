// Verification of motion files, deliberately independent of motion_file.cpp and of the planner:
// it parses the file itself, recomputes the checksum with its own formatting, checks the cubic
// pieces in closed form and recomputes velocities and accelerations from the samples by finite
// differences. Tolerances are stated where they are used and in docs/motion-format.md.
#include "model/motion_verify.h"

#include "model/scene_link.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QMap>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <exception>
#include <vector>

namespace bs {

namespace {

constexpr int kCylinders = 6;
constexpr qint64 kMaxMotionBytes = qint64(1) << 30;
constexpr const char *kFormat = "balance-studio-motion";
constexpr const char *kCsvFormat = "balance-studio-motion-csv";
constexpr int kVersion = 1;
//! Identities that hold exactly in real arithmetic (continuity, interpolation, boundary values
//! of the pieces) are accepted to 1e-8 of the stroke or limit: far above rounding (1e-13), far
//! below anything a controller would notice.
constexpr double kIdentityRelTol = 1e-8;

using Values = std::array<double, kCylinders>;

//! Translation context of this file's messages (lupdate reads Q_DECLARE_TR_FUNCTIONS).
struct MotionVerifyText
{
    Q_DECLARE_TR_FUNCTIONS(bs::MotionVerify)
};

QString num(double value)
{
    return QString::number(value, 'g', 10);
}

//! The verifier's own canonical form of a sample value (docs/motion-format.md): printf "%.6f",
//! with "-0.000000" written as "0.000000".
QByteArray canonical(double value)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.6f", value);
    QByteArray text(buffer);
    bool zero = true;
    for (char c : text)
        zero = zero && (c == '-' || c == '0' || c == '.');
    if (zero && text.startsWith('-'))
        text.remove(0, 1);
    return text;
}

//! The motion's limits as the file states them.
struct Limits
{
    double strokeMin = 0.0, strokeMax = 0.0;
    Values velocity{}, acceleration{};
};

struct Sample
{
    double time = 0.0;
    Values length{}, velocity{}, acceleration{};
};

class Verifier
{
public:
    explicit Verifier(QString path)
        : m_path(std::move(path))
    {}

    MotionCheck run()
    {
        QFile file(m_path);
        if (!file.open(QIODevice::ReadOnly))
            return fail(MotionVerifyText::tr("cannot open the file: %1").arg(file.errorString()));
        if (file.size() > kMaxMotionBytes)
            return fail(MotionVerifyText::tr("the file is too large (%1 bytes)").arg(file.size()));
        const QByteArray bytes = file.readAll();
        if (file.error() != QFileDevice::NoError)
            return fail(MotionVerifyText::tr("cannot read the file: %1").arg(file.errorString()));
        if (bytes.startsWith("# format: ")) {
            m_check.kind = QStringLiteral("csv");
            return verifyCsv(bytes);
        }
        if (bytes.trimmed().startsWith('{')) {
            QJsonParseError error;
            const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
            if (error.error != QJsonParseError::NoError) {
                return fail(MotionVerifyText::tr(
                                "not valid JSON at offset %1 (%2): a truncated or damaged file")
                                .arg(error.offset)
                                .arg(error.errorString()));
            }
            const QJsonObject root = doc.object();
            if (root.value(QLatin1String("asset")).isObject()) // a .gltf
                return verifyGltf();
            m_check.kind = QStringLiteral("motion");
            return verifyMotion(root);
        }
        if (bytes.startsWith("glTF"))
            return verifyGltf();
        return fail(MotionVerifyText::tr(
                        "not a Balance Studio motion file (expected a %1 JSON file, a %2 file or "
                        "an exported glTF)")
                        .arg(QLatin1String(kFormat), QLatin1String(kCsvFormat)));
    }

private:
    MotionCheck fail(const QString &what, std::optional<MotionViolation> violation = {})
    {
        m_check.ok = false;
        m_check.message = MotionVerifyText::tr("%1: %2").arg(m_path, what).simplified();
        m_check.violation = std::move(violation);
        return m_check;
    }

    //! A limit or identity broken by one value: the message names time, cylinder, quantity,
    //! value and limit.
    MotionCheck violated(const QString &where, double time, int cylinder, const QString &quantity,
                         const QString &rule, double value, double limit, const QString &unit)
    {
        QString at = where;
        if (std::isfinite(time))
            at += MotionVerifyText::tr(" at t = %1 s").arg(QString::number(time, 'f', 6));
        if (cylinder > 0)
            at += MotionVerifyText::tr(", cylinder %1").arg(cylinder);
        auto withUnit = [&unit](double x) {
            return unit.isEmpty() ? num(x) : QStringLiteral("%1 %2").arg(num(x), unit);
        };
        return fail(MotionVerifyText::tr("%1: %2 %3 %4 %5")
                        .arg(at, quantity, withUnit(value), rule, withUnit(limit)),
                    MotionViolation{time, cylinder, quantity, value, limit, unit});
    }

    // ---- JSON helpers -------------------------------------------------------------------

    bool number(const QJsonValue &v, double &out)
    {
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return false;
        out = v.toDouble();
        return true;
    }

    bool values(const QJsonValue &v, Values &out)
    {
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.size() != kCylinders)
            return false;
        for (int j = 0; j < kCylinders; ++j)
            if (!number(a[j], out[j]))
                return false;
        return true;
    }

    QString badField(const QString &field, const QString &what)
    {
        return MotionVerifyText::tr("%1: %2").arg(field, what);
    }

    // ---- the JSON motion file -----------------------------------------------------------

    MotionCheck verifyMotion(const QJsonObject &root)
    {
        if (root.value(QLatin1String("format")).toString() != QLatin1String(kFormat)) {
            return fail(badField(QStringLiteral("format"),
                                 MotionVerifyText::tr("must be \"%1\", got %2")
                                     .arg(QLatin1String(kFormat),
                                          root.contains(QLatin1String("format"))
                                              ? QString::fromUtf8(
                                                    QJsonDocument(QJsonArray{root.value(
                                                                      QLatin1String("format"))})
                                                        .toJson(QJsonDocument::Compact))
                                                    .mid(1)
                                                    .chopped(1)
                                                    .left(60)
                                              : MotionVerifyText::tr("nothing"))),
                        MotionViolation{NAN, 0, QStringLiteral("format"), NAN, NAN, {}});
        }
        const QJsonValue version = root.value(QLatin1String("version"));
        if (!version.isDouble() || version.toDouble() != kVersion) {
            return fail(badField(QStringLiteral("version"),
                                 MotionVerifyText::tr("this verifier reads version %1, got %2")
                                     .arg(kVersion)
                                     .arg(version.isDouble() ? num(version.toDouble())
                                                             : MotionVerifyText::tr("no number"))),
                        MotionViolation{NAN,
                                        0,
                                        QStringLiteral("version"),
                                        version.toDouble(NAN),
                                        double(kVersion),
                                        {}});
        }

        // Limits the motion was planned for.
        const QJsonObject platform = root.value(QLatin1String("platform")).toObject();
        const QJsonArray stroke = platform.value(QLatin1String("stroke_mm")).toArray();
        if (stroke.size() != 2 || !number(stroke[0], m_limits.strokeMin) ||
            !number(stroke[1], m_limits.strokeMax) || !(m_limits.strokeMin < m_limits.strokeMax))
            return fail(badField(QStringLiteral("platform.stroke_mm"),
                                 MotionVerifyText::tr("must be [min, max] with min < max")));
        if (!values(platform.value(QLatin1String("velocity_limit_mm_s")), m_limits.velocity))
            return fail(badField(QStringLiteral("platform.velocity_limit_mm_s"),
                                 MotionVerifyText::tr("must be a list of 6 numbers")));
        if (!values(platform.value(QLatin1String("acceleration_limit_mm_s2")),
                    m_limits.acceleration))
            return fail(badField(QStringLiteral("platform.acceleration_limit_mm_s2"),
                                 MotionVerifyText::tr("must be a list of 6 numbers")));
        for (int j = 0; j < kCylinders; ++j)
            if (!(m_limits.velocity[j] > 0.0) || !(m_limits.acceleration[j] > 0.0))
                return fail(badField(QStringLiteral("platform"),
                                     MotionVerifyText::tr("limits must be positive")));

        const QJsonObject boundary = root.value(QLatin1String("boundary")).toObject();
        Values startV{}, endV{}, startA{}, endA{};
        const std::pair<const char *, Values *> boundaryKeys[] = {
            {"start_velocity_mm_s", &startV},
            {"end_velocity_mm_s", &endV},
            {"start_acceleration_mm_s2", &startA},
            {"end_acceleration_mm_s2", &endA}};
        for (const auto &[key, target] : boundaryKeys)
            if (!values(boundary.value(QLatin1String(key)), *target))
                return fail(badField(QStringLiteral("boundary.") + QLatin1String(key),
                                     MotionVerifyText::tr("must be a list of 6 numbers")));

        if (!number(root.value(QLatin1String("total_time_s")), m_total) || !(m_total > 0.0))
            return fail(badField(QStringLiteral("total_time_s"),
                                 MotionVerifyText::tr("must be a positive number")));
        m_check.totalTime = m_total;

        // Knots and pieces.
        const QJsonArray knotArray = root.value(QLatin1String("knots")).toArray();
        std::vector<double> knots;
        std::vector<int> realKnots; // knot index of via point 1, 2, ...
        for (qsizetype k = 0; k < knotArray.size(); ++k) {
            const QJsonObject knot = knotArray[k].toObject();
            double t = 0.0;
            if (!number(knot.value(QLatin1String("time_s")), t))
                return fail(badField(MotionVerifyText::tr("knots, knot %1").arg(k + 1),
                                     MotionVerifyText::tr("time_s is missing")));
            if (!knots.empty() && !(t > knots.back()))
                return violated(MotionVerifyText::tr("knots, knot %1").arg(k + 1), t, 0,
                                QStringLiteral("time"),
                                MotionVerifyText::tr("is not after the previous knot"), t,
                                knots.back(), QStringLiteral("s"));
            knots.push_back(t);
            if (!knot.value(QLatin1String("virtual")).toBool())
                realKnots.push_back(int(k));
        }
        const std::size_t pieceCount = knots.empty() ? 0 : knots.size() - 1;
        if (pieceCount < 3 || realKnots.size() + 2 != knots.size())
            return fail(
                badField(QStringLiteral("knots"),
                         MotionVerifyText::tr("need the real knots and two virtual knots")));
        if (knots.front() != 0.0)
            return violated(QStringLiteral("knots"), knots.front(), 0, QStringLiteral("time"),
                            MotionVerifyText::tr("must start at"), knots.front(), 0.0,
                            QStringLiteral("s"));
        if (std::abs(knots.back() - m_total) > 1e-9 * std::max(1.0, m_total))
            return violated(QStringLiteral("knots"), knots.back(), 0, QStringLiteral("time"),
                            MotionVerifyText::tr("must end at total_time_s"), knots.back(), m_total,
                            QStringLiteral("s"));
        const QJsonArray viaArray = root.value(QLatin1String("via_points_mm")).toArray();
        if (std::size_t(viaArray.size()) != realKnots.size())
            return fail(badField(QStringLiteral("via_points_mm"),
                                 MotionVerifyText::tr("%1 rows for %2 real knots")
                                     .arg(viaArray.size())
                                     .arg(realKnots.size())));
        std::vector<Values> via(realKnots.size());
        for (std::size_t i = 0; i < via.size(); ++i)
            if (!values(viaArray[qsizetype(i)], via[i]))
                return fail(badField(MotionVerifyText::tr("via_points_mm, via point %1").arg(i + 1),
                                     MotionVerifyText::tr("must be a list of 6 numbers")));

        const QJsonArray cylinders = root.value(QLatin1String("pieces"))
                                         .toObject()
                                         .value(QLatin1String("cylinders"))
                                         .toArray();
        if (cylinders.size() != kCylinders)
            return fail(badField(QStringLiteral("pieces.cylinders"),
                                 MotionVerifyText::tr("must hold 6 cylinders")));
        m_knots = knots;
        m_pieces.assign(kCylinders, {});
        for (int j = 0; j < kCylinders; ++j) {
            const QJsonArray pieces = cylinders[j].toArray();
            if (std::size_t(pieces.size()) != pieceCount)
                return fail(
                    badField(MotionVerifyText::tr("pieces.cylinders, cylinder %1").arg(j + 1),
                             MotionVerifyText::tr("%1 pieces for %2 knots")
                                 .arg(pieces.size())
                                 .arg(knots.size())));
            for (qsizetype i = 0; i < pieces.size(); ++i) {
                const QJsonArray c = pieces[i].toArray();
                std::array<double, 4> abcd{};
                bool ok = c.size() == 4;
                for (int k = 0; ok && k < 4; ++k)
                    ok = number(c[k], abcd[std::size_t(k)]);
                if (!ok)
                    return fail(
                        badField(MotionVerifyText::tr("pieces.cylinders, cylinder %1, piece %2")
                                     .arg(j + 1)
                                     .arg(i + 1),
                                 MotionVerifyText::tr("must be 4 numbers [a, b, c, d]")));
                m_pieces[std::size_t(j)].push_back(abcd);
            }
        }

        // Samples: structure, then the checksum before anything is read from them.
        const QJsonObject samples = root.value(QLatin1String("samples")).toObject();
        if (!number(samples.value(QLatin1String("rate_hz")), m_rate) || m_rate < 10.0 ||
            m_rate > 1000.0)
            return fail(badField(QStringLiteral("samples.rate_hz"),
                                 MotionVerifyText::tr("must be a number from 10 to 1000")));
        m_check.rateHz = m_rate;
        const QJsonArray data = samples.value(QLatin1String("data")).toArray();
        double declaredCount = 0.0;
        if (!number(samples.value(QLatin1String("count")), declaredCount) ||
            declaredCount != double(data.size()))
            return fail(badField(QStringLiteral("samples.data"),
                                 MotionVerifyText::tr("%1 samples, but samples.count says %2")
                                     .arg(data.size())
                                     .arg(samples.value(QLatin1String("count")).toDouble(NAN))),
                        MotionViolation{NAN,
                                        0,
                                        QStringLiteral("sample count"),
                                        double(data.size()),
                                        declaredCount,
                                        {}});
        QCryptographicHash hash(QCryptographicHash::Sha256);
        m_samples.clear();
        m_samples.reserve(std::size_t(data.size()));
        for (qsizetype k = 0; k < data.size(); ++k) {
            const QJsonArray row = data[k].toArray();
            if (row.size() != 1 + 3 * kCylinders)
                return fail(badField(
                    MotionVerifyText::tr("samples.data, sample %1").arg(k + 1),
                    MotionVerifyText::tr("must be 19 numbers (t, 6 lengths, 6 velocities, 6 "
                                         "accelerations)")));
            std::array<double, 1 + 3 * kCylinders> v{};
            QByteArray line;
            for (int c = 0; c < row.size(); ++c) {
                if (!number(row[c], v[std::size_t(c)]))
                    return fail(badField(
                        MotionVerifyText::tr("samples.data, sample %1").arg(k + 1),
                        MotionVerifyText::tr("value %1 is not a finite number").arg(c + 1)));
                if (c > 0)
                    line += ',';
                line += canonical(v[std::size_t(c)]);
            }
            hash.addData(line + '\n');
            Sample s;
            s.time = v[0];
            for (int j = 0; j < kCylinders; ++j) {
                s.length[j] = v[std::size_t(1 + j)];
                s.velocity[j] = v[std::size_t(1 + kCylinders + j)];
                s.acceleration[j] = v[std::size_t(1 + 2 * kCylinders + j)];
            }
            m_samples.push_back(s);
        }
        m_check.samples = data.size();
        m_check.samplesSha256 = QString::fromLatin1(hash.result().toHex());
        if (auto r = checkChecksum(QStringLiteral("samples.sha256"),
                                   samples.value(QLatin1String("sha256")).toString()))
            return *r;

        if (auto r = checkPieces(via, realKnots, startV, endV, startA, endA))
            return *r;
        if (auto r = checkSampleTimes())
            return *r;
        if (auto r = checkSampleValues(true))
            return *r;
        if (auto r = checkSamplesAgainstPieces())
            return *r;
        if (auto r = checkFiniteDifferences())
            return *r;
        // The samples' own start and end values, as declared.
        const Sample &first = m_samples.front(), &last = m_samples.back();
        for (int j = 0; j < kCylinders; ++j) {
            const std::array<std::tuple<const char *, double, double, const Sample *, double>, 4>
                ends{
                    {{"start velocity", first.velocity[j], startV[j], &first, m_limits.velocity[j]},
                     {"end velocity", last.velocity[j], endV[j], &last, m_limits.velocity[j]},
                     {"start acceleration", first.acceleration[j], startA[j], &first,
                      m_limits.acceleration[j]},
                     {"end acceleration", last.acceleration[j], endA[j], &last,
                      m_limits.acceleration[j]}}};
            for (const auto &[name, value, declared, sample, scale] : ends) {
                if (std::abs(value - declared) > kSampleRounding + kIdentityRelTol * scale)
                    return violated(
                        QStringLiteral("samples"), sample->time, j + 1, QLatin1String(name),
                        MotionVerifyText::tr("differs from the declared"), value, declared,
                        QLatin1String(std::string_view(name).find("velocity") !=
                                              std::string_view::npos
                                          ? "mm/s"
                                          : "mm/s^2"));
            }
        }

        const QJsonValue scene = root.value(QLatin1String("scene"));
        if (!scene.isNull() && !scene.isUndefined()) {
            if (auto r = checkScene(scene.toObject(), realKnots))
                return *r;
        }
        m_check.ok = true;
        return m_check;
    }

    std::optional<MotionCheck> checkPieces(const std::vector<Values> &via,
                                           const std::vector<int> &realKnots, const Values &startV,
                                           const Values &endV, const Values &startA,
                                           const Values &endA)
    {
        const std::size_t n = m_knots.size() - 1;
        const double posTol = kIdentityRelTol * std::max(1.0, m_limits.strokeMax);
        for (int j = 0; j < kCylinders; ++j) {
            const auto &pieces = m_pieces[std::size_t(j)];
            const double vc = m_limits.velocity[j], ac = m_limits.acceleration[j];
            const double vTol = kIdentityRelTol * vc, aTol = kIdentityRelTol * ac;
            for (std::size_t i = 0; i < n; ++i) {
                const auto [a, b, c, d] = pieces[i];
                const double h = m_knots[i + 1] - m_knots[i];
                const double t0 = m_knots[i];
                auto p = [&](double s) { return ((a * s + b) * s + c) * s + d; };
                auto v = [&](double s) { return (3.0 * a * s + 2.0 * b) * s + c; };
                auto acc = [&](double s) { return 6.0 * a * s + 2.0 * b; };
                // Stroke: the cubic's extremes are at the ends or where v = 0.
                std::vector<double> points{0.0, h};
                const double qa = 3.0 * a, qb = 2.0 * b, qc = c;
                if (std::abs(qa) > 0.0) {
                    const double disc = qb * qb - 4.0 * qa * qc;
                    if (disc >= 0.0) {
                        const double sq = std::sqrt(disc);
                        points.push_back((-qb + sq) / (2.0 * qa));
                        points.push_back((-qb - sq) / (2.0 * qa));
                    }
                } else if (std::abs(qb) > 0.0) {
                    points.push_back(-qc / qb);
                }
                for (double s : points) {
                    if (!(s >= 0.0 && s <= h))
                        continue;
                    const double x = p(s);
                    if (x < m_limits.strokeMin - posTol)
                        return violated(MotionVerifyText::tr("pieces"), t0 + s, j + 1,
                                        QStringLiteral("length"),
                                        MotionVerifyText::tr("is below the stroke minimum"), x,
                                        m_limits.strokeMin, QStringLiteral("mm"));
                    if (x > m_limits.strokeMax + posTol)
                        return violated(MotionVerifyText::tr("pieces"), t0 + s, j + 1,
                                        QStringLiteral("length"),
                                        MotionVerifyText::tr("is above the stroke maximum"), x,
                                        m_limits.strokeMax, QStringLiteral("mm"));
                }
                // Velocity is quadratic: ends and vertex (eq. (17)-(18)).
                std::vector<double> vPoints{0.0, h};
                if (a != 0.0)
                    vPoints.push_back(-b / (3.0 * a));
                for (double s : vPoints) {
                    if (!(s >= 0.0 && s <= h))
                        continue;
                    if (std::abs(v(s)) > vc * (1.0 + kMotionLimitRelTol))
                        return violated(MotionVerifyText::tr("pieces"), t0 + s, j + 1,
                                        QStringLiteral("velocity"),
                                        MotionVerifyText::tr("exceeds the limit"), v(s), vc,
                                        QStringLiteral("mm/s"));
                }
                // Acceleration is linear: its ends (eq. (19)).
                for (double s : {0.0, h}) {
                    if (std::abs(acc(s)) > ac * (1.0 + kMotionLimitRelTol))
                        return violated(MotionVerifyText::tr("pieces"), t0 + s, j + 1,
                                        QStringLiteral("acceleration"),
                                        MotionVerifyText::tr("exceeds the limit"), acc(s), ac,
                                        QStringLiteral("mm/s^2"));
                }
                // C2 continuity with the next piece.
                if (i + 1 < n) {
                    const auto [a2, b2, c2, d2] = pieces[i + 1];
                    (void)a2;
                    if (std::abs(p(h) - d2) > posTol)
                        return violated(
                            MotionVerifyText::tr("pieces"), m_knots[i + 1], j + 1,
                            QStringLiteral("length continuity"),
                            MotionVerifyText::tr("jumps: piece end vs next piece start"), p(h), d2,
                            QStringLiteral("mm"));
                    if (std::abs(v(h) - c2) > vTol)
                        return violated(
                            MotionVerifyText::tr("pieces"), m_knots[i + 1], j + 1,
                            QStringLiteral("velocity continuity"),
                            MotionVerifyText::tr("jumps: piece end vs next piece start"), v(h), c2,
                            QStringLiteral("mm/s"));
                    if (std::abs(acc(h) - 2.0 * b2) > aTol)
                        return violated(
                            MotionVerifyText::tr("pieces"), m_knots[i + 1], j + 1,
                            QStringLiteral("acceleration continuity"),
                            MotionVerifyText::tr("jumps: piece end vs next piece start"), acc(h),
                            2.0 * b2, QStringLiteral("mm/s^2"));
                }
            }
            // Interpolation of the via points.
            for (std::size_t r = 0; r < realKnots.size(); ++r) {
                const std::size_t k = std::size_t(realKnots[r]);
                const double x = k < n ? pieces[k][3] : [&] {
                    const auto [a, b, c, d] = pieces[n - 1];
                    const double h = m_knots[n] - m_knots[n - 1];
                    return ((a * h + b) * h + c) * h + d;
                }();
                if (std::abs(x - via[r][j]) > posTol)
                    return violated(MotionVerifyText::tr("pieces, via point %1").arg(r + 1),
                                    m_knots[k], j + 1, QStringLiteral("length"),
                                    MotionVerifyText::tr("misses the via point"), x, via[r][j],
                                    QStringLiteral("mm"));
            }
            // Boundary values (eq. (10)).
            const auto [a0, b0, c0, d0] = pieces.front();
            (void)a0;
            (void)d0;
            const auto [an, bn, cn, dn] = pieces.back();
            (void)dn;
            const double hn = m_knots[n] - m_knots[n - 1];
            const std::array<std::tuple<const char *, double, double, double, double, const char *>,
                             4>
                ends{{{"start velocity", 0.0, c0, startV[j], vTol, "mm/s"},
                      {"start acceleration", 0.0, 2.0 * b0, startA[j], aTol, "mm/s^2"},
                      {"end velocity", m_total, (3.0 * an * hn + 2.0 * bn) * hn + cn, endV[j], vTol,
                       "mm/s"},
                      {"end acceleration", m_total, 6.0 * an * hn + 2.0 * bn, endA[j], aTol,
                       "mm/s^2"}}};
            for (const auto &[name, t, value, declared, tol, unit] : ends) {
                if (std::abs(value - declared) > tol)
                    return violated(MotionVerifyText::tr("pieces"), t, j + 1, QLatin1String(name),
                                    MotionVerifyText::tr("differs from the declared"), value,
                                    declared, QLatin1String(unit));
            }
        }
        return std::nullopt;
    }

    //! Nominal time of sample k: k / rate, the last one the total time.
    double nominalTime(std::size_t k) const
    {
        return k + 1 == m_samples.size() ? m_total : double(k) / m_rate;
    }

    //! The samples' SHA-256 (already in m_check) against the one the file declares in `field`.
    std::optional<MotionCheck> checkChecksum(const QString &field, const QString &declared)
    {
        if (declared == m_check.samplesSha256)
            return std::nullopt;
        return fail(
            badField(
                field,
                MotionVerifyText::tr("the samples do not match their checksum (the file says %1, "
                                     "the samples give %2): the file is damaged or was edited")
                    .arg(declared.isEmpty() ? MotionVerifyText::tr("nothing") : declared,
                         m_check.samplesSha256)),
            MotionViolation{NAN, 0, QStringLiteral("checksum"), NAN, NAN, {}});
    }

    std::optional<MotionCheck> checkSampleTimes()
    {
        const double period = 1.0 / m_rate;
        // The rule of docs/motion-format.md: K = max(1, ceil(T rate - 1/2)) samples on the grid,
        // then T. Recomputed here; a sample more or less is named.
        const auto grid = static_cast<qint64>(std::max(1.0, std::ceil(m_total * m_rate - 0.5)));
        const qint64 expected = grid + 1;
        if (qint64(m_samples.size()) != expected)
            return violated(QStringLiteral("samples"), NAN, 0, QStringLiteral("sample count"),
                            MotionVerifyText::tr("differs from what %1 Hz over %2 s needs")
                                .arg(num(m_rate), num(m_total)),
                            double(m_samples.size()), double(expected), QString());
        const double timeTol = kSampleRounding + 1e-12 * m_total;
        for (std::size_t k = 0; k < m_samples.size(); ++k) {
            const double t = m_samples[k].time, nominal = nominalTime(k);
            if (std::abs(t - nominal) > timeTol)
                return violated(
                    MotionVerifyText::tr("samples, sample %1").arg(k + 1), t, 0,
                    QStringLiteral("time"),
                    k == 0 ? MotionVerifyText::tr("must start at")
                    : k + 1 == m_samples.size()
                        ? MotionVerifyText::tr("must end at the total time")
                        : MotionVerifyText::tr("does not rise at %1 Hz: expected").arg(num(m_rate)),
                    t, nominal, QStringLiteral("s"));
        }
        if (m_samples.size() > 2) {
            const double lastStep = m_total - nominalTime(m_samples.size() - 2);
            if (lastStep < 0.5 * period - 1e-9 || lastStep > 1.5 * period + 1e-9)
                return violated(QStringLiteral("samples"), m_total, 0, QStringLiteral("time"),
                                MotionVerifyText::tr("last step is not within 0.5-1.5 periods"),
                                lastStep, period, QStringLiteral("s"));
        }
        return std::nullopt;
    }

    //! Every length within the stroke; with `derivatives`, the stored velocities and
    //! accelerations within the limits (tolerance: the 6-decimal rounding).
    std::optional<MotionCheck> checkSampleValues(bool derivatives)
    {
        const double tol = kSampleRounding + kMotionLimitRelTol * m_limits.strokeMax;
        for (const Sample &s : m_samples) {
            for (int j = 0; j < kCylinders; ++j) {
                const double x = s.length[j];
                if (x < m_limits.strokeMin - tol)
                    return violated(QStringLiteral("samples"), s.time, j + 1,
                                    QStringLiteral("length"),
                                    MotionVerifyText::tr("is below the stroke minimum"), x,
                                    m_limits.strokeMin, QStringLiteral("mm"));
                if (x > m_limits.strokeMax + tol)
                    return violated(QStringLiteral("samples"), s.time, j + 1,
                                    QStringLiteral("length"),
                                    MotionVerifyText::tr("is above the stroke maximum"), x,
                                    m_limits.strokeMax, QStringLiteral("mm"));
                if (!derivatives)
                    continue;
                const double vc = m_limits.velocity[j], ac = m_limits.acceleration[j];
                if (std::abs(s.velocity[j]) > vc * (1.0 + kMotionLimitRelTol) + kSampleRounding)
                    return violated(QStringLiteral("samples"), s.time, j + 1,
                                    QStringLiteral("velocity"),
                                    MotionVerifyText::tr("exceeds the limit"), s.velocity[j], vc,
                                    QStringLiteral("mm/s"));
                if (std::abs(s.acceleration[j]) > ac * (1.0 + kMotionLimitRelTol) + kSampleRounding)
                    return violated(QStringLiteral("samples"), s.time, j + 1,
                                    QStringLiteral("acceleration"),
                                    MotionVerifyText::tr("exceeds the limit"), s.acceleration[j],
                                    ac, QStringLiteral("mm/s^2"));
            }
        }
        return std::nullopt;
    }

    //! The samples are the pieces evaluated at the nominal times, to the 6-decimal rounding
    //! (plus 1e-9 relative for the evaluation itself).
    std::optional<MotionCheck> checkSamplesAgainstPieces()
    {
        const std::size_t n = m_knots.size() - 1;
        for (std::size_t k = 0; k < m_samples.size(); ++k) {
            const double t = nominalTime(k);
            const auto it = std::upper_bound(m_knots.begin(), m_knots.end(), t);
            std::size_t i = it == m_knots.begin() ? 0 : std::size_t(it - m_knots.begin()) - 1;
            i = std::min(i, n - 1);
            const double s = t - m_knots[i];
            for (int j = 0; j < kCylinders; ++j) {
                const auto [a, b, c, d] = m_pieces[std::size_t(j)][i];
                const double expected[3] = {((a * s + b) * s + c) * s + d,
                                            (3.0 * a * s + 2.0 * b) * s + c, 6.0 * a * s + 2.0 * b};
                const double found[3] = {m_samples[k].length[j], m_samples[k].velocity[j],
                                         m_samples[k].acceleration[j]};
                const char *names[3] = {"length", "velocity", "acceleration"};
                const char *units[3] = {"mm", "mm/s", "mm/s^2"};
                for (int q = 0; q < 3; ++q) {
                    const double tol = kSampleRounding * (1.0 + 1e-6) +
                                       1e-9 * std::max(1.0, std::abs(expected[q]));
                    if (std::abs(found[q] - expected[q]) > tol)
                        return violated(MotionVerifyText::tr("samples, sample %1").arg(k + 1), t,
                                        j + 1, QLatin1String(names[q]),
                                        MotionVerifyText::tr("differs from its piece, which gives"),
                                        found[q], expected[q], QLatin1String(units[q]));
                }
            }
        }
        return std::nullopt;
    }

    //! Velocity and acceleration recomputed from the lengths alone (docs/motion-format.md):
    //! (L[k+1]-L[k]) / h is the mean velocity over the step and the second divided difference
    //! a weighted mean of the acceleration (a B-spline kernel of unit integral), so both are
    //! bounded by the limits exactly; the tolerance is only the lengths' rounding d = 0.5e-6 mm:
    //! 2d/h for the velocity and 2 (2d/h1 + 2d/h2) / (h1 + h2) for the acceleration.
    std::optional<MotionCheck> checkFiniteDifferences()
    {
        const double d = kSampleRounding;
        for (std::size_t k = 0; k + 1 < m_samples.size(); ++k) {
            const double t0 = nominalTime(k), t1 = nominalTime(k + 1);
            const double h1 = t1 - t0;
            const double vTol = 2.0 * d / h1;
            m_check.velocityTolerance = std::max(m_check.velocityTolerance, vTol);
            for (int j = 0; j < kCylinders; ++j) {
                const double v = (m_samples[k + 1].length[j] - m_samples[k].length[j]) / h1;
                const double vc = m_limits.velocity[j];
                if (std::abs(v) > vc * (1.0 + kMotionLimitRelTol) + vTol)
                    return violated(MotionVerifyText::tr("samples %1-%2").arg(k + 1).arg(k + 2), t0,
                                    j + 1, QStringLiteral("velocity"),
                                    MotionVerifyText::tr(
                                        "(finite difference of the lengths) exceeds the limit"),
                                    v, vc, QStringLiteral("mm/s"));
            }
            if (k + 2 >= m_samples.size())
                continue;
            const double t2 = nominalTime(k + 2);
            const double h2 = t2 - t1;
            const double aTol = 2.0 * (2.0 * d / h1 + 2.0 * d / h2) / (h1 + h2);
            m_check.accelerationTolerance = std::max(m_check.accelerationTolerance, aTol);
            for (int j = 0; j < kCylinders; ++j) {
                const double x0 = m_samples[k].length[j], x1 = m_samples[k + 1].length[j],
                             x2 = m_samples[k + 2].length[j];
                const double a = 2.0 * ((x2 - x1) / h2 - (x1 - x0) / h1) / (h1 + h2);
                const double ac = m_limits.acceleration[j];
                if (std::abs(a) > ac * (1.0 + kMotionLimitRelTol) + aTol)
                    return violated(MotionVerifyText::tr("samples %1-%2").arg(k + 1).arg(k + 3), t1,
                                    j + 1, QStringLiteral("acceleration"),
                                    MotionVerifyText::tr(
                                        "(finite difference of the lengths) exceeds the limit"),
                                    a, ac, QStringLiteral("mm/s^2"));
            }
        }
        return std::nullopt;
    }

    //! The scene exists relative to the motion file, has the recorded hash and the nodes.
    std::optional<MotionCheck> checkSceneFile(const QString &file, const QString &sha256,
                                              const QString &platformNode,
                                              const QStringList &cueNodes, SceneInfo *out = nullptr)
    {
        const QString path = QDir::cleanPath(QFileInfo(m_path).absoluteDir().filePath(file));
        m_check.scenePath = path;
        auto sceneFail = [&](const QString &field, const QString &what) {
            return fail(badField(field, what),
                        MotionViolation{NAN, 0, QStringLiteral("scene"), NAN, NAN, {}});
        };
        if (!QFileInfo(path).isFile())
            return sceneFail(
                QStringLiteral("scene.file"),
                MotionVerifyText::tr("the scene file \"%1\" does not exist (looked for %2)")
                    .arg(file, path));
        QString error;
        const auto scene = loadSceneInfo(path, &error);
        if (!scene)
            return sceneFail(QStringLiteral("scene.file"), error);
        if (scene->sha256 != sha256)
            return sceneFail(QStringLiteral("scene.sha256"),
                             MotionVerifyText::tr(
                                 "the scene file \"%1\" has changed (SHA-256 now %2, the motion "
                                 "file says %3)")
                                 .arg(file, scene->sha256, sha256));
        if (!scene->nodeNames.contains(platformNode))
            return sceneFail(
                QStringLiteral("scene.platform_node"),
                MotionVerifyText::tr("the scene has no node named \"%1\"").arg(platformNode));
        for (const QString &node : cueNodes)
            if (!node.isEmpty() && !scene->nodeNames.contains(node))
                return sceneFail(
                    QStringLiteral("scene.cues"),
                    MotionVerifyText::tr("the scene has no node named \"%1\"").arg(node));
        if (out)
            *out = *scene;
        return std::nullopt;
    }

    std::optional<MotionCheck> checkScene(const QJsonObject &scene,
                                          const std::vector<int> &realKnots)
    {
        const QString file = scene.value(QLatin1String("file")).toString();
        const QString sha = scene.value(QLatin1String("sha256")).toString();
        const QString node = scene.value(QLatin1String("platform_node")).toString();
        if (file.isEmpty() || sha.isEmpty() || node.isEmpty())
            return fail(
                badField(QStringLiteral("scene"),
                         MotionVerifyText::tr("file, sha256 and platform_node are required")));
        QStringList cueNodes;
        const QJsonArray cues = scene.value(QLatin1String("cues")).toArray();
        for (qsizetype i = 0; i < cues.size(); ++i) {
            const QJsonObject cue = cues[i].toObject();
            const int via = cue.value(QLatin1String("via_point")).toInt(0);
            double t = 0.0;
            if (via < 1 || std::size_t(via) > realKnots.size() ||
                !number(cue.value(QLatin1String("time_s")), t))
                return fail(
                    badField(MotionVerifyText::tr("scene.cues, cue %1").arg(i + 1),
                             MotionVerifyText::tr("needs a via_point from 1 to %1 and a time_s")
                                 .arg(realKnots.size())));
            const double knotTime = m_knots[std::size_t(realKnots[std::size_t(via - 1)])];
            if (std::abs(t - knotTime) > 1e-9 * std::max(1.0, m_total))
                return violated(MotionVerifyText::tr("scene.cues, cue %1").arg(i + 1), t, 0,
                                QStringLiteral("time"),
                                MotionVerifyText::tr("is not the time of via point %1:").arg(via),
                                t, knotTime, QStringLiteral("s"));
            cueNodes << cue.value(QLatin1String("node")).toString();
        }
        return checkSceneFile(file, sha, node, cueNodes);
    }

    // ---- the CSV ------------------------------------------------------------------------

    MotionCheck verifyCsv(const QByteArray &bytes)
    {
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
        if (auto r = checkSampleTimes())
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

    // ---- an exported glTF ---------------------------------------------------------------

    //! What can be checked without the platform: Assimp reads it; one channel animates a node
    //! that exists; translation, rotation and scale keys agree in number and time; times start
    //! at 0 and rise at a fixed rate to the duration; rotations are unit quaternions.
    MotionCheck verifyGltf()
    {
        m_check.kind = QStringLiteral("gltf");
        try {
            Assimp::Importer importer;
            const aiScene *scene = importer.ReadFile(QFile::encodeName(m_path).toStdString(), 0);
            if (!scene || !scene->mRootNode)
                return fail(MotionVerifyText::tr("cannot read the glTF: %1")
                                .arg(QString::fromUtf8(importer.GetErrorString())));
            if (scene->mNumAnimations < 1 || scene->mAnimations[0]->mNumChannels < 1)
                return fail(MotionVerifyText::tr("the glTF has no animation"));
            const aiAnimation *animation = scene->mAnimations[0];
            const aiNodeAnim *channel = animation->mChannels[0];
            if (!scene->mRootNode->FindNode(channel->mNodeName))
                return fail(MotionVerifyText::tr(
                                "the animation moves a node the scene does not have: \"%1\"")
                                .arg(QString::fromUtf8(channel->mNodeName.C_Str())));
            const unsigned count = channel->mNumPositionKeys;
            if (count < 2 || channel->mNumRotationKeys != count ||
                (channel->mNumScalingKeys != 0 && channel->mNumScalingKeys != count))
                return fail(MotionVerifyText::tr(
                                "the animation's translation, rotation and scale keys differ in "
                                "number (%1, %2, %3)")
                                .arg(channel->mNumPositionKeys)
                                .arg(channel->mNumRotationKeys)
                                .arg(channel->mNumScalingKeys));
            const double ticks =
                animation->mTicksPerSecond > 0.0 ? animation->mTicksPerSecond : 1.0;
            // Key times are 32-bit floats in glTF: 1e-6 relative plus 1 microsecond.
            const double period =
                (channel->mPositionKeys[1].mTime - channel->mPositionKeys[0].mTime) / ticks;
            m_total = channel->mPositionKeys[count - 1].mTime / ticks;
            m_rate = period > 0.0 ? 1.0 / period : 0.0;
            m_check.samples = count;
            m_check.rateHz = m_rate;
            m_check.totalTime = m_total;
            const double tol = 1e-6 + 1e-6 * m_total;
            for (unsigned k = 0; k < count; ++k) {
                const double t = channel->mPositionKeys[k].mTime / ticks;
                const double r = channel->mRotationKeys[k].mTime / ticks;
                const double expected = k + 1 == count ? m_total : k * period;
                if (std::abs(t - expected) > tol || std::abs(r - t) > tol)
                    return violated(MotionVerifyText::tr("animation, key %1").arg(k + 1), t, 0,
                                    QStringLiteral("time"),
                                    MotionVerifyText::tr("does not rise at a fixed rate:"), t,
                                    expected, QStringLiteral("s"));
                const aiQuaternion &q = channel->mRotationKeys[k].mValue;
                const double norm = std::sqrt(double(q.w) * q.w + double(q.x) * q.x +
                                              double(q.y) * q.y + double(q.z) * q.z);
                const aiVector3D &p = channel->mPositionKeys[k].mValue;
                if (std::abs(norm - 1.0) > 1e-4 || !std::isfinite(p.x) || !std::isfinite(p.y) ||
                    !std::isfinite(p.z))
                    return violated(MotionVerifyText::tr("animation, key %1").arg(k + 1), t, 0,
                                    QStringLiteral("rotation"),
                                    MotionVerifyText::tr("is not a unit quaternion:"), norm, 1.0,
                                    QString());
            }
            if (count > 2) {
                const double lastStep = m_total - channel->mPositionKeys[count - 2].mTime / ticks;
                if (lastStep < 0.5 * period - tol || lastStep > 1.5 * period + tol)
                    return violated(QStringLiteral("animation"), m_total, 0, QStringLiteral("time"),
                                    MotionVerifyText::tr("last step is not within 0.5-1.5 periods"),
                                    lastStep, period, QStringLiteral("s"));
            }
            const double duration = animation->mDuration / ticks;
            if (std::abs(duration - m_total) > tol)
                return violated(QStringLiteral("animation"), m_total, 0, QStringLiteral("duration"),
                                MotionVerifyText::tr("differs from the last key:"), duration,
                                m_total, QStringLiteral("s"));
        } catch (const std::exception &e) {
            return fail(
                MotionVerifyText::tr("cannot read the glTF: %1").arg(QString::fromUtf8(e.what())));
        } catch (...) {
            return fail(MotionVerifyText::tr("cannot read the glTF"));
        }
        m_check.ok = true;
        return m_check;
    }

    QString m_path;
    MotionCheck m_check;
    Limits m_limits;
    double m_total = 0.0;
    double m_rate = 0.0;
    std::vector<double> m_knots;
    std::vector<std::vector<std::array<double, 4>>> m_pieces;
    std::vector<Sample> m_samples;
};

} // namespace

MotionCheck verifyMotionFile(const QString &path)
{
    try {
        return Verifier(path).run();
    } catch (const std::exception &e) {
        MotionCheck check;
        check.message = QCoreApplication::translate("bs::MotionVerify", "%1: %2")
                            .arg(path, QString::fromUtf8(e.what()));
        return check;
    }
}

} // namespace bs
