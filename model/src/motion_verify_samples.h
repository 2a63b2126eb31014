// The checks every motion format shares (sample times, limits, finite differences, the scene),
// for the per-format verifiers motion_verify_json.cpp, motion_verify_csv.cpp and
// motion_verify_gltf.cpp. Private to the model library.
#pragma once

#include "model/motion_verify.h"
#include "model/scene_link.h"

#include <QCoreApplication>
#include <QIODevice>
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
//! format's verifier fills m_limits, m_total and m_rate, then runs the checks, the samples one at
//! a time.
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

    //! The file is not valid JSON: at `offset` (in the file), Qt's wording of `what`.
    MotionCheck invalidJson(qint64 offset, const QString &what);

    //! A declared limit margin (`field`, 0 < percent <= 100): the limits checked from here on
    //! are that share of the stated ones, as the plan was made against them.
    std::optional<MotionCheck> applyLimitUse(const QString &field, double percent);

    //! The declared limits (m_limits) and total time (m_total) within the bounds a project file
    //! has (cell_value.h): a stroke in (0, kMaxLengthMm], limits in (0, kMaxRate], a total time
    //! in (0, kMaxTotalTimeS]. The fields are named as the format names them.
    struct LimitFields
    {
        QString stroke, velocity, acceleration, totalTime;
    };
    std::optional<MotionCheck> checkDeclaredBounds(const LimitFields &fields);

    //! Nominal time of sample k: k / rate, the last one (of m_count) the total time.
    double nominalTime(std::size_t k) const;

    //! The samples' SHA-256 (already in m_check) against the one the file declares in `field`.
    std::optional<MotionCheck> checkChecksum(const QString &field, const QString &declared);

    //! Which checks of the samples themselves a format has.
    struct SampleChecks
    {
        double timeTolerance = 0.0; //!< [s]: the rounding of the times as the format stores them
        bool lengths = true;        //!< every length within the stroke
        bool derivatives = false;   //!< the stored velocities and accelerations within the limits
        bool finiteDifferences = true; //!< velocity and acceleration recomputed from the lengths
    };

    //! Starts the checks of `count` samples, which are then given one at a time (addSample) and
    //! are not held: the count is the one the time rule gives (m_rate, m_total), sample k at
    //! k / rate, the last at the total time, each within `timeTolerance`; then the checks chosen.
    //! Each check keeps its first violation, which is the one a check of all samples in order
    //! would find: timeViolation(), valueViolation(), finiteDifferenceViolation().
    void beginSamples(std::size_t count, const SampleChecks &checks);
    void addSample(const Sample &s);
    //! After the last sample: the last step's length (0.5-1.5 periods).
    void endSamples();

    const std::optional<MotionCheck> &timeViolation() const { return m_timeViolation; }
    const std::optional<MotionCheck> &valueViolation() const { return m_valueViolation; }
    const std::optional<MotionCheck> &finiteDifferenceViolation() const
    {
        return m_finiteDifferenceViolation;
    }

    //! The scene exists relative to the motion file, has the recorded hash and the nodes.
    std::optional<MotionCheck> checkSceneFile(const QString &file, const QString &sha256,
                                              const QString &platformNode,
                                              const QStringList &cueNodes,
                                              SceneInfo *out = nullptr);

protected:
    QString m_path;
    MotionCheck m_check;
    Limits m_limits;
    double m_total = 0.0;    //!< [s]
    double m_rate = 0.0;     //!< [Hz]
    std::size_t m_count = 0; //!< samples (beginSamples)
    std::size_t m_seen = 0;  //!< samples given so far

private:
    std::optional<MotionCheck> checkValues(const Sample &s);
    void checkFiniteDifferences(std::size_t k, const Sample &s);

    SampleChecks m_checks;
    std::optional<MotionCheck> m_timeViolation, m_valueViolation, m_finiteDifferenceViolation;
    //! The lengths of the two samples before the current one (finite differences).
    std::array<Values, 2> m_previous{};
};

//! The JSON motion file (or a .gltf, recognised by its "asset"), read from `file` (open, at its
//! start) without holding its samples.
MotionCheck verifyMotionJson(const QString &path, QIODevice &file);
//! The motion CSV, read from `file` (open, at its start) one line at a time.
MotionCheck verifyMotionCsv(const QString &path, QIODevice &file);
//! An exported glTF or GLB, read with Assimp.
MotionCheck verifyMotionGltf(const QString &path);

} // namespace bs::verify
