// The checks every motion format shares: tolerances are stated where they are used and in
// docs/motion-format.md.
#include "motion_verify_samples.h"

#include "model/cell_value.h"
#include "model/messages.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace bs::verify {

MotionCheck SampleVerifier::fail(const QString &what, std::optional<MotionViolation> violation)
{
    m_check.ok = false;
    m_check.message = MotionVerifyText::tr("%1: %2").arg(m_path, what).simplified();
    m_check.violation = std::move(violation);
    return m_check;
}

std::optional<MotionCheck> SampleVerifier::checkDeclaredBounds(const LimitFields &fields)
{
    // A 1e308 limit would let any motion pass: the project format's bounds, not the file's word.
    auto beyond = [&](const QString &field, double value, double bound,
                      const QString &unit) -> std::optional<MotionCheck> {
        if (value > 0.0 && value <= bound)
            return std::nullopt;
        return fail(badField(field, MotionVerifyText::tr("%1 %3 is outside the (0, %2] %3 a "
                                                         "project file allows")
                                        .arg(num(value), num(bound), unit)),
                    MotionViolation{NAN, 0, field, value, bound, unit});
    };
    for (const double length : {m_limits.strokeMin, m_limits.strokeMax})
        if (auto r = beyond(fields.stroke, length, kMaxLengthMm, QStringLiteral("mm")))
            return r;
    for (int j = 0; j < kCylinders; ++j) {
        if (auto r =
                beyond(fields.velocity, m_limits.velocity[j], kMaxRate, QStringLiteral("mm/s")))
            return r;
        if (auto r = beyond(fields.acceleration, m_limits.acceleration[j], kMaxRate,
                            QStringLiteral("mm/s^2")))
            return r;
    }
    return beyond(fields.totalTime, m_total, kMaxTotalTimeS, QStringLiteral("s"));
}

MotionCheck SampleVerifier::violated(const QString &where, double time, int cylinder,
                                     const QString &quantity, const QString &rule, double value,
                                     double limit, const QString &unit)
{
    const MotionViolation violation{time, cylinder, quantity, value, limit, unit};
    return fail(describeMotionViolation(where, violation, rule), violation);
}

QString SampleVerifier::badField(const QString &field, const QString &what)
{
    return MotionVerifyText::tr("%1: %2").arg(field, what);
}

MotionCheck SampleVerifier::invalidJson(qint64 offset, const QString &what)
{
    m_check.kind.clear();
    return fail(
        MotionVerifyText::tr("not valid JSON at offset %1 (%2): a truncated or damaged file")
            .arg(offset)
            .arg(what));
}

std::optional<MotionCheck> SampleVerifier::applyLimitUse(const QString &field, double percent)
{
    if (!(percent > 0.0 && percent <= 100.0))
        return fail(badField(field, MotionVerifyText::tr("must be a number above 0 and at most "
                                                         "100, got %1")
                                        .arg(num(percent))));
    for (int j = 0; j < kCylinders; ++j) {
        m_limits.velocity[j] *= percent / 100.0;
        m_limits.acceleration[j] *= percent / 100.0;
    }
    return std::nullopt;
}

double SampleVerifier::nominalTime(std::size_t k) const
{
    return k + 1 == m_count ? m_total : double(k) / m_rate;
}

std::optional<MotionCheck> SampleVerifier::checkChecksum(const QString &field,
                                                         const QString &declared)
{
    if (declared == m_check.samplesSha256)
        return std::nullopt;
    return fail(
        badField(field,
                 MotionVerifyText::tr("the samples do not match their checksum (the file says %1, "
                                      "the samples give %2): the file is damaged or was edited")
                     .arg(declared.isEmpty() ? MotionVerifyText::tr("nothing") : declared,
                          m_check.samplesSha256)),
        MotionViolation{NAN, 0, QStringLiteral("checksum"), NAN, NAN, {}});
}

void SampleVerifier::beginSamples(std::size_t count, const SampleChecks &checks)
{
    m_checks = checks;
    m_count = count;
    m_seen = 0;
    m_timeViolation.reset();
    m_valueViolation.reset();
    m_finiteDifferenceViolation.reset();
    // The rule of docs/motion-format.md: K = max(1, ceil(T rate - 1/2)) samples on the grid,
    // then T. Recomputed here; a sample more or less is named.
    // Every reader bounds the rate (10-1000 Hz) and the total time (kMaxTotalTimeS) first; the
    // bound here keeps the conversion defined whatever a future reader forgets.
    const double gridCount = std::max(1.0, std::ceil(m_total * m_rate - 0.5));
    const auto grid = gridCount < 1e15 ? static_cast<qint64>(gridCount) : qint64(-2);
    const qint64 expected = grid + 1;
    if (qint64(count) != expected)
        m_timeViolation =
            violated(QStringLiteral("samples"), NAN, 0, QStringLiteral("sample count"),
                     MotionVerifyText::tr("differs from what %1 Hz over %2 s needs")
                         .arg(num(m_rate), num(m_total)),
                     double(count), double(expected), QString());
}

void SampleVerifier::addSample(const Sample &s)
{
    const std::size_t k = m_seen++;
    if (!m_timeViolation) {
        const double t = s.time, nominal = nominalTime(k);
        if (std::abs(t - nominal) > m_checks.timeTolerance)
            m_timeViolation = violated(
                MotionVerifyText::tr("samples, sample %1").arg(k + 1), t, 0, QStringLiteral("time"),
                k == 0 ? MotionVerifyText::tr("must start at")
                : k + 1 == m_count
                    ? MotionVerifyText::tr("must end at the total time")
                    : MotionVerifyText::tr("does not rise at %1 Hz: expected").arg(num(m_rate)),
                t, nominal, QStringLiteral("s"));
    }
    if (m_checks.lengths && !m_valueViolation)
        m_valueViolation = checkValues(s);
    if (m_checks.finiteDifferences) {
        checkFiniteDifferences(k, s);
        m_previous[0] = m_previous[1];
        m_previous[1] = s.length;
    }
}

void SampleVerifier::endSamples()
{
    if (m_timeViolation || m_count <= 2)
        return;
    const double period = 1.0 / m_rate;
    const double lastStep = m_total - nominalTime(m_count - 2);
    if (lastStep < 0.5 * period - 1e-9 || lastStep > 1.5 * period + 1e-9)
        m_timeViolation = violated(QStringLiteral("samples"), m_total, 0, QStringLiteral("time"),
                                   MotionVerifyText::tr("last step is not within 0.5-1.5 periods"),
                                   lastStep, period, QStringLiteral("s"));
}

std::optional<MotionCheck> SampleVerifier::checkValues(const Sample &s)
{
    const double tol = kSampleRounding + kMotionLimitRelTol * m_limits.strokeMax;
    for (int j = 0; j < kCylinders; ++j) {
        const double x = s.length[j];
        if (x < m_limits.strokeMin - tol)
            return violated(QStringLiteral("samples"), s.time, j + 1, QStringLiteral("length"),
                            motionRuleText(MotionRule::BelowStrokeMinimum), x, m_limits.strokeMin,
                            QStringLiteral("mm"));
        if (x > m_limits.strokeMax + tol)
            return violated(QStringLiteral("samples"), s.time, j + 1, QStringLiteral("length"),
                            motionRuleText(MotionRule::AboveStrokeMaximum), x, m_limits.strokeMax,
                            QStringLiteral("mm"));
        if (!m_checks.derivatives)
            continue;
        const double vc = m_limits.velocity[j], ac = m_limits.acceleration[j];
        if (std::abs(s.velocity[j]) > vc * (1.0 + kMotionLimitRelTol) + kSampleRounding)
            return violated(QStringLiteral("samples"), s.time, j + 1, QStringLiteral("velocity"),
                            motionRuleText(MotionRule::AboveLimit), s.velocity[j], vc,
                            QStringLiteral("mm/s"));
        if (std::abs(s.acceleration[j]) > ac * (1.0 + kMotionLimitRelTol) + kSampleRounding)
            return violated(QStringLiteral("samples"), s.time, j + 1,
                            QStringLiteral("acceleration"), motionRuleText(MotionRule::AboveLimit),
                            s.acceleration[j], ac, QStringLiteral("mm/s^2"));
    }
    return std::nullopt;
}

void SampleVerifier::checkFiniteDifferences(std::size_t k, const Sample &s)
{
    // Sample k completes the acceleration of k-2, k-1, k and then the velocity of k-1, k: the
    // order in which a pass over all samples meets them.
    const double d = kSampleRounding;
    if (k >= 2) {
        const double t0 = nominalTime(k - 2), t1 = nominalTime(k - 1), t2 = nominalTime(k);
        const double h1 = t1 - t0, h2 = t2 - t1;
        const double aTol = 2.0 * (2.0 * d / h1 + 2.0 * d / h2) / (h1 + h2);
        m_check.accelerationTolerance = std::max(m_check.accelerationTolerance, aTol);
        for (int j = 0; j < kCylinders && !m_finiteDifferenceViolation; ++j) {
            const double x0 = m_previous[0][j], x1 = m_previous[1][j], x2 = s.length[j];
            const double a = 2.0 * ((x2 - x1) / h2 - (x1 - x0) / h1) / (h1 + h2);
            const double ac = m_limits.acceleration[j];
            if (std::abs(a) > ac * (1.0 + kMotionLimitRelTol) + aTol)
                m_finiteDifferenceViolation =
                    violated(MotionVerifyText::tr("samples %1-%2").arg(k - 1).arg(k + 1), t1, j + 1,
                             QStringLiteral("acceleration"),
                             motionRuleText(MotionRule::FiniteDifferenceAboveLimit), a, ac,
                             QStringLiteral("mm/s^2"));
        }
    }
    if (k >= 1) {
        const double t0 = nominalTime(k - 1), t1 = nominalTime(k);
        const double h1 = t1 - t0;
        const double vTol = 2.0 * d / h1;
        m_check.velocityTolerance = std::max(m_check.velocityTolerance, vTol);
        for (int j = 0; j < kCylinders && !m_finiteDifferenceViolation; ++j) {
            const double v = (s.length[j] - m_previous[1][j]) / h1;
            const double vc = m_limits.velocity[j];
            if (std::abs(v) > vc * (1.0 + kMotionLimitRelTol) + vTol)
                m_finiteDifferenceViolation =
                    violated(MotionVerifyText::tr("samples %1-%2").arg(k).arg(k + 1), t0, j + 1,
                             QStringLiteral("velocity"),
                             motionRuleText(MotionRule::FiniteDifferenceAboveLimit), v, vc,
                             QStringLiteral("mm/s"));
        }
    }
}

std::optional<MotionCheck> SampleVerifier::checkSceneFile(const QString &file,
                                                          const QString &sha256,
                                                          const QString &platformNode,
                                                          const QStringList &cueNodes,
                                                          SceneInfo *out)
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
        return sceneFail(
            QStringLiteral("scene.sha256"),
            MotionVerifyText::tr("the scene file \"%1\" has changed (SHA-256 now %2, the motion "
                                 "file says %3)")
                .arg(file, scene->sha256, sha256));
    if (!scene->nodeNames.contains(platformNode))
        return sceneFail(
            QStringLiteral("scene.platform_node"),
            MotionVerifyText::tr("the scene has no node named \"%1\"").arg(platformNode));
    for (const QString &node : cueNodes)
        if (!node.isEmpty() && !scene->nodeNames.contains(node))
            return sceneFail(QStringLiteral("scene.cues"),
                             MotionVerifyText::tr("the scene has no node named \"%1\"").arg(node));
    if (out)
        *out = *scene;
    return std::nullopt;
}

} // namespace bs::verify
