// The motion file: what a G-Balance controller plays. Built from a verified plan, written as
// JSON ("balance-studio-motion", docs/motion-format.md) or as a plain CSV, always atomically.
#pragma once

#include "model/atomic_file.h"
#include "model/project.h"
#include "planner/plan.h"
#include "planner/session.h"

#include <QDateTime>
#include <QIODevice>
#include <QString>

#include <atomic>
#include <limits>
#include <optional>
#include <vector>

namespace bs {

//! The motion file format this build writes and verifies.
inline constexpr int kMotionFormatVersion = 1;
inline constexpr const char *kMotionFormat = "balance-studio-motion";
inline constexpr const char *kMotionCsvFormat = "balance-studio-motion-csv";

//! Sample rates an export accepts [Hz], and the default.
inline constexpr double kMinSampleRateHz = 10.0;
inline constexpr double kMaxSampleRateHz = 1000.0;
inline constexpr double kDefaultSampleRateHz = 100.0;
//! At most this many samples per file (10 minutes at 1000 Hz is 600001).
inline constexpr qint64 kMaxSamples = 4'000'000;
//! Samples are written with this many decimals (mm, mm/s, mm/s^2, s): 1 nm in length.
inline constexpr int kSampleDecimals = 6;

//! A cue with the time it fires at.
struct MotionCue
{
    QString name;
    int viaPoint = 1;  //!< 1-based; 0 for a cue tied to a time
    double time = 0.0; //!< [s]: the arrival at that via point in the plan, or the cue's own time
    QString node;      //!< "" for none
};

//! The scene a motion plays with. `path` is where the scene is now; the file records it relative
//! to the motion file's folder.
struct MotionScene
{
    QString path;   //!< absolute path of the scene file
    QString sha256; //!< lower-case hex SHA-256 of the scene file
    QString platformNode;
    std::vector<MotionCue> cues;
};

//! A segment of a session (issue 10), as the motion file lists it for the scene's timeline.
struct MotionSegment
{
    QString name;
    QString kind;             //!< "via_points", "hold", "generator", "washout"
    double leadInStart = 0.0; //!< when its transition from the segment before starts [s]
    double start = 0.0;       //!< when its own motion starts (its cue fires) [s]
    double end = 0.0;         //!< [s]
    //! The amplitude scale it plays at, when fitted to the limits; NaN when not fitted.
    double fitScale = std::numeric_limits<double>::quiet_NaN();
};

//! One sample of all six cylinders.
struct MotionSample
{
    double time = 0.0;                      //!< [s]
    planner::CylinderValues position{};     //!< [mm]
    planner::CylinderValues velocity{};     //!< [mm/s]
    planner::CylinderValues acceleration{}; //!< [mm/s^2]
};

class MotionSamples;

//! Everything a motion file holds, in memory (numbers unrounded). The samples are not held: they
//! are the spline evaluated at the sample times, computed when written (samples()).
struct Motion
{
    QString writerProgram; //!< "balance-studio"
    QString writerVersion; //!< e.g. "0.1.0"
    QDateTime createdUtc;  //!< when it was built, UTC, whole seconds
    QString projectName;
    //! Geometry [mm], the platform's true limits and the share of them the plan was made
    //! against (limitUsePercent: the planning limits are planningLimits(platform)).
    PlatformSpec platform;
    planner::Boundary boundary;
    planner::TimePolicy policy;
    planner::VirtualKnots virtualKnots = planner::VirtualKnots::Midpoint;
    QString algorithm;
    double jerk = 0.0;                              //!< eq. (15) [mm^2/s^5]
    double totalTime = 0.0;                         //!< [s]
    planner::JointSpline spline;                    //!< knots, pieces (eq. (8)), hold pieces
    std::vector<planner::CylinderValues> viaPoints; //!< joint via points [mm]
    //! Where forward kinematics starts (the first via point of a workspace project, else home).
    planner::Pose startPose;
    double rateHz = kDefaultSampleRateHz;
    std::optional<MotionScene> scene;
    std::vector<MotionSegment> segments; //!< a session's segments; empty for a single script

    //! The samples at `rateHz` over `totalTime` of `spline` (valid while the motion is).
    MotionSamples samples() const;
};

//! How many samples a motion of `totalTime` seconds has at `rateHz` (docs/motion-format.md):
//! K + 1 with K = max(1, ceil(T rate - 1/2)); 0 when either is not positive.
std::size_t sampleCount(double totalTime, double rateHz);
//! The time of sample k of those: k / rate for k = 0 .. K-1, then T itself.
double sampleTime(std::size_t k, double totalTime, double rateHz);
//! All sample times of a motion of `totalTime` seconds at `rateHz`, by sampleTime().
std::vector<double> sampleTimes(double totalTime, double rateHz);

//! The samples of a motion, computed one at a time from its spline (the pieces evaluated at the
//! sample times), so that writing a motion of any length holds none of them.
class MotionSamples
{
public:
    explicit MotionSamples(const Motion &motion);

    std::size_t size() const { return m_count; }
    double time(std::size_t k) const { return sampleTime(k, m_total, m_rate); }
    MotionSample operator[](std::size_t k) const;

private:
    const planner::JointSpline *m_spline;
    double m_total;
    double m_rate;
    std::size_t m_count;
};

inline MotionSamples Motion::samples() const
{
    return MotionSamples(*this);
}

//! Builds the motion of a plan (for a session: of its joined plan, with the `segments` it
//! planned; the segments' cues then fire at the starts of their segments). Refuses (nullopt,
//! `error` one line) a rate outside 10-1000 Hz, too many samples, and any plan that is not feasible
//! or that planner::verify does not pass when run again here. `source` prefixes messages (the
//! project file).
std::optional<Motion> buildMotion(const Project &project, const planner::PlanInput &input,
                                  const planner::PlanResult &result, double rateHz,
                                  const std::optional<MotionScene> &scene, const QString &source,
                                  QString *error,
                                  const std::vector<planner::SegmentPlan> &segments = {});

//! The scene an export links to: the project's scene (checked against the file: it exists,
//! Assimp reads it, the hash is the linked one, the nodes exist) or, with `overridePath`, that file
//! with the project's node names. `out` stays empty when there is neither. False with `error`
//! (one line) on any problem.
bool resolveMotionScene(const Project &project, const QString &projectPath,
                        const QString &overridePath, std::optional<MotionScene> &out,
                        QString *error);

//! The canonical text of one sample that the samples' SHA-256 covers: the values formatted with
//! 6 decimals ("%.6f", never "-0.000000"), joined by ',' and ended by '\n'.
QByteArray canonicalSampleLine(const std::vector<double> &values);
//! A number as samples write it: fixed, 6 decimals, rounded as "%.6f" (to nearest, ties to
//! even), no negative zero.
QByteArray sampleNumber(double value);

//! SHA-256 (lower-case hex) of the samples' canonical text, time and 18 values per sample: the
//! JSON file's samples.sha256, whatever format the motion is written in.
QString samplesSha256(const Motion &motion);

//! Writes the JSON motion file to `out`, formatting each sample as it goes: no sample and no
//! second copy of the text is held, whatever the length. `out` must be open for writing and
//! seekable: samples.sha256 comes before the samples and is filled in after them. The scene path
//! is written relative to `motionPath`'s folder. `sha256` (when not null) receives
//! samples.sha256. False when `out` fails to write or `cancel` becomes true.
bool writeMotion(QIODevice &out, const Motion &motion, const QString &motionPath,
                 QString *sha256 = nullptr, const std::atomic<bool> *cancel = nullptr);
//! Writes the CSV ('#' header lines: format, units, rate, scene, checksum; then "t,L1,...,L6"
//! lines) in the same way; `sha256` receives samplesSha256(motion), computed in the same pass.
bool writeMotionCsv(QIODevice &out, const Motion &motion, const QString &csvPath,
                    QString *sha256 = nullptr, const std::atomic<bool> *cancel = nullptr);

//! The JSON motion file in memory (writeMotion() into a buffer), for small motions.
QByteArray serializeMotion(const Motion &motion, const QString &motionPath);
//! The CSV in memory (writeMotionCsv() into a buffer), for small motions.
QByteArray serializeMotionCsv(const Motion &motion, const QString &csvPath);

} // namespace bs
