// Balance assessment from a recording (model/assessment.h; docs/assessment.md).
#include "model/assessment.h"

#include <QCoreApplication>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bs {

namespace {

struct AssessmentText
{
    Q_DECLARE_TR_FUNCTIONS(bs::Assessment)
};

bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

//! An event's label: its name, with its count when the recording has the name more than once.
QString eventLabel(const Recording &recording, const RecordingEvent &event)
{
    const auto same = std::count_if(recording.events.begin(), recording.events.end(),
                                    [&](const RecordingEvent &e) { return e.name == event.name; });
    return same > 1 ? QStringLiteral("%1 %2").arg(event.name).arg(event.count) : event.name;
}

//! The part of `prepared` from `from` to `to` (both included, to half a step), as swayMeasures()
//! takes it: an even, filtered path; the measures centre it themselves.
planner::SwayPath cut(const planner::SwayPath &prepared, double from, double to)
{
    planner::SwayPath part;
    const double step =
        prepared.time.size() > 1 ? prepared.time[1] - prepared.time[0] : 0.0; // even
    for (std::size_t i = 0; i < prepared.time.size(); ++i) {
        const double t = prepared.time[i];
        if (t >= from - 0.5 * step && t <= to + 0.5 * step) {
            part.time.push_back(t);
            part.points.push_back(prepared.points[i]);
        }
    }
    return part;
}

QJsonObject xyz(const Eigen::Vector3d &v)
{
    return QJsonObject{
        {QStringLiteral("x"), v.x()}, {QStringLiteral("y"), v.y()}, {QStringLiteral("z"), v.z()}};
}

//! A number, or null for one that is not finite (the frequencies of a path with no power in
//! the spectrum's band).
QJsonValue number(double value)
{
    return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

QJsonObject measuresJson(const planner::SwayMeasures &m)
{
    return QJsonObject{
        {QStringLiteral("samples"), m.samples},
        {QStringLiteral("duration_s"), m.duration},
        {QStringLiteral("path_length_3d_mm"), m.pathLength3d},
        {QStringLiteral("path_length_horizontal_mm"), m.pathLengthHorizontal},
        {QStringLiteral("mean_velocity_3d_mm_s"), m.meanVelocity3d},
        {QStringLiteral("mean_velocity_horizontal_mm_s"), m.meanVelocityHorizontal},
        {QStringLiteral("rms_mm"), xyz(m.rms)},
        {QStringLiteral("range_mm"), xyz(m.range)},
        {QStringLiteral("ellipse_area_95_mm2"), m.ellipse.area},
        {QStringLiteral("ellipse_95"),
         QJsonObject{
             {QStringLiteral("centre_mm"), QJsonArray{m.ellipse.centre.x(), m.ellipse.centre.y()}},
             {QStringLiteral("major_semi_axis_mm"), m.ellipse.major},
             {QStringLiteral("minor_semi_axis_mm"), m.ellipse.minor},
             {QStringLiteral("angle_deg"), m.ellipse.angle * 180.0 / std::numbers::pi}}},
        {QStringLiteral("ellipsoid_volume_95_mm3"), m.ellipsoidVolume95},
        {QStringLiteral("mean_frequency_hz"), number(m.meanFrequency)},
        {QStringLiteral("median_frequency_hz"), number(m.medianFrequency)},
    };
}

QJsonObject phaseJson(const AssessmentPhase &phase)
{
    QJsonObject o{{QStringLiteral("name"), phase.name},
                  {QStringLiteral("from_s"), phase.from},
                  {QStringLiteral("to_s"), phase.to},
                  {QStringLiteral("measures"), measuresJson(phase.measures)}};
    o.insert(QStringLiteral("from_event"),
             phase.fromEvent.isEmpty() ? QJsonValue() : QJsonValue(phase.fromEvent));
    o.insert(QStringLiteral("to_event"),
             phase.toEvent.isEmpty() ? QJsonValue() : QJsonValue(phase.toEvent));
    return o;
}

Assessment assess(const Recording &recording, const AssessmentSettings &settings,
                  const planner::SwayPath &raw, double from, double to);

} // namespace

std::optional<Assessment> assessRecording(const Recording &recording,
                                          const AssessmentSettings &settings, QString *error)
{
    const QString &path = recording.path;
    if (recording.time.size() < 2 || recording.frames.size() != recording.time.size()) {
        fail(error, AssessmentText::tr("%1: the recording has no samples to assess").arg(path));
        return std::nullopt;
    }
    const auto inUnit = [](double f) { return std::isfinite(f) && f > 0.0 && f < 1.0; };
    if (!inUnit(settings.fractions.thigh) || !inUnit(settings.fractions.calf)) {
        fail(error, AssessmentText::tr("the segment fractions must lie between 0 and 1, got %1 "
                                       "(thigh) and %2 (calf)")
                        .arg(settings.fractions.thigh)
                        .arg(settings.fractions.calf));
        return std::nullopt;
    }
    if (!settings.weights.valid()) {
        fail(error, AssessmentText::tr("the limb weights must be 0 or more with a positive sum"));
        return std::nullopt;
    }
    const double first = recording.time.front();
    const double last = recording.time.back();
    const double from = settings.from.value_or(first);
    const double to = settings.to.value_or(last);
    if (!std::isfinite(from) || from < first || from >= last) {
        fail(error, AssessmentText::tr("%1: the start of the range, %2 s, is not within the "
                                       "recording (%3 s to %4 s)")
                        .arg(path)
                        .arg(from)
                        .arg(first)
                        .arg(last));
        return std::nullopt;
    }
    if (!std::isfinite(to) || to > last || to <= first) {
        fail(error, AssessmentText::tr("%1: the end of the range, %2 s, is not within the "
                                       "recording (%3 s to %4 s)")
                        .arg(path)
                        .arg(to)
                        .arg(first)
                        .arg(last));
        return std::nullopt;
    }
    if (!(to > from)) {
        fail(error, AssessmentText::tr("%1: the end of the range, %2 s, is not after its start, "
                                       "%3 s")
                        .arg(path)
                        .arg(to)
                        .arg(from));
        return std::nullopt;
    }
    if (to - from < kAssessmentMinDurationS) {
        fail(error, AssessmentText::tr("%1: the range %2 s to %3 s is shorter than the %4 s a "
                                       "measure needs")
                        .arg(path)
                        .arg(from)
                        .arg(to)
                        .arg(kAssessmentMinDurationS));
        return std::nullopt;
    }

    // Eq. (24)-(25) for every sample in the range; the recording's own (uneven) times.
    planner::SwayPath raw;
    for (std::size_t i = 0; i < recording.time.size(); ++i) {
        const double t = recording.time[i];
        if (t < from || t > to)
            continue;
        raw.time.push_back(t);
        raw.points.push_back(
            planner::centreOfGravity(recording.frames[i], settings.fractions, settings.weights));
    }

    // The sway measures' preconditions (planner/sway.h) hold for a range of 2 s or more of a
    // recording the reader accepted; a breach is still an error here, never a crash.
    try {
        return assess(recording, settings, raw, from, to);
    } catch (const std::invalid_argument &e) {
        fail(error, AssessmentText::tr("%1: the recording cannot be assessed: %2")
                        .arg(path, QString::fromStdString(e.what())));
        return std::nullopt;
    }
}

namespace {

Assessment assess(const Recording &recording, const AssessmentSettings &settings,
                  const planner::SwayPath &raw, double from, double to)
{
    const QString &path = recording.path;
    Assessment a;
    a.recordingPath = path;
    a.recordingStart = recording.time.front();
    a.recordingEnd = recording.time.back();
    a.settings = settings;
    // The whole range is prepared once; phases are cut from it, so that the filter's ends fall
    // at the range's ends only.
    const planner::SwayPath prepared = planner::prepareSway(raw, settings.filter);
    a.whole.name = AssessmentText::tr("Whole range");
    a.whole.from = prepared.time.front();
    a.whole.to = prepared.time.back();
    a.whole.path = prepared;
    a.whole.measures = planner::swayMeasures(prepared);

    // Phases: from the range's start to the first event inside it, between events, from the
    // last to the end.
    std::vector<const RecordingEvent *> inside;
    for (const RecordingEvent &e : recording.events)
        if (e.time > a.whole.from && e.time < a.whole.to)
            inside.push_back(&e);
    std::stable_sort(inside.begin(), inside.end(),
                     [](const auto *l, const auto *r) { return l->time < r->time; });
    for (std::size_t k = 0; !inside.empty() && k <= inside.size(); ++k) {
        AssessmentPhase phase;
        phase.from = k == 0 ? a.whole.from : inside[k - 1]->time;
        phase.to = k == inside.size() ? a.whole.to : inside[k]->time;
        if (k > 0)
            phase.fromEvent = eventLabel(recording, *inside[k - 1]);
        if (k < inside.size())
            phase.toEvent = eventLabel(recording, *inside[k]);
        if (k == 0)
            phase.name = AssessmentText::tr("Before %1").arg(phase.toEvent);
        else if (k == inside.size())
            phase.name = AssessmentText::tr("After %1").arg(phase.fromEvent);
        else
            phase.name = AssessmentText::tr("%1 to %2").arg(phase.fromEvent, phase.toEvent);
        if (phase.to - phase.from < kAssessmentMinDurationS) {
            a.notes.push_back(AssessmentText::tr("%1 (%2 s to %3 s) is shorter than %4 s and "
                                                 "is not measured")
                                  .arg(phase.name)
                                  .arg(phase.from, 0, 'f', 2)
                                  .arg(phase.to, 0, 'f', 2)
                                  .arg(kAssessmentMinDurationS));
            continue;
        }
        phase.path = cut(prepared, phase.from, phase.to);
        phase.measures = planner::swayMeasures(phase.path);
        a.phases.push_back(std::move(phase));
    }
    for (const RecordingGap &gap : recording.gaps) {
        if (gap.to < from || gap.from > to)
            continue;
        a.notes.push_back(AssessmentText::tr("Lines %1 to %2: %3 frames bridged from %4 s to "
                                             "%5 s (%6)")
                              .arg(gap.firstLine)
                              .arg(gap.lastLine)
                              .arg(gap.frames)
                              .arg(gap.from, 0, 'f', 3)
                              .arg(gap.to, 0, 'f', 3)
                              .arg(gap.reason));
    }
    return a;
}

} // namespace

std::vector<MeasureRow> measureRows(const planner::SwayMeasures &m)
{
    const QString mm = QStringLiteral("mm");
    const QString mmS = QStringLiteral("mm/s");
    const QString hz = QStringLiteral("Hz");
    std::vector<MeasureRow> rows{
        {QStringLiteral("path_length_3d_mm"), AssessmentText::tr("Path length (3D)"), mm,
         m.pathLength3d, 1},
        {QStringLiteral("path_length_horizontal_mm"),
         AssessmentText::tr("Path length (horizontal)"), mm, m.pathLengthHorizontal, 1},
        {QStringLiteral("mean_velocity_3d_mm_s"), AssessmentText::tr("Mean velocity (3D)"), mmS,
         m.meanVelocity3d, 2},
        {QStringLiteral("mean_velocity_horizontal_mm_s"),
         AssessmentText::tr("Mean velocity (horizontal)"), mmS, m.meanVelocityHorizontal, 2},
    };
    const char axes[3] = {'x', 'y', 'z'};
    for (int k = 0; k < 3; ++k)
        rows.push_back({QStringLiteral("rms_mm.%1").arg(QLatin1Char(axes[k])),
                        AssessmentText::tr("RMS distance, %1").arg(QLatin1Char(axes[k])), mm,
                        m.rms[k], 2});
    for (int k = 0; k < 3; ++k)
        rows.push_back({QStringLiteral("range_mm.%1").arg(QLatin1Char(axes[k])),
                        AssessmentText::tr("Range, %1").arg(QLatin1Char(axes[k])), mm, m.range[k],
                        2});
    rows.push_back({QStringLiteral("ellipse_area_95_mm2"),
                    AssessmentText::tr("95 % confidence ellipse area"), QStringLiteral("mm²"),
                    m.ellipse.area, 1});
    rows.push_back({QStringLiteral("ellipsoid_volume_95_mm3"),
                    AssessmentText::tr("95 % confidence ellipsoid volume"), QStringLiteral("mm³"),
                    m.ellipsoidVolume95, 0});
    rows.push_back({QStringLiteral("mean_frequency_hz"), AssessmentText::tr("Mean power frequency"),
                    hz, m.meanFrequency, 3});
    rows.push_back({QStringLiteral("median_frequency_hz"),
                    AssessmentText::tr("Median power frequency"), hz, m.medianFrequency, 3});
    return rows;
}

QJsonObject assessmentJson(const Assessment &assessment)
{
    const AssessmentSettings &s = assessment.settings;
    QJsonArray weights;
    for (double mu : s.weights.normalised())
        weights.push_back(mu);
    QJsonArray phases;
    for (const AssessmentPhase &phase : assessment.phases)
        phases.push_back(phaseJson(phase));
    QJsonArray notes;
    for (const QString &note : assessment.notes)
        notes.push_back(note);
    return QJsonObject{
        {QStringLiteral("recording"), assessment.recordingPath},
        {QStringLiteral("from_s"), assessment.whole.from},
        {QStringLiteral("to_s"), assessment.whole.to},
        {QStringLiteral("axes"), QStringLiteral("x forward, y left, z up")},
        {QStringLiteral("filter"),
         QJsonObject{{QStringLiteral("resample_hz"), s.filter.resampleHz},
                     {QStringLiteral("butterworth_order"), s.filter.order},
                     {QStringLiteral("cutoff_hz"), s.filter.cutoffHz},
                     {QStringLiteral("zero_phase"), true}}},
        {QStringLiteral("centre_of_gravity"),
         QJsonObject{{QStringLiteral("thigh_fraction"), s.fractions.thigh},
                     {QStringLiteral("calf_fraction"), s.fractions.calf},
                     {QStringLiteral("weights"), weights}}},
        {QStringLiteral("measures"), measuresJson(assessment.whole.measures)},
        {QStringLiteral("phases"), phases},
        {QStringLiteral("notes"), notes},
    };
}

} // namespace bs
