// The checks every motion format shares (sample times, limits, finite differences, the scene),
// for the per-format verifiers motion_verify_json.cpp, motion_verify_csv.cpp and
// motion_verify_gltf.cpp. Private to the model library.
#pragma once

#include "model/motion_verify.h"
#include "model/scene_link.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <array>
#include <optional>
#include <vector>

namespace bs::verify {

constexpr int kCylinders = 6;
constexpr const char *kFormat = "balance-studio-motion";
constexpr const char *kCsvFormat = "balance-studio-motion-csv";
constexpr int kVersion = 1;
//! Identities that hold exactly in real arithmetic (continuity, interpolation, boundary values
//! of the pieces) are accepted to 1e-8 of the stroke or limit: far above rounding (1e-13), far
//! below anything a controller would notice.
constexpr double kIdentityRelTol = 1e-8;

using Values = std::array<double, kCylinders>;

//! Translation context of the verifier's messages (lupdate reads Q_DECLARE_TR_FUNCTIONS).
struct MotionVerifyText
{
    Q_DECLARE_TR_FUNCTIONS(bs::MotionVerify)
};

inline QString num(double value)
{
    return QString::number(value, 'g', 10);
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

//! The state of one verification and the checks on it that do not depend on the format. A
//! format's verifier fills m_limits, m_total, m_rate and m_samples, then runs the checks.
class SampleVerifier
{
public:
    explicit SampleVerifier(QString path)
        : m_path(std::move(path))
    {}

    //! The check, failed: "<path>: <what>".
    MotionCheck fail(const QString &what, std::optional<MotionViolation> violation = {});

    //! A limit or identity broken by one value: the message names time, cylinder, quantity,
    //! value and limit.
    MotionCheck violated(const QString &where, double time, int cylinder, const QString &quantity,
                         const QString &rule, double value, double limit, const QString &unit);

    //! "<field>: <what>".
    QString badField(const QString &field, const QString &what);

    //! A declared limit margin (`field`, 0 < percent <= 100): the limits checked from here on
    //! are that share of the stated ones, as the plan was made against them.
    std::optional<MotionCheck> applyLimitUse(const QString &field, double percent);

    //! Nominal time of sample k: k / rate, the last one the total time.
    double nominalTime(std::size_t k) const;

    //! The samples' SHA-256 (already in m_check) against the one the file declares in `field`.
    std::optional<MotionCheck> checkChecksum(const QString &field, const QString &declared);

    //! Sample k at k / rate, the last at the total time, and as many samples as that rule gives;
    //! `timeTolerance` [s] is the rounding of the times as the format stores them.
    std::optional<MotionCheck> checkSampleTimes(double timeTolerance);

    //! Every length within the stroke; with `derivatives`, the stored velocities and
    //! accelerations within the limits (tolerance: the 6-decimal rounding).
    std::optional<MotionCheck> checkSampleValues(bool derivatives);

    //! Velocity and acceleration recomputed from the lengths alone (docs/motion-format.md):
    //! (L[k+1]-L[k]) / h is the mean velocity over the step and the second divided difference
    //! a weighted mean of the acceleration (a B-spline kernel of unit integral), so both are
    //! bounded by the limits exactly; the tolerance is only the lengths' rounding d = 0.5e-6 mm:
    //! 2d/h for the velocity and 2 (2d/h1 + 2d/h2) / (h1 + h2) for the acceleration.
    std::optional<MotionCheck> checkFiniteDifferences();

    //! The scene exists relative to the motion file, has the recorded hash and the nodes.
    std::optional<MotionCheck> checkSceneFile(const QString &file, const QString &sha256,
                                              const QString &platformNode,
                                              const QStringList &cueNodes,
                                              SceneInfo *out = nullptr);

protected:
    QString m_path;
    MotionCheck m_check;
    Limits m_limits;
    double m_total = 0.0; //!< [s]
    double m_rate = 0.0;  //!< [Hz]
    std::vector<Sample> m_samples;
};

//! The JSON motion file (`root` parsed from `path`).
MotionCheck verifyMotionJson(const QString &path, const QJsonObject &root);
//! The motion CSV (`bytes` read from `path`).
MotionCheck verifyMotionCsv(const QString &path, const QByteArray &bytes);
//! An exported glTF or GLB, read with Assimp.
MotionCheck verifyMotionGltf(const QString &path);

} // namespace bs::verify
