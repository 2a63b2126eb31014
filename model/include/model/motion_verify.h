// Independent verification of a motion file: reads the file as a controller would, trusting
// nothing its writer claims (docs/motion-format.md, "Verification").
#pragma once

#include <QString>

#include <cmath>
#include <limits>
#include <optional>

namespace bs {

//! The first broken rule, where it is: time, cylinder, quantity, value and limit.
struct MotionViolation
{
    double time = std::numeric_limits<double>::quiet_NaN(); //!< [s], NaN when not tied to a time
    int cylinder = 0; //!< 1-based, 0 when not tied to a cylinder
    QString quantity; //!< "length", "velocity", "acceleration", "time", "checksum", "scene", ...
    double value = std::numeric_limits<double>::quiet_NaN(); //!< what the file has
    double limit = std::numeric_limits<double>::quiet_NaN(); //!< what it must not exceed / equal
    QString unit; //!< of value and limit ("mm", "mm/s", "mm/s^2", "s", "")
};

struct MotionCheck
{
    bool ok = false;
    QString message; //!< one line naming the file and the first violation; empty when ok
    std::optional<MotionViolation> violation;
    QString kind; //!< "motion", "csv" or "gltf" (empty when the file is none of them)
    qint64 samples = 0;
    double rateHz = 0.0;
    double totalTime = 0.0; //!< [s]
    QString samplesSha256;  //!< the checksum recomputed from the samples
    QString scenePath;      //!< the scene file resolved against the motion file ("" none)
    //! Largest tolerance used on the finite-difference velocity / acceleration [mm/s], [mm/s^2].
    double velocityTolerance = 0.0;
    double accelerationTolerance = 0.0;
};

//! Relative tolerance on every limit, as in planner::verify: only rounding of the arithmetic.
inline constexpr double kMotionLimitRelTol = 1e-9;
//! Largest rounding error of a sample value written with 6 decimals [mm, mm/s, mm/s^2, s].
inline constexpr double kSampleRounding = 0.5e-6;

//! Verifies a motion file (JSON), a motion CSV or an exported glTF/GLB, detected from its
//! contents. Never throws.
MotionCheck verifyMotionFile(const QString &path);

} // namespace bs
