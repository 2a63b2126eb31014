// Building and writing motion files (docs/motion-format.md). The writer keeps the documented key
// order, one knot, piece and sample per line, and writes the samples in the exact text form that
// their SHA-256 covers, so that a reader can check it either from the text or from the numbers.
#include "model/motion_file.h"

#include "model/session_input.h"

#include "model/atomic_file.h"
#include "model/messages.h"

#include "json_text.h"
#include "model/scene_link.h"
#include "planner/verify.h"
#include "sha256.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>

namespace bs {

namespace {

using Members = std::vector<std::pair<const char *, QByteArray>>;

using detail::inlineArray;
using detail::jointsText;
using detail::lines;
using detail::number;
using detail::objectText;
using detail::pad;
using detail::string;

//! Room for one sample value as samples write it: fixed with 6 decimals, any double.
constexpr std::size_t kMaxSampleNumberChars = 320;
constexpr int kSampleValues = 1 + 3 * planner::kCylinders;

//! Writes `value` as samples have it at `out` (kMaxSampleNumberChars of room); returns the end.
//! Exactly printf's "%.6f" (the binary value rounded to nearest, ties to even), without the
//! negative zero. Below 4e9 (every length, rate and time a motion has) the value times 1e6 is
//! rounded to an integer here: its exact value is p + e with p the rounded product and e the
//! error fma gives exactly, so comparing the fraction with one half is exact. Beyond, and for a
//! value that is not finite, std::to_chars, which rounds the same way.
char *appendSampleNumber(char *out, double value)
{
    const double magnitude = std::abs(value);
    if (!(magnitude < 4.0e9)) {
        char *end = std::to_chars(out, out + kMaxSampleNumberChars, value, std::chars_format::fixed,
                                  kSampleDecimals)
                        .ptr;
        return end;
    }
    const double p = magnitude * 1e6;
    const double error = std::fma(magnitude, 1e6, -p);
    const double whole = std::floor(p);                 // p < 2^52: whole and p - whole are exact
    const double aboveHalf = (p - whole - 0.5) + error; // its sign is exact
    auto micro = static_cast<std::uint64_t>(whole);
    if (aboveHalf > 0.0 || (aboveHalf == 0.0 && (micro & 1U) != 0))
        ++micro;
    if (value < 0.0 && micro != 0)
        *out++ = '-';
    out = std::to_chars(out, out + 16, micro / 1'000'000).ptr;
    *out++ = '.';
    auto fraction = static_cast<unsigned>(micro % 1'000'000);
    for (int i = kSampleDecimals - 1; i >= 0; --i) {
        out[i] = char('0' + fraction % 10);
        fraction /= 10;
    }
    return out + kSampleDecimals;
}

//! One sample's canonical text (docs/motion-format.md, "Checksum"), kept in a fixed buffer: the
//! 19 values joined by ',', and where the first 7 (a CSV line's) end.
struct SampleLine
{
    std::array<char, kSampleValues *(kMaxSampleNumberChars + 1) + 1> text;
    std::size_t size = 0;
    std::size_t csvSize = 0; //!< the length of time and the six lengths

    void set(const MotionSample &s)
    {
        char *p = text.data();
        auto put = [&p](double value) {
            p = appendSampleNumber(p, value);
            *p++ = ',';
        };
        put(s.time);
        for (double x : s.position)
            put(x);
        csvSize = std::size_t(p - text.data()) - 1;
        for (double x : s.velocity)
            put(x);
        for (double x : s.acceleration)
            put(x);
        size = std::size_t(p - text.data()) - 1;
    }
    std::string_view values() const { return {text.data(), size}; }
    std::string_view csvValues() const { return {text.data(), csvSize}; }
};

//! Text to a device in large pieces, counting where it is (for the checksum filled in later).
class ChunkedWriter
{
public:
    explicit ChunkedWriter(QIODevice &out)
        : m_out(out)
    {
        m_buffer.reserve(kChunk + 4096);
    }

    void append(std::string_view text)
    {
        m_buffer.append(text);
        if (m_buffer.size() >= kChunk)
            flush();
    }
    void append(const QByteArray &text) { append(std::string_view(text.data(), text.size())); }
    void append(char c)
    {
        m_buffer.push_back(c);
        if (m_buffer.size() >= kChunk)
            flush();
    }
    bool ok() const { return m_ok; }
    //! Where the next byte goes, from the start of the device.
    qint64 position() const { return m_start + m_flushed + qint64(m_buffer.size()); }

    bool flush()
    {
        if (m_ok && !m_buffer.empty())
            m_ok = writeFully(m_out, m_buffer.data(), qint64(m_buffer.size()));
        m_flushed += qint64(m_buffer.size());
        m_buffer.clear();
        return m_ok;
    }
    //! Writes `text` at `offset` (already written), then goes back to the end.
    bool patch(qint64 offset, const QByteArray &text)
    {
        if (!flush())
            return false;
        const qint64 end = m_out.pos();
        m_ok = m_out.seek(offset) && writeFully(m_out, text.constData(), text.size()) &&
               m_out.seek(end);
        return m_ok;
    }

private:
    static constexpr std::size_t kChunk = std::size_t(1) << 20;
    QIODevice &m_out;
    std::string m_buffer;
    qint64 m_start = m_out.pos();
    qint64 m_flushed = 0;
    bool m_ok = true;
};

//! The placeholder of a checksum until the samples are written: as long as the real one.
const QByteArray kShaPlaceholder(64, '0');

bool cancelled(const std::atomic<bool> *cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}

//! Hands the canonical line of every sample of `motion` to `row(line, last)` in order, one at a
//! time; stops, false, when `row` returns false or `cancel` becomes true.
template <typename Row>
bool forEachSampleLine(const Motion &motion, const std::atomic<bool> *cancel, Row row)
{
    const MotionSamples samples = motion.samples();
    SampleLine line;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        if (k % 1024 == 0 && cancelled(cancel))
            return false;
        line.set(samples[k]);
        if (!row(line, k + 1 == samples.size()))
            return false;
    }
    return !cancelled(cancel);
}

void addLine(detail::Sha256 &hash, std::string_view values)
{
    hash.add(QByteArrayView(values.data(), qsizetype(values.size())));
    hash.add(QByteArrayView("\n", 1));
}

//! The scene file as the motion file records it: relative to the motion file's folder.
QString relativeScenePath(const MotionScene &scene, const QString &motionPath)
{
    return QDir(QFileInfo(motionPath).absolutePath()).relativeFilePath(scene.path);
}

QByteArray utcText(const QDateTime &time)
{
    return time.toUTC().toString(Qt::ISODate).toUtf8();
}

//! Header text on one line (a project name may hold anything).
QByteArray headerText(const QString &text)
{
    return text.simplified().toUtf8();
}

template <typename Container> QByteArray csvList(const Container &values)
{
    QByteArray out;
    for (std::size_t i = 0; i < std::size(values); ++i) {
        if (i > 0)
            out += ',';
        out += number(values[i]);
    }
    return out;
}

} // namespace

std::size_t sampleCount(double totalTime, double rateHz)
{
    if (!(totalTime > 0.0) || !(rateHz > 0.0))
        return 0;
    return static_cast<std::size_t>(std::max(1.0, std::ceil(totalTime * rateHz - 0.5))) + 1;
}

double sampleTime(std::size_t k, double totalTime, double rateHz)
{
    return k + 1 >= sampleCount(totalTime, rateHz) ? totalTime : static_cast<double>(k) / rateHz;
}

std::vector<double> sampleTimes(double totalTime, double rateHz)
{
    std::vector<double> times(sampleCount(totalTime, rateHz));
    for (std::size_t k = 0; k < times.size(); ++k)
        times[k] = sampleTime(k, totalTime, rateHz);
    return times;
}

MotionSamples::MotionSamples(const Motion &motion)
    : m_spline(&motion.spline)
    , m_total(motion.totalTime)
    , m_rate(motion.rateHz)
    , m_count(sampleCount(motion.totalTime, motion.rateHz))
{}

MotionSample MotionSamples::operator[](std::size_t k) const
{
    const double t = time(k);
    const planner::JointSpline::Sample s = m_spline->evaluate(t);
    return {t, s.position, s.velocity, s.acceleration};
}

bool resolveMotionScene(const Project &project, const QString &projectPath,
                        const QString &overridePath, std::optional<MotionScene> &out,
                        QString *error)
{
    out.reset();
    if (!project.scene && overridePath.isEmpty())
        return true;
    if (!project.scene) {
        if (error) {
            *error =
                QCoreApplication::translate(
                    "bs::Motion", "%1: scene: the project links no scene, so the scene %2 has no "
                                  "platform node; add a \"scene\" object with a \"platform_node\"")
                    .arg(projectPath, overridePath);
        }
        return false;
    }
    SceneLink link = *project.scene;
    // A session's segment cues name scene nodes too: checked with the scene's own (their times
    // are set when the plan is built).
    for (const Segment &segment : project.segments)
        if (segment.cue)
            link.cues.push_back({segment.cue->name, 0, segment.cue->node, 0.0});
    QString base = projectPath;
    if (!overridePath.isEmpty()) {
        // A scene given on the command line: relative to the working folder, any hash.
        link.file = QFileInfo(overridePath).absoluteFilePath();
        link.sha256.clear();
    }
    const auto scene = checkSceneLink(link, base, error);
    if (!scene)
        return false;
    MotionScene motionScene;
    motionScene.path = scene->path;
    motionScene.sha256 = scene->sha256;
    motionScene.platformNode = link.platformNode;
    for (const SceneCue &cue : link.cues)
        motionScene.cues.push_back(
            {cue.name, cue.time ? 0 : cue.viaPoint, cue.time.value_or(0.0), cue.node});
    out = motionScene;
    return true;
}

QByteArray sampleNumber(double value)
{
    char text[kMaxSampleNumberChars];
    return QByteArray(text, appendSampleNumber(text, value) - text);
}

QByteArray canonicalSampleLine(const std::vector<double> &values)
{
    QByteArray line;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i > 0)
            line += ',';
        line += sampleNumber(values[i]);
    }
    return line + '\n';
}

std::optional<Motion> buildMotion(const Project &project, const planner::PlanInput &input,
                                  const planner::PlanResult &result, double rateHz,
                                  const std::optional<MotionScene> &scene, const QString &source,
                                  QString *error, const std::vector<planner::SegmentPlan> &segments)
{
    auto failed = [&](const QString &message) -> std::optional<Motion> {
        if (error)
            *error = QCoreApplication::translate("bs::Motion", "%1: %2").arg(source, message);
        return std::nullopt;
    };
    if (!(rateHz >= kMinSampleRateHz && rateHz <= kMaxSampleRateHz)) {
        return failed(
            QCoreApplication::translate("bs::Motion", "the sample rate must be %1-%2 Hz, got %3 Hz")
                .arg(kMinSampleRateHz)
                .arg(kMaxSampleRateHz)
                .arg(rateHz));
    }
    if (result.status != planner::PlanStatus::Ok) {
        return failed(
            QCoreApplication::translate("bs::Motion", "the plan is %1 and is not exported: %2")
                .arg(QLatin1String(planner::toString(result.status)), describePlanFailure(result)));
    }
    // Never trust a status alone: the independent verification runs again on what is written.
    const planner::Verification check =
        planner::verify(result.spline, input); // the limits, and the pins, holds and bounds
    if (!check.ok) {
        return failed(QCoreApplication::translate(
                          "bs::Motion", "the plan fails verification and is not exported: %1")
                          .arg(describeViolation(check.violations.front())));
    }
    const double total = result.spline.totalTime();
    const double count = std::ceil(total * rateHz) + 2.0;
    if (count > double(kMaxSamples)) {
        return failed(QCoreApplication::translate(
                          "bs::Motion", "%1 s at %2 Hz is more than %3 samples; lower the rate")
                          .arg(total)
                          .arg(rateHz)
                          .arg(kMaxSamples));
    }

    Motion motion;
    motion.writerProgram = QCoreApplication::applicationName().isEmpty()
                               ? QStringLiteral("balance-studio")
                               : QCoreApplication::applicationName();
    motion.writerVersion = QCoreApplication::applicationVersion();
    const QDateTime now = QDateTime::currentDateTimeUtc();
    motion.createdUtc = now.addMSecs(-now.time().msec());
    motion.projectName = project.name;
    motion.platform = project.platform;
    motion.boundary = input.boundary;
    motion.policy = input.policy;
    motion.virtualKnots = input.virtualKnots;
    motion.algorithm = QString::fromStdString(result.algorithm);
    motion.jerk = result.jerk;
    motion.totalTime = total;
    motion.spline = result.spline;
    motion.viaPoints = input.viaPoints;
    motion.startPose = motionStartPose(project);
    motion.rateHz = rateHz;
    const bool session = !project.segments.empty();
    if (session) {
        if (segments.size() != project.segments.size())
            return failed(QCoreApplication::translate("bs::Motion",
                                                      "the plan has %1 segments, the project %2")
                              .arg(segments.size())
                              .arg(project.segments.size()));
        for (std::size_t i = 0; i < segments.size(); ++i)
            motion.segments.push_back({project.segments[i].name,
                                       QLatin1String(toString(project.segments[i].kind)),
                                       segments[i].leadInStart, segments[i].start, segments[i].end,
                                       segments[i].fitScale});
    }
    if (scene) {
        MotionScene linked = *scene;
        // A session's cues: its cues at a time and each segment's at the segment's start.
        if (session) {
            linked.cues.clear();
            for (const SceneCue &cue : sessionCues(project, segments))
                linked.cues.push_back({cue.name, 0, cue.time.value_or(0.0), cue.node});
        }
        // A cue on a via point fires on arrival (after a hold it would be late); a cue tied to a
        // time keeps it, and it must lie within the motion.
        const std::vector<double> arrivals = result.spline.arrivalTimes();
        for (MotionCue &cue : linked.cues) {
            if (cue.viaPoint == 0) {
                if (!(cue.time >= 0.0 && cue.time <= total)) {
                    return failed(QCoreApplication::translate(
                                      "bs::Motion", "cue \"%1\" at %2 s is outside the motion, "
                                                    "which lasts %3 s")
                                      .arg(cue.name, QString::fromLatin1(number(cue.time)),
                                           QString::number(total, 'f', 3)));
                }
                continue;
            }
            if (cue.viaPoint < 1 || std::size_t(cue.viaPoint) > arrivals.size()) {
                return failed(QCoreApplication::translate("bs::Motion",
                                                          "cue \"%1\": via point %2 does not exist")
                                  .arg(cue.name)
                                  .arg(cue.viaPoint));
            }
            cue.time = arrivals[std::size_t(cue.viaPoint - 1)];
        }
        motion.scene = linked;
    }
    return motion;
}

QString samplesSha256(const Motion &motion)
{
    detail::Sha256 hash;
    forEachSampleLine(motion, nullptr, [&hash](const SampleLine &line, bool) {
        addLine(hash, line.values());
        return true;
    });
    return QString::fromLatin1(hash.hex());
}

bool writeMotion(QIODevice &out, const Motion &motion, const QString &motionPath, QString *sha256,
                 const std::atomic<bool> *cancel)
{
    using planner::kCylinders;
    const planner::Limits &limits = motion.platform.limits;
    const planner::Geometry &g = motion.platform.geometry;
    const auto &knots = motion.spline.knots();

    Members platform{
        {"base_joints_mm", jointsText(g.baseJoints, 2)},
        {"platform_joints_mm", jointsText(g.platformJoints, 2)},
        {"home_height_mm", number(g.homeHeight)},
        {"stroke_mm", inlineArray(std::array<double, 2>{limits.strokeMin, limits.strokeMax})},
        {"velocity_limit_mm_s", inlineArray(limits.velocity)},
        {"acceleration_limit_mm_s2", inlineArray(limits.acceleration)},
        {"limit_use_percent", number(motion.platform.limitUsePercent)},
    };
    Members boundary{
        {"start_velocity_mm_s", inlineArray(motion.boundary.startVelocity)},
        {"end_velocity_mm_s", inlineArray(motion.boundary.endVelocity)},
        {"start_acceleration_mm_s2", inlineArray(motion.boundary.startAcceleration)},
        {"end_acceleration_mm_s2", inlineArray(motion.boundary.endAcceleration)},
    };
    const bool needsTime = motion.policy.kind == planner::PolicyKind::Fixed ||
                           motion.policy.kind == planner::PolicyKind::Equal;
    Members plannerSettings{
        {"time_policy", string(QLatin1String(planner::toString(motion.policy.kind)))},
        {"requested_total_time_s", needsTime ? number(motion.policy.totalTime) : "null"},
        {"time_weight", number(motion.policy.timeWeight)},
        {"jerk_weight", number(motion.policy.jerkWeight)},
        {"min_speed_mm_s", inlineArray(limits.minSpeed)},
        {"virtual_knots", string(QLatin1String(planner::toString(motion.virtualKnots)))},
        {"algorithm", string(motion.algorithm)},
        {"jerk_mm2_s5", number(motion.jerk)},
        {"verified", "true"},
    };

    QByteArray sceneText = "null";
    if (motion.scene) {
        const MotionScene &scene = *motion.scene;
        std::vector<QByteArray> cues;
        for (const MotionCue &cue : scene.cues) {
            QByteArray item = "{\"name\": " + string(cue.name) + ", \"via_point\": " +
                              (cue.viaPoint > 0 ? number(cue.viaPoint) : QByteArray("null")) +
                              ", \"time_s\": " + number(cue.time);
            item += ", \"node\": " + (cue.node.isEmpty() ? QByteArray("null") : string(cue.node));
            cues.push_back(item + "}");
        }
        sceneText = objectText(Members{{"file", string(relativeScenePath(scene, motionPath))},
                                       {"sha256", string(scene.sha256)},
                                       {"platform_node", string(scene.platformNode)},
                                       {"cues", lines(cues, 2)}},
                               1);
    }

    std::vector<QByteArray> segmentLines;
    for (const MotionSegment &seg : motion.segments)
        segmentLines.push_back(
            "{\"name\": " + string(seg.name) + ", \"kind\": " + string(seg.kind) +
            ", \"lead_in_start_s\": " + number(seg.leadInStart) + ", \"start_s\": " +
            number(seg.start) + ", \"end_s\": " + number(seg.end) + ", \"fit_scale\": " +
            (std::isnan(seg.fitScale) ? QByteArray("null") : number(seg.fitScale)) + "}");

    std::vector<QByteArray> knotLines;
    for (std::size_t k = 0; k < knots.size(); ++k) {
        const int via = motion.spline.viaPointOfKnot(k);
        QByteArray item =
            "{\"time_s\": " + number(knots[k]) + ", \"virtual\": " + (via < 0 ? "true" : "false");
        item += ", \"via_point\": " + (via < 0 ? QByteArray("null") : number(via + 1));
        knotLines.push_back(item + "}");
    }
    std::vector<QByteArray> holdLines;
    for (const planner::Hold &hold : motion.spline.holds())
        holdLines.push_back("{\"via_point\": " + number(hold.viaPoint + 1) + ", \"start_s\": " +
                            number(hold.start) + ", \"end_s\": " + number(hold.end) + "}");
    std::vector<QByteArray> viaLines;
    for (const planner::CylinderValues &row : motion.viaPoints)
        viaLines.push_back(inlineArray(row));

    std::vector<QByteArray> cylinders;
    for (int j = 0; j < kCylinders; ++j) {
        std::vector<QByteArray> pieces;
        for (std::size_t i = 0; i < motion.spline.pieceCount(); ++i)
            pieces.push_back(inlineArray(motion.spline.coefficients(j, i)));
        cylinders.push_back(lines(pieces, 3));
    }
    Members pieces{
        {"form", string(QStringLiteral("a*s^3 + b*s^2 + c*s + d with s = t - t_i, for t_i <= t "
                                       "<= t_i+1"))},
        {"units", "[\"mm/s^3\", \"mm/s^2\", \"mm/s\", \"mm\"]"},
        {"cylinders", lines(cylinders, 2)},
    };

    QByteArray columns = "[\"t_s\"";
    for (const char *prefix : {"L%1_mm", "v%1_mm_s", "a%1_mm_s2"})
        for (int j = 1; j <= kCylinders; ++j)
            columns += ", \"" + QString::fromLatin1(prefix).arg(j).toLatin1() + '"';
    columns += ']';
    // The samples are written after the rest, line by line; their checksum, which comes before
    // them, is filled in at the end (a placeholder of its length until then).
    const QByteArray dataMarker = "@samples.data@";
    Members samples{
        {"rate_hz", number(motion.rateHz)},
        {"count", number(double(sampleCount(motion.totalTime, motion.rateHz)))},
        {"decimals", number(kSampleDecimals)},
        {"columns", columns},
        {"sha256", string(QString::fromLatin1(kShaPlaceholder))},
        {"data", dataMarker},
    };

    Members root{
        {"format", string(QLatin1String(kMotionFormat))},
        {"version", number(kMotionFormatVersion)},
        {"writer", "{\"program\": " + string(motion.writerProgram) +
                       ", \"version\": " + string(motion.writerVersion) + "}"},
        {"created_utc", string(QString::fromUtf8(utcText(motion.createdUtc)))},
        {"project_name", string(motion.projectName)},
        {"platform", objectText(platform, 1)},
        {"boundary", objectText(boundary, 1)},
        {"planner", objectText(plannerSettings, 1)},
        {"total_time_s", number(motion.totalTime)},
        {"scene", sceneText},
        {"knots", lines(knotLines, 1)},
        {"holds", lines(holdLines, 1)},
        {"via_points_mm", lines(viaLines, 1)},
        {"pieces", objectText(pieces, 1)},
        {"samples", objectText(samples, 1)},
    };
    // A session lists its segments after the holds (a single script's file is unchanged).
    if (!segmentLines.empty())
        root.insert(root.begin() + 13, {"segments", lines(segmentLines, 1)});
    // samples.data is the last value of the file, samples.sha256 the last checksum before it.
    const QByteArray text = objectText(root, 0) + "\n";
    const qsizetype data = text.lastIndexOf(dataMarker);
    const qsizetype sha = text.lastIndexOf(kShaPlaceholder, data);

    ChunkedWriter writer(out);
    writer.append(text.left(data));
    const qint64 shaOffset = writer.position() - (data - sha);
    writer.append(std::string_view("[\n"));
    detail::Sha256 hash;
    const QByteArray rowPad = pad(3);
    const bool written = forEachSampleLine(motion, cancel, [&](const SampleLine &line, bool last) {
        addLine(hash, line.values());
        writer.append(rowPad);
        writer.append('[');
        writer.append(line.values());
        writer.append(last ? std::string_view("]\n") : std::string_view("],\n"));
        return writer.ok();
    });
    writer.append(pad(2) + "]");
    writer.append(text.mid(data + dataMarker.size()));
    const QByteArray hex = hash.hex();
    if (!written || !writer.patch(shaOffset, hex))
        return false;
    if (sha256)
        *sha256 = QString::fromLatin1(hex);
    return true;
}

QByteArray serializeMotion(const Motion &motion, const QString &motionPath)
{
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    writeMotion(buffer, motion, motionPath);
    return buffer.data();
}

bool writeMotionCsv(QIODevice &out, const Motion &motion, const QString &csvPath, QString *sha256,
                    const std::atomic<bool> *cancel)
{
    const planner::Limits &limits = motion.platform.limits;
    QByteArray h;
    auto header = [&h](const char *key, const QByteArray &value) {
        h += QByteArray("# ") + key + ": " + value + '\n';
    };
    header("format", kMotionCsvFormat);
    header("version", QByteArray::number(kMotionFormatVersion));
    header("writer", headerText(motion.writerProgram + QLatin1Char(' ') + motion.writerVersion));
    header("created_utc", utcText(motion.createdUtc));
    header("project_name", headerText(motion.projectName));
    header("columns", "t_s,L1_mm,L2_mm,L3_mm,L4_mm,L5_mm,L6_mm");
    header("units", "time in s, cylinder lengths in mm, 6 decimals");
    header("rate_hz", number(motion.rateHz));
    header("samples", QByteArray::number(qint64(sampleCount(motion.totalTime, motion.rateHz))));
    header("total_time_s", number(motion.totalTime));
    header("stroke_mm", csvList(std::array<double, 2>{limits.strokeMin, limits.strokeMax}));
    header("velocity_limit_mm_s", csvList(limits.velocity));
    header("acceleration_limit_mm_s2", csvList(limits.acceleration));
    header("limit_use_percent", number(motion.platform.limitUsePercent));
    if (motion.scene) {
        header("scene", headerText(relativeScenePath(*motion.scene, csvPath)));
        header("scene_sha256", motion.scene->sha256.toLatin1());
        header("platform_node", headerText(motion.scene->platformNode));
        for (const MotionCue &cue : motion.scene->cues) {
            header("cue",
                   headerText(QStringLiteral("%1; via point %2; %3 s; node %4")
                                  .arg(cue.name,
                                       cue.viaPoint > 0 ? QString::number(cue.viaPoint)
                                                        : QStringLiteral("-"),
                                       QString::fromLatin1(number(cue.time)),
                                       cue.node.isEmpty() ? QStringLiteral("-") : cue.node)));
        }
    } else {
        header("scene", "none");
    }
    // The checksum of the data lines, filled in when they are written.
    header("sha256", kShaPlaceholder);

    ChunkedWriter writer(out);
    writer.append(h);
    const qint64 shaOffset = writer.position() - kShaPlaceholder.size() - 1;
    detail::Sha256 csvHash, hash;
    const bool written = forEachSampleLine(motion, cancel, [&](const SampleLine &line, bool) {
        addLine(hash, line.values());
        addLine(csvHash, line.csvValues());
        writer.append(line.csvValues());
        writer.append('\n');
        return writer.ok();
    });
    if (!written || !writer.patch(shaOffset, csvHash.hex()))
        return false;
    if (sha256)
        *sha256 = QString::fromLatin1(hash.hex());
    return true;
}

QByteArray serializeMotionCsv(const Motion &motion, const QString &csvPath)
{
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    writeMotionCsv(buffer, motion, csvPath);
    return buffer.data();
}

} // namespace bs
