// Verification of the JSON motion file: parsed here, independently of motion_file.cpp; the
// checksum recomputed with the verifier's own formatting, the cubic pieces checked in closed
// form, the samples against the pieces, then the shared sample checks.
#include "motion_verify_samples.h"

#include "json_keys.h"
#include "model/messages.h"
#include "motion_verify_json_reader.h"
#include "sha256.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>
#include <tuple>

namespace bs::verify {

namespace {

//! A hold is still (issue 9): its length within 1e-6 mm of the via point (the samples' 6-decimal
//! rounding is half of that), its velocity and acceleration within 1e-9 of zero.
constexpr double kHoldLengthTol = 1e-6; // [mm]
constexpr double kHoldRateTol = 1e-9;   // [mm/s], [mm/s^2]

using detail::Sha256;

class JsonVerifier : public SampleVerifier
{
public:
    using SampleVerifier::SampleVerifier;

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

    MotionCheck run(const QJsonObject &root, const JsonSamplesLocation &where, QIODevice &file)
    {
        m_check.kind = QStringLiteral("motion");
        m_where = &where;
        m_file = &file;
        MotionCheck check = verifyMotion(root);
        // A file refused before its samples were read: their JSON is still checked first, as
        // for a file read whole.
        if (!m_rowsRead)
            if (auto invalid = readRows(false))
                return *invalid;
        return check;
    }

private:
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
        // A declared margin: the motion must keep within that share of the limits.
        if (platform.contains(QLatin1String("limit_use_percent"))) {
            double percent = 0.0;
            if (!number(platform.value(QLatin1String("limit_use_percent")), percent))
                percent = NAN;
            if (auto r = applyLimitUse(QStringLiteral("platform.limit_use_percent"), percent))
                return *r;
        }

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
        if (auto r = checkDeclaredBounds({QStringLiteral("platform.stroke_mm"),
                                          QStringLiteral("platform.velocity_limit_mm_s"),
                                          QStringLiteral("platform.acceleration_limit_mm_s2"),
                                          QStringLiteral("total_time_s")}))
            return *r;

        // Knots and pieces.
        const QJsonArray knotArray = root.value(QLatin1String("knots")).toArray();
        std::vector<double> knots;
        // Real knots name their via point; a held via point names it twice, on consecutive
        // knots (arrival and departure) joined by a hold piece. Every move between holds has two
        // virtual knots (eq. (9)).
        std::vector<int> realKnots; // knot index of the arrival at via point 1, 2, ...
        m_viaOfKnot.clear();
        m_holdPieces.clear();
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
            if (knot.value(QLatin1String("virtual")).toBool()) {
                m_viaOfKnot.push_back(-1);
                continue;
            }
            const int next = int(realKnots.size()) + 1;
            const QJsonValue named = knot.value(QLatin1String("via_point"));
            // Files without via_point on a real knot (none of this build's) count them in order.
            const int via = named.isDouble() ? named.toInt(0) : next;
            const bool departure =
                !m_viaOfKnot.empty() && m_viaOfKnot.back() == via - 1 && via == next - 1;
            if (via != next && !departure)
                return fail(badField(MotionVerifyText::tr("knots, knot %1").arg(k + 1),
                                     MotionVerifyText::tr("via_point must be %1 (or %2 after a "
                                                          "hold), got %3")
                                         .arg(next)
                                         .arg(next - 1)
                                         .arg(num(named.toDouble(NAN)))));
            if (departure)
                m_holdPieces.push_back(std::size_t(k - 1));
            else
                realKnots.push_back(int(k));
            m_viaOfKnot.push_back(via - 1);
        }
        const std::size_t pieceCount = knots.empty() ? 0 : knots.size() - 1;
        // The holds cut the motion into moves (a hold on the first or the last via point is
        // before the first or after the last move). Every planned part of a move has its two
        // virtual knots (eq. (9)): a move of a script is one part, a session's move is its
        // segments and the transitions between them, so each move has a positive, even number.
        bool pairs = pieceCount >= 3;
        std::size_t moves = 0, virtuals = 0, movePieces = 0;
        auto endMove = [&] {
            if (movePieces > 0) {
                ++moves;
                pairs = pairs && virtuals >= 2 && virtuals % 2 == 0;
            }
            virtuals = movePieces = 0;
        };
        for (std::size_t piece = 0; piece < pieceCount; ++piece) {
            if (std::find(m_holdPieces.begin(), m_holdPieces.end(), piece) != m_holdPieces.end()) {
                endMove();
                continue;
            }
            ++movePieces;
            if (m_viaOfKnot[piece + 1] < 0)
                ++virtuals;
        }
        endMove();
        if (!pairs || moves == 0)
            return fail(
                badField(QStringLiteral("knots"),
                         MotionVerifyText::tr("need the real knots and two virtual knots per "
                                              "move")));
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
        // The rows read are those a JSON reader sees: in the skeleton, samples.data is the empty
        // array left where they were taken out. A later "data" in samples, or a later
        // "samples", of any type (Qt's parser keeps the last of equal keys, another reader the
        // first) leaves something else there, and is refused as a second array is.
        const QJsonValue data = samples.value(QLatin1String("data"));
        if (m_where->duplicate ||
            (m_where->dataStart >= 0 && (!data.isArray() || !data.toArray().isEmpty())))
            return fail(badField(QStringLiteral("samples.data"),
                                 MotionVerifyText::tr("is given more than once")));
        const qint64 rows = m_where->dataStart >= 0 ? m_where->elements : 0;
        double declaredCount = 0.0;
        if (!number(samples.value(QLatin1String("count")), declaredCount) ||
            declaredCount != double(rows))
            return fail(
                badField(QStringLiteral("samples.data"),
                         MotionVerifyText::tr("%1 samples, but samples.count says %2")
                             .arg(rows)
                             .arg(samples.value(QLatin1String("count")).toDouble(NAN))),
                MotionViolation{
                    NAN, 0, QStringLiteral("sample count"), double(rows), declaredCount, {}});

        // What the pieces alone show is found now and reported in its place below.
        m_via = via;
        const std::optional<MotionCheck> holdList =
            checkHoldList(root.value(QLatin1String("holds")));
        const std::optional<MotionCheck> piecesProblem =
            checkPieces(via, startV, endV, startA, endA);

        // The samples, one row at a time: the structure, the checksum (recomputed with the
        // verifier's own formatting), and every check of a sample, each keeping its first
        // violation.
        beginSamples(std::size_t(rows), {kSampleRounding + 1e-12 * m_total, true, true, true});
        if (auto invalid = readRows(true))
            return *invalid;
        m_check.samples = rows;
        if (m_rowProblem)
            return *m_rowProblem;
        if (auto r = checkChecksum(QStringLiteral("samples.sha256"),
                                   samples.value(QLatin1String("sha256")).toString()))
            return *r;
        // In the order of docs/motion-format.md, "Verification".
        if (holdList)
            return reported(*holdList);
        for (std::size_t h = 0; h < m_holds.size(); ++h) {
            if (m_holds[h].piecesProblem)
                return reported(*m_holds[h].piecesProblem);
            if (m_holds[h].samplesProblem)
                return reported(*m_holds[h].samplesProblem);
        }
        for (const std::optional<MotionCheck> *problem :
             std::initializer_list<const std::optional<MotionCheck> *>{
                 &piecesProblem, &timeViolation(), &valueViolation(), &m_pieceSampleProblem,
                 &finiteDifferenceViolation()})
            if (*problem)
                return reported(**problem);
        if (rows > 0)
            if (auto r = checkEnds(startV, endV, startA, endA))
                return *r;

        const QJsonValue scene = root.value(QLatin1String("scene"));
        if (!scene.isNull() && !scene.isUndefined()) {
            if (auto r = checkScene(scene.toObject(), realKnots))
                return *r;
        }
        m_check.ok = true;
        return m_check;
    }

    //! The declared holds are the hold pieces of the knots, and each is still over its whole
    //! span: in its pieces (closed form, here) and in every sample within it (checkSample), the
    //! length within kHoldLengthTol of the via point and the velocity and acceleration within
    //! kHoldRateTol of 0. Fills m_holds; the list's own problem is returned.
    std::optional<MotionCheck> checkHoldList(const QJsonValue &declared)
    {
        const QJsonArray holds = declared.toArray();
        m_holds.clear();
        for (std::size_t piece : m_holdPieces)
            m_holds.push_back({m_knots[piece], m_knots[piece + 1], m_viaOfKnot[piece], {}, {}});
        if (std::size_t(holds.size()) != m_holdPieces.size())
            return fail(badField(QStringLiteral("holds"),
                                 MotionVerifyText::tr("%1 holds listed, the knots hold %2 times")
                                     .arg(holds.size())
                                     .arg(m_holdPieces.size())));
        for (std::size_t h = 0; h < m_holdPieces.size(); ++h)
            m_holds[h].piecesProblem = checkHoldPieces(h, holds[qsizetype(h)].toObject());
        return std::nullopt;
    }

    std::optional<MotionCheck> checkHoldPieces(std::size_t h, const QJsonObject &item)
    {
        const std::size_t piece = m_holdPieces[h];
        const int v = m_viaOfKnot[piece];
        const double start = m_knots[piece], end = m_knots[piece + 1];
        const QString where =
            MotionVerifyText::tr("holds, hold %1 at via point %2").arg(h + 1).arg(v + 1);
        double declaredStart = NAN, declaredEnd = NAN;
        if (item.value(QLatin1String("via_point")).toInt(0) != v + 1 ||
            !number(item.value(QLatin1String("start_s")), declaredStart) ||
            !number(item.value(QLatin1String("end_s")), declaredEnd) ||
            std::abs(declaredStart - start) > 1e-9 * std::max(1.0, m_total) ||
            std::abs(declaredEnd - end) > 1e-9 * std::max(1.0, m_total))
            return fail(badField(where, MotionVerifyText::tr("must be {\"via_point\": %1, "
                                                             "\"start_s\": %2, \"end_s\": "
                                                             "%3}, as the knots give")
                                            .arg(v + 1)
                                            .arg(num(start), num(end))));
        for (int j = 0; j < kCylinders; ++j) {
            const auto [a, b, c, d] = m_pieces[std::size_t(j)][piece];
            const double span = end - start;
            const double hold = m_via[std::size_t(v)][j];
            // Length: ends and the cubic's turning points; rates: ends and the vertex.
            for (double s : {0.0, span / 2.0, span}) {
                const double x = ((a * s + b) * s + c) * s + d;
                const double rate[2] = {(3.0 * a * s + 2.0 * b) * s + c, 6.0 * a * s + 2.0 * b};
                if (std::abs(x - hold) > kHoldLengthTol)
                    return violated(where, start + s, j + 1, QStringLiteral("length"),
                                    MotionVerifyText::tr("leaves the hold, which stays at"), x,
                                    hold, QStringLiteral("mm"));
                for (int q = 0; q < 2; ++q)
                    if (std::abs(rate[q]) > kHoldRateTol)
                        return violated(
                            where, start + s, j + 1,
                            q == 0 ? QStringLiteral("velocity") : QStringLiteral("acceleration"),
                            MotionVerifyText::tr("breaks the hold, which allows at most"), rate[q],
                            kHoldRateTol,
                            q == 0 ? QStringLiteral("mm/s") : QStringLiteral("mm/s^2"));
            }
            // A cubic that is still at three points and has no slope there is constant only
            // if its coefficients are; check them too.
            if (std::abs(a) > kHoldRateTol || std::abs(b) > kHoldRateTol)
                return violated(where, start, j + 1, QStringLiteral("acceleration"),
                                MotionVerifyText::tr("breaks the hold, which allows at most"),
                                std::abs(a) > std::abs(b) ? 6.0 * a * span : 2.0 * b, kHoldRateTol,
                                QStringLiteral("mm/s^2"));
        }
        return std::nullopt;
    }

    //! Sample k (at its nominal time t) within hold h is still.
    std::optional<MotionCheck> checkHoldSample(std::size_t h, std::size_t k, double t,
                                               const Sample &sample)
    {
        const int v = m_holds[h].viaPoint;
        const QString at = MotionVerifyText::tr("samples, sample %1 in hold %2 at via point %3")
                               .arg(k + 1)
                               .arg(h + 1)
                               .arg(v + 1);
        for (int j = 0; j < kCylinders; ++j) {
            const double hold = m_via[std::size_t(v)][j];
            if (std::abs(sample.length[j] - hold) > kHoldLengthTol)
                return violated(at, t, j + 1, QStringLiteral("length"),
                                MotionVerifyText::tr("leaves the hold, which stays at"),
                                sample.length[j], hold, QStringLiteral("mm"));
            if (std::abs(sample.velocity[j]) > kHoldRateTol)
                return violated(at, t, j + 1, QStringLiteral("velocity"),
                                MotionVerifyText::tr("breaks the hold, which allows at most"),
                                sample.velocity[j], kHoldRateTol, QStringLiteral("mm/s"));
            if (std::abs(sample.acceleration[j]) > kHoldRateTol)
                return violated(at, t, j + 1, QStringLiteral("acceleration"),
                                MotionVerifyText::tr("breaks the hold, which allows at most"),
                                sample.acceleration[j], kHoldRateTol, QStringLiteral("mm/s^2"));
        }
        return std::nullopt;
    }

    //! The samples' own start and end values, as declared.
    std::optional<MotionCheck> checkEnds(const Values &startV, const Values &endV,
                                         const Values &startA, const Values &endA)
    {
        const Sample &first = m_first, &last = m_last;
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
                    return reported(violated(
                        QStringLiteral("samples"), sample->time, j + 1, QLatin1String(name),
                        MotionVerifyText::tr("differs from the declared"), value, declared,
                        QLatin1String(std::string_view(name).find("velocity") !=
                                              std::string_view::npos
                                          ? "mm/s"
                                          : "mm/s^2")));
            }
        }

        return std::nullopt;
    }

    std::optional<MotionCheck> checkPieces(const std::vector<Values> &via, const Values &startV,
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
                // Named copies, not a structured binding: the lambdas below capture them, which
                // C++20 allows only from Clang 16 on.
                const double a = pieces[i][0], b = pieces[i][1], c = pieces[i][2], d = pieces[i][3];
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
                                        motionRuleText(MotionRule::BelowStrokeMinimum), x,
                                        m_limits.strokeMin, QStringLiteral("mm"));
                    if (x > m_limits.strokeMax + posTol)
                        return violated(MotionVerifyText::tr("pieces"), t0 + s, j + 1,
                                        QStringLiteral("length"),
                                        motionRuleText(MotionRule::AboveStrokeMaximum), x,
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
                                        motionRuleText(MotionRule::AboveLimit), v(s), vc,
                                        QStringLiteral("mm/s"));
                }
                // Acceleration is linear: its ends (eq. (19)).
                for (double s : {0.0, h}) {
                    if (std::abs(acc(s)) > ac * (1.0 + kMotionLimitRelTol))
                        return violated(MotionVerifyText::tr("pieces"), t0 + s, j + 1,
                                        QStringLiteral("acceleration"),
                                        motionRuleText(MotionRule::AboveLimit), acc(s), ac,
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
            // Interpolation of the via points, at every real knot (a held one's departure too).
            for (std::size_t k = 0; k < m_viaOfKnot.size(); ++k) {
                const int r = m_viaOfKnot[k];
                if (r < 0)
                    continue;
                const double x = k < n ? pieces[k][3] : [&] {
                    const auto [a, b, c, d] = pieces[n - 1];
                    const double h = m_knots[n] - m_knots[n - 1];
                    return ((a * h + b) * h + c) * h + d;
                }();
                if (std::abs(x - via[std::size_t(r)][j]) > posTol)
                    return violated(MotionVerifyText::tr("pieces, via point %1").arg(r + 1),
                                    m_knots[k], j + 1, QStringLiteral("length"),
                                    motionRuleText(MotionRule::MissesViaPoint), x,
                                    via[std::size_t(r)][j], QStringLiteral("mm"));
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

    //! Sample k is its piece evaluated at the nominal time, to the 6-decimal rounding (plus
    //! 1e-9 relative for the evaluation itself). The piece is found from the previous sample's:
    //! the nominal times rise.
    std::optional<MotionCheck> checkAgainstPiece(std::size_t k, double t, const Sample &sample)
    {
        const std::size_t n = m_knots.size() - 1;
        std::size_t &i = m_pieceCursor;
        while (i + 1 < n && m_knots[i + 1] <= t)
            ++i;
        const double s = t - m_knots[i];
        for (int j = 0; j < kCylinders; ++j) {
            const auto [a, b, c, d] = m_pieces[std::size_t(j)][i];
            const double expected[3] = {((a * s + b) * s + c) * s + d,
                                        (3.0 * a * s + 2.0 * b) * s + c, 6.0 * a * s + 2.0 * b};
            const double found[3] = {sample.length[j], sample.velocity[j], sample.acceleration[j]};
            const char *names[3] = {"length", "velocity", "acceleration"};
            const char *units[3] = {"mm", "mm/s", "mm/s^2"};
            for (int q = 0; q < 3; ++q) {
                const double tol =
                    kSampleRounding * (1.0 + 1e-6) + 1e-9 * std::max(1.0, std::abs(expected[q]));
                if (std::abs(found[q] - expected[q]) > tol)
                    return violated(MotionVerifyText::tr("samples, sample %1").arg(k + 1), t, j + 1,
                                    QLatin1String(names[q]),
                                    MotionVerifyText::tr("differs from its piece, which gives"),
                                    found[q], expected[q], QLatin1String(units[q]));
            }
        }
        return std::nullopt;
    }

    //! Every check of one sample, k in order; none is held but the first and the last.
    void checkSample(std::size_t k, const Sample &sample)
    {
        if (k == 0)
            m_first = sample;
        m_last = sample;
        const double t = nominalTime(k);
        while (m_holdCursor < m_holds.size() && m_holds[m_holdCursor].end < t)
            ++m_holdCursor;
        for (std::size_t h = m_holdCursor; h < m_holds.size() && m_holds[h].start <= t; ++h)
            if (t <= m_holds[h].end && !m_holds[h].samplesProblem)
                m_holds[h].samplesProblem = checkHoldSample(h, k, t, sample);
        addSample(sample);
        if (!m_pieceSampleProblem)
            m_pieceSampleProblem = checkAgainstPiece(k, t, sample);
    }

    //! Reads samples.data row by row (motion_verify_json_reader.h); with `check`, each row's
    //! structure (m_rowProblem), its canonical text into the checksum, and checkSample. The
    //! JSON's own breach, if any, is returned: it comes before everything else.
    std::optional<MotionCheck> readRows(bool check)
    {
        m_rowsRead = true;
        if (m_where->dataStart < 0)
            return std::nullopt;
        const qint64 end = m_where->dataEnd >= 0 ? m_where->dataEnd : m_file->size();
        Sha256 hash;
        std::size_t k = 0;
        QJsonParseError error{};
        const bool read = readJsonRows(
            *m_file, m_where->dataStart, end,
            [&](const JsonRow &row) {
                const std::size_t index = k++;
                if (!check || m_rowProblem)
                    return;
                if (row.size != 1 + 3 * kCylinders) {
                    m_rowProblem = fail(badField(
                        MotionVerifyText::tr("samples.data, sample %1").arg(index + 1),
                        MotionVerifyText::tr("must be 19 numbers (t, 6 lengths, 6 velocities, 6 "
                                             "accelerations)")));
                    return;
                }
                if (row.firstBad >= 0) {
                    m_rowProblem = fail(
                        badField(MotionVerifyText::tr("samples.data, sample %1").arg(index + 1),
                                 MotionVerifyText::tr("value %1 is not a finite number")
                                     .arg(row.firstBad + 1)));
                    return;
                }
                hash.add(QByteArrayView(row.canonical.data(), qsizetype(row.canonical.size())));
                Sample s;
                s.time = row.values[0];
                for (int j = 0; j < kCylinders; ++j) {
                    s.length[j] = row.values[std::size_t(1 + j)];
                    s.velocity[j] = row.values[std::size_t(1 + kCylinders + j)];
                    s.acceleration[j] = row.values[std::size_t(1 + 2 * kCylinders + j)];
                }
                checkSample(index, s);
            },
            &error);
        if (!read)
            return invalidJson(error.offset, error.errorString());
        if (m_where->dataEnd < 0 || qint64(k) != m_where->elements)
            return invalidJson(
                end, QJsonParseError{int(end), QJsonParseError::UnterminatedArray}.errorString());
        if (check) {
            endSamples();
            m_check.samplesSha256 = QString::fromLatin1(hash.hex());
        }
        return std::nullopt;
    }

    //! A problem found before the samples were all read, with what was learnt of them.
    MotionCheck reported(MotionCheck problem) const
    {
        problem.samples = m_check.samples;
        problem.samplesSha256 = m_check.samplesSha256;
        return problem;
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
            const QJsonValue viaValue = cue.value(QLatin1String("via_point"));
            const int via = viaValue.toInt(0);
            double t = 0.0;
            if (!number(cue.value(QLatin1String("time_s")), t) ||
                (!viaValue.isNull() && (via < 1 || std::size_t(via) > realKnots.size())))
                return fail(badField(MotionVerifyText::tr("scene.cues, cue %1").arg(i + 1),
                                     MotionVerifyText::tr("needs a via_point from 1 to %1 (or "
                                                          "null) and a time_s")
                                         .arg(realKnots.size())));
            if (viaValue.isNull()) {
                // A cue tied to a time: it must fire within the motion.
                if (t < 0.0 || t > m_total)
                    return violated(MotionVerifyText::tr("scene.cues, cue %1").arg(i + 1), t, 0,
                                    QStringLiteral("time"),
                                    MotionVerifyText::tr("is outside the motion, which ends at"), t,
                                    m_total, QStringLiteral("s"));
                cueNodes << cue.value(QLatin1String("node")).toString();
                continue;
            }
            // A cue on a via point fires on arrival: that via point's first knot.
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

    std::vector<double> m_knots;
    std::vector<int> m_viaOfKnot;          //!< per knot: via point (0-based), -1 virtual
    std::vector<std::size_t> m_holdPieces; //!< the pieces between a held via point's two knots
    std::vector<std::vector<std::array<double, 4>>> m_pieces;
    std::vector<Values> m_via;

    const JsonSamplesLocation *m_where = nullptr;
    QIODevice *m_file = nullptr;
    bool m_rowsRead = false;
    //! The first row that is not 19 finite numbers.
    std::optional<MotionCheck> m_rowProblem;
    //! Each hold: its span, its via point, what its pieces and its samples break.
    struct HoldSpan
    {
        double start = 0.0, end = 0.0;
        int viaPoint = 0;
        std::optional<MotionCheck> piecesProblem, samplesProblem;
    };
    std::vector<HoldSpan> m_holds;
    std::size_t m_holdCursor = 0;  //!< the first hold that does not end before the sample
    std::size_t m_pieceCursor = 0; //!< the piece of the previous sample
    std::optional<MotionCheck> m_pieceSampleProblem;
    Sample m_first, m_last;
};

} // namespace

MotionCheck verifyMotionJson(const QString &path, QIODevice &file)
{
    SampleVerifier reader(path);
    const JsonSamplesLocation where = locateJsonSamples(file);
    if (where.readError)
        return reader.fail(
            MotionVerifyText::tr("cannot read the file: %1").arg(file.errorString()));
    QJsonParseError error{};
    if (where.dataStart >= 0 && where.dataEnd < 0) {
        // samples.data never closes (a truncated file): its reader names where it ends.
        if (!readJsonRows(
                file, where.dataStart, file.size(), [](const JsonRow &) {}, &error))
            return reader.invalidJson(error.offset, error.errorString());
        return reader.invalidJson(
            file.size(),
            QJsonParseError{int(file.size()), QJsonParseError::UnterminatedObject}.errorString());
    }
    const QJsonDocument doc = QJsonDocument::fromJson(where.skeleton, &error);
    if (error.error != QJsonParseError::NoError)
        return reader.invalidJson(fileOffset(where, error.offset), error.errorString());
    // Qt keeps the last of two equal keys, another reader the first: the file would say two
    // things (samples.data's rows are not in the skeleton, but its key is).
    if (const QString twice = detail::duplicateJsonKey(where.skeleton); !twice.isEmpty())
        return reader.fail(reader.badField(twice, MotionVerifyText::tr("is given more than once")));
    const QJsonObject root = doc.object();
    if (root.value(QLatin1String("asset")).isObject()) // a .gltf
        return verifyMotionGltf(path);
    return JsonVerifier(path).run(root, where, file);
}

} // namespace bs::verify
