// A recording becomes a project (model/recording_import.h; docs/recording-format.md, "Import"):
// the centre of gravity of eq. (24)-(25) and the trunk tilt, sampled every interval into pinned
// workspace via points, each clamped towards home until the inverse kinematics keeps every
// cylinder inside the stroke.
#include "model/recording_import.h"

#include "planner/kinematics.h"
#include "project_reader.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <QtMath>

#include <algorithm>
#include <cmath>

namespace bs {

namespace {

struct ImportText
{
    Q_DECLARE_TR_FUNCTIONS(bs::RecordingImport)
};

QString number(double value)
{
    return detail::formatNumber(value);
}

QString fixed(double value, int decimals)
{
    return QString::number(value, 'f', decimals);
}

//! The limb names of the provenance's "weights", in planner::Limb order.
const std::array<QLatin1String, planner::kLimbs> kLimbKeys{
    QLatin1String("left_thigh"), QLatin1String("right_thigh"), QLatin1String("left_calf"),
    QLatin1String("right_calf")};

//! "" when every setting is within its bounds, else one line naming the setting and the value.
QString checkSettings(const RecordingImportSettings &s)
{
    const auto outside = [](const char *name, double value, double low, double high) {
        return ImportText::tr("import setting %1: expected %2 to %3, got %4")
            .arg(QLatin1String(name), number(low), number(high), number(value));
    };
    if (!(s.intervalS >= kImportMinIntervalS && s.intervalS <= kImportMaxIntervalS))
        return outside("interval_s", s.intervalS, kImportMinIntervalS, kImportMaxIntervalS);
    for (const auto &[name, value] : {std::pair{"thigh_fraction", s.fractions.thigh},
                                      std::pair{"calf_fraction", s.fractions.calf}}) {
        if (!(value > 0.0 && value < 1.0))
            return ImportText::tr("import setting %1: expected a fraction between 0 and 1 "
                                  "(both excluded), got %2")
                .arg(QLatin1String(name), number(value));
    }
    if (!s.weights.valid()) {
        QStringList values;
        for (const double mu : s.weights.mu)
            values << number(mu);
        return ImportText::tr("import setting weights: expected four finite weights of 0 or "
                              "more with a positive sum, got %1")
            .arg(values.join(QStringLiteral(", ")));
    }
    if (!(s.translationGain >= 0.0 && s.translationGain <= kImportMaxGain))
        return outside("translation_gain", s.translationGain, 0.0, kImportMaxGain);
    if (!(s.tiltGain >= 0.0 && s.tiltGain <= kImportMaxGain))
        return outside("tilt_gain", s.tiltGain, 0.0, kImportMaxGain);
    return {};
}

//! The recording at `t` [s, as in the file], linearly interpolated between the samples around it.
planner::BodyFrame frameAt(const Recording &recording, double t)
{
    const std::vector<double> &time = recording.time;
    const auto after = std::upper_bound(time.begin(), time.end(), t);
    if (after == time.begin())
        return recording.frames.front();
    if (after == time.end())
        return recording.frames.back();
    const std::size_t k = static_cast<std::size_t>(after - time.begin());
    const double u = (t - time[k - 1]) / (time[k] - time[k - 1]);
    const planner::BodyFrame &a = recording.frames[k - 1];
    const planner::BodyFrame &b = recording.frames[k];
    planner::BodyFrame frame;
    for (int j = 0; j < planner::kJoints; ++j)
        frame.joints[j] = a.joints[j] + u * (b.joints[j] - a.joints[j]);
    frame.trunkRoll = a.trunkRoll + u * (b.trunkRoll - a.trunkRoll);
    frame.trunkPitch = a.trunkPitch + u * (b.trunkPitch - a.trunkPitch);
    return frame;
}

double rounded(double value, int decimals)
{
    const double unit = std::pow(10.0, decimals);
    return std::round(value * unit) / unit + 0.0; // + 0.0: no "-0" in the file
}

planner::Pose scaled(const planner::Pose &pose, double s)
{
    return {s * pose.x, s * pose.y, s * pose.z, s * pose.roll, s * pose.pitch, s * pose.yaw};
}

//! Whether every cylinder of `pose` is within `stroke` (the stroke less the margin).
bool reachable(const planner::Geometry &geometry, const planner::Limits &stroke,
               const planner::Pose &pose)
{
    return worstCylinder(strokeExcess(planner::legLengths(geometry, pose), stroke)) < 0;
}

//! The largest share s of `wanted` (towards home, s = 0) whose pose is reachable: 1 when it
//! already is, else found by bisection to kImportClampScaleTolerance (home must be reachable).
double reachableScale(const planner::Geometry &geometry, const planner::Limits &stroke,
                      const planner::Pose &wanted)
{
    if (reachable(geometry, stroke, wanted))
        return 1.0;
    double low = 0.0;  // reachable
    double high = 1.0; // not reachable
    while (high - low > kImportClampScaleTolerance) {
        const double middle = 0.5 * (low + high);
        (reachable(geometry, stroke, scaled(wanted, middle)) ? low : high) = middle;
    }
    return low;
}

QJsonObject provenance(const Recording &recording, const RecordingImportSettings &s)
{
    QJsonObject weights;
    for (int i = 0; i < planner::kLimbs; ++i)
        weights.insert(kLimbKeys[i], s.weights.mu[i]);
    const QString path =
        recording.path.isEmpty() ? QString() : QFileInfo(recording.path).absoluteFilePath();
    return {
        {QStringLiteral("recording"), path},
        {QStringLiteral("interval_s"), s.intervalS},
        {QStringLiteral("thigh_fraction"), s.fractions.thigh},
        {QStringLiteral("calf_fraction"), s.fractions.calf},
        {QStringLiteral("weights"), weights},
        {QStringLiteral("translation_gain"), s.translationGain},
        {QStringLiteral("tilt_gain"), s.tiltGain},
    };
}

} // namespace

std::optional<RecordingImport> importRecording(const Recording &recording,
                                               const PlatformSpec &platform,
                                               const RecordingImportSettings &settings,
                                               QString *error)
{
    const auto failed = [error](const QString &message) -> std::optional<RecordingImport> {
        if (error)
            *error = message;
        return std::nullopt;
    };
    if (const QString problem = checkSettings(settings); !problem.isEmpty())
        return failed(problem);
    const QString source = recording.path.isEmpty() ? ImportText::tr("recording") : recording.path;

    const std::vector<double> &time = recording.time;
    if (time.size() < 2 || time.size() != recording.frames.size())
        return failed(ImportText::tr("%1: expected at least 2 samples with a time each, got %2 "
                                     "samples and %3 times")
                          .arg(source)
                          .arg(recording.frames.size())
                          .arg(time.size()));
    if (!std::isfinite(time.front()))
        return failed(ImportText::tr("%1: sample 1: time %2 s is not a number")
                          .arg(source, number(time.front())));
    for (std::size_t k = 1; k < time.size(); ++k) {
        if (!(time[k] > time[k - 1]) || !std::isfinite(time[k]))
            return failed(ImportText::tr("%1: sample %2: time %3 s does not follow %4 s")
                              .arg(source)
                              .arg(k + 1)
                              .arg(number(time[k]), number(time[k - 1])));
    }
    const double duration = time.back() - time.front();
    // Whole intervals only; the tolerance keeps 10 s / 0.1 s from rounding down to 99 intervals.
    const double wholeIntervals = std::floor(duration / settings.intervalS * (1.0 + 1e-12));
    if (wholeIntervals < 1.0)
        return failed(ImportText::tr("%1: the recording lasts %2 s, shorter than one interval "
                                     "of %3 s")
                          .arg(source, number(duration), number(settings.intervalS)));

    const planner::Geometry &geometry = platform.geometry;
    if (const std::string problem = geometry.validate(); !problem.empty())
        return failed(QStringLiteral("platform: ") + QString::fromStdString(problem));
    planner::Limits stroke = platform.limits;
    stroke.strokeMin += kImportStrokeMarginMm;
    stroke.strokeMax -= kImportStrokeMarginMm;
    const planner::CylinderValues homeLengths = planner::legLengths(geometry, {});
    if (const int j = worstCylinder(strokeExcess(homeLengths, stroke)); j >= 0)
        return failed(ImportText::tr("platform: at home cylinder %1 is %2 mm long, not %3 mm "
                                     "inside the stroke %4-%5 mm")
                          .arg(j + 1)
                          .arg(fixed(homeLengths[j], 1), number(kImportStrokeMarginMm),
                               number(platform.limits.strokeMin),
                               number(platform.limits.strokeMax)));

    RecordingImport result;
    Project &project = result.project;
    const QString baseName = QFileInfo(recording.path).completeBaseName();
    project.name = baseName.isEmpty() ? ImportText::tr("Imported recording") : baseName;
    project.platform = platform;
    project.space = ViaPointSpace::Workspace;

    for (const RecordingGap &gap : recording.gaps)
        result.notes << ImportText::tr("Lines %1-%2: %n missing frames bridged between %3 s and "
                                       "%4 s (%5)",
                                       nullptr, gap.frames)
                            .arg(gap.firstLine)
                            .arg(gap.lastLine)
                            .arg(fixed(gap.from, 3), fixed(gap.to, 3), gap.reason);

    const Eigen::Vector3d start =
        planner::centreOfGravity(recording.frames.front(), settings.fractions, settings.weights);
    const int count = static_cast<int>(wholeIntervals) + 1;
    for (int i = 0; i < count; ++i) {
        const double arrival = rounded(i * settings.intervalS, 9);
        // The paper's "sample q at one-second intervals": the recording at that instant.
        const planner::BodyFrame frame = frameAt(recording, time.front() + arrival);
        const Eigen::Vector3d shift =
            settings.translationGain *
            (planner::centreOfGravity(frame, settings.fractions, settings.weights) - start);
        const planner::Pose wanted{shift.x(),
                                   shift.y(),
                                   shift.z(),
                                   settings.tiltGain * frame.trunkRoll,
                                   settings.tiltGain * frame.trunkPitch,
                                   0.0};
        if (!std::isfinite(wanted.x + wanted.y + wanted.z + wanted.roll + wanted.pitch))
            return failed(ImportText::tr("%1: the joints or the trunk tilt at %2 s are not "
                                         "numbers")
                              .arg(source, number(time.front() + arrival)));
        const double scale = reachableScale(geometry, stroke, wanted);
        const planner::Pose kept = scaled(wanted, scale);
        Row row{kept.x, kept.y, kept.z, qRadiansToDegrees(kept.roll), qRadiansToDegrees(kept.pitch),
                0.0};
        for (double &value : row)
            value = rounded(value, kImportDecimals);
        project.viaPoints.push_back(row);
        planner::ViaPointTiming timing;
        timing.arrival = arrival;
        project.timing.push_back(timing);
        if (scale < 1.0) {
            ClampedViaPoint clamp;
            clamp.viaPoint = i + 1;
            clamp.time = arrival;
            clamp.scale = scale;
            clamp.shiftMm = (1.0 - scale) * shift.norm();
            clamp.tiltDeg =
                (1.0 - scale) * qRadiansToDegrees(std::hypot(wanted.roll, wanted.pitch));
            result.clamped.push_back(clamp);
            result.notes << ImportText::tr(
                                "Via point %1 at %2 s: clamped to %3 % of the recorded motion "
                                "(%4 mm and %5 deg closer to home) to stay %6 mm inside the "
                                "stroke")
                                .arg(clamp.viaPoint)
                                .arg(fixed(arrival, 3), fixed(100.0 * scale, 1),
                                     fixed(clamp.shiftMm, 1), fixed(clamp.tiltDeg, 2),
                                     number(kImportStrokeMarginMm));
        }
    }
    const double used = project.timing.back().arrival;
    if (duration - used > 1e-9 * std::max(1.0, duration))
        result.notes << ImportText::tr("The last %1 s of the recording, after %2 s, are not "
                                       "used: they are shorter than one interval of %3 s")
                            .arg(fixed(duration - used, 3), fixed(used, 3),
                                 number(settings.intervalS));

    // The tilt is the trunk's own, not its change from the start: a trunk that leans at the
    // start gives a tilted first via point, which the platform takes before the script begins.
    const Row &first = project.viaPoints.front();
    if (std::hypot(first[3], first[4]) >= kImportStartTiltNoteDeg)
        result.notes << ImportText::tr("Via point 1 is tilted (roll %1 deg, pitch %2 deg, the "
                                       "trunk's tilt at the start): the platform leans so before "
                                       "the script begins; a tilt gain of 0 keeps it level")
                            .arg(fixed(first[3], 2), fixed(first[4], 2));
    project.policy.kind = planner::PolicyKind::Fixed;
    project.policy.totalTime = used;
    project.extra.insert(QLatin1String(kRecordingImportKey), provenance(recording, settings));
    return result;
}

} // namespace bs
