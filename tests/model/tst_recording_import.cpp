// A recording becomes a project (issue 13, model/recording_import.h): synthetic recordings built
// here whose centre of gravity moves by a known amount give exactly the expected via points, a
// huge motion is clamped into the stroke and says where, the imported project plans feasibly
// through the one pipeline, exports and verifies, and re-opens equal; settings out of range fail
// naming the setting and the value.
#include "model/motion_verify.h"
#include "model/pipeline.h"
#include "model/recording_import.h"
#include "planner/verify.h"
#include "project_compare.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QtMath>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

using namespace bs;
using namespace Qt::StringLiterals;

namespace {

constexpr double kPi = std::numbers::pi;
//! [mm], [deg]: the import rounds via points to kImportDecimals = 6 decimals
constexpr double kTol = 1e-6;

//! A standing body in the platform's axes [mm]: hips 900 mm up and 200 mm apart, knees at
//! 500 mm, ankles at 80 mm, the left knee 20 mm forward.
planner::BodyFrame standing()
{
    planner::BodyFrame frame;
    using J = planner::Joint;
    const auto set = [&frame](J joint, double x, double y, double z) {
        frame.joints[static_cast<std::size_t>(joint)] = Eigen::Vector3d(x, y, z);
    };
    set(J::LeftHip, 0, 100, 900);
    set(J::RightHip, 0, -100, 900);
    set(J::LeftKnee, 20, 100, 500);
    set(J::RightKnee, 0, -100, 500);
    set(J::LeftAnkle, 0, 100, 80);
    set(J::RightAnkle, 0, -100, 80);
    return frame;
}

//! A recording of `seconds` at `rateHz` from `t0`: the standing body moved as one by `shift(t)`
//! [mm] with the trunk tilted by `tilt(t)` (roll, pitch) [rad].
Recording bodyMovedAsOne(double t0, double rateHz, double seconds,
                         const std::function<Eigen::Vector3d(double)> &shift,
                         const std::function<std::pair<double, double>(double)> &tilt)
{
    Recording recording;
    recording.path = u"/recordings/sway.tsv"_s;
    recording.rateHz = rateHz;
    const int samples = static_cast<int>(std::lround(seconds * rateHz)) + 1;
    for (int k = 0; k < samples; ++k) {
        const double t = t0 + k / rateHz;
        planner::BodyFrame frame = standing();
        for (Eigen::Vector3d &joint : frame.joints)
            joint += shift(t);
        std::tie(frame.trunkRoll, frame.trunkPitch) = tilt(t);
        recording.time.push_back(t);
        recording.frames.push_back(frame);
    }
    return recording;
}

PlatformSpec gBalance()
{
    QString error;
    const auto spec = loadPreset(u"g-balance"_s, &error);
    if (!spec)
        qFatal("%s", qPrintable(error));
    return *spec;
}

QString rowText(const Row &row)
{
    QStringList cells;
    for (const double v : row)
        cells << QString::number(v, 'g', 12);
    return cells.join(u", "_s);
}

//! How far the pose of `row` puts its worst cylinder outside [min, max] [mm] (<= 0 inside).
double worstOutside(const Row &row, const planner::Geometry &geometry, double min, double max)
{
    double worst = -std::numeric_limits<double>::infinity();
    for (const double length : planner::legLengths(geometry, poseFromRow(row)))
        worst = std::max({worst, length - max, min - length});
    return worst;
}

//! A gentle sway, well inside the workspace: the centre of gravity 25 mm sideways and 12 mm
//! forwards at 0.1 and 0.07 Hz, the trunk 2 deg in roll and 1.5 deg in pitch.
Recording gentleSway(double seconds)
{
    return bodyMovedAsOne(
        0.0, 50.0, seconds,
        [](double t) {
            return Eigen::Vector3d(12 * std::sin(2 * kPi * 0.07 * t),
                                   25 * std::sin(2 * kPi * 0.1 * t), 0.0);
        },
        [](double t) {
            return std::pair{qDegreesToRadians(2.0) * std::sin(2 * kPi * 0.1 * t),
                             qDegreesToRadians(1.5) * std::sin(2 * kPi * 0.07 * t)};
        });
}

} // namespace

Q_DECLARE_METATYPE(bs::RecordingImportSettings)

class TestRecordingImport : public QObject
{
    Q_OBJECT

private slots:
    void bodyMovedAsOneGivesItsShift();
    void samplesBetweenSamplesByLinearInterpolation();
    void oneKneeMovesTheCentreByEq24And25();
    void partialLastIntervalIsDropped();
    void gapsGoIntoTheNotes();
    void provenanceIsRecorded();
    void hugeMotionIsClamped();
    void importedProjectPlansExportsAndVerifies();
    void savedProjectReopensEqual();
    void settingsOutOfRange_data();
    void settingsOutOfRange();
    void recordingsThatCannotBeImported();

private:
    QTemporaryDir m_dir;
};

void TestRecordingImport::bodyMovedAsOneGivesItsShift()
{
    // At 50 Hz every via point falls on a sample: via point i is the shift at t = i s less the
    // shift at 0, times the gain, whatever the weights (a body moving as one moves its centre of
    // gravity by as much), and the trunk tilt times the tilt gain.
    const auto shift = [](double t) {
        return Eigen::Vector3d(30 * std::sin(0.5 * t), -20 * t / 8, 5 * std::cos(t));
    };
    const auto tilt = [](double t) { return std::pair{0.01 * t, -0.02 * std::sin(t)}; };
    const Recording recording = bodyMovedAsOne(0.0, 50.0, 8.0, shift, tilt);
    RecordingImportSettings settings;
    settings.translationGain = 0.5;
    settings.tiltGain = 2.0;
    settings.weights.mu = {3, 1, 0.5, 2};
    QString error;
    const auto imported = importRecording(recording, gBalance(), settings, &error);
    QVERIFY2(imported, qPrintable(error));
    const Project &project = imported->project;
    QCOMPARE(project.viaPoints.size(), std::size_t(9)); // 0, 1, ..., 8 s
    QCOMPARE(project.space, ViaPointSpace::Workspace);
    for (int i = 0; i <= 8; ++i) {
        const Eigen::Vector3d d = 0.5 * (shift(i) - shift(0));
        const auto [roll, pitch] = tilt(i);
        const Row expected{
            d.x(), d.y(), d.z(), qRadiansToDegrees(2 * roll), qRadiansToDegrees(2 * pitch), 0};
        const Row &row = project.viaPoints[i];
        for (int c = 0; c < 6; ++c)
            QVERIFY2(std::abs(row[c] - expected[c]) < kTol,
                     qPrintable(u"via point %1: %2, expected %3"_s.arg(i + 1).arg(
                         rowText(row), rowText(expected))));
        QVERIFY(project.timing[i].pinned());
        QCOMPARE(project.timing[i].arrival, double(i));
        QCOMPARE(project.timing[i].hold, 0.0);
        QVERIFY(!project.timing[i].bounded());
    }
    QCOMPARE(project.timing.size(), project.viaPoints.size());
    QCOMPARE(project.policy.kind, planner::PolicyKind::Fixed);
    QCOMPARE(project.policy.totalTime, 8.0);
    QCOMPARE(project.boundary, planner::Boundary{}); // at rest at both ends
    QVERIFY(project.segments.empty());
    QVERIFY(imported->clamped.empty());
    QVERIFY2(imported->notes.isEmpty(), qPrintable(imported->notes.join(u" | "_s)));
    QCOMPARE(project.name, u"sway"_s);
    QCOMPARE(project.platform, gBalance());
}

void TestRecordingImport::samplesBetweenSamplesByLinearInterpolation()
{
    // 20 Hz from t = 0.013 s, via points every 0.33 s: each falls between two samples. The body
    // moves at a constant (3, -2, 1) mm/s, so linear interpolation is exact: via point i is
    // 0.33 i (3, -2, 1) mm. The roll grows at 0.01 rad/s; it is taken as it is, not from its
    // start: 0.01 (0.013 + 0.33 i) rad.
    const Recording recording = bodyMovedAsOne(
        0.013, 20.0, 2.0, [](double t) -> Eigen::Vector3d { return Eigen::Vector3d(3, -2, 1) * t; },
        [](double t) {
            return std::pair{0.01 * t, 0.0};
        });
    RecordingImportSettings settings;
    settings.intervalS = 0.33;
    QString error;
    const auto imported = importRecording(recording, gBalance(), settings, &error);
    QVERIFY2(imported, qPrintable(error));
    const Project &project = imported->project;
    // floor(2.0 / 0.33) = 6 whole intervals: 7 via points up to 1.98 s.
    QCOMPARE(project.viaPoints.size(), std::size_t(7));
    for (int i = 0; i < 7; ++i) {
        const Row expected{
            0.99 * i, -0.66 * i, 0.33 * i, qRadiansToDegrees(0.01 * (0.013 + 0.33 * i)), 0, 0};
        const Row &row = project.viaPoints[i];
        for (int c = 0; c < 6; ++c)
            QVERIFY2(std::abs(row[c] - expected[c]) < kTol,
                     qPrintable(u"via point %1: %2, expected %3"_s.arg(i + 1).arg(
                         rowText(row), rowText(expected))));
        QVERIFY(std::abs(project.timing[i].arrival - 0.33 * i) < 1e-12);
    }
    QVERIFY(std::abs(project.policy.totalTime - 1.98) < 1e-12);
}

void TestRecordingImport::oneKneeMovesTheCentreByEq24And25()
{
    // Only the left knee moves, 10 mm forwards over 1 s. By eq. (24) the left thigh's centre
    // moves 0.39 * 10 = 3.9 mm and the left calf's (1 - 0.42) * 10 = 5.8 mm; by eq. (25) with
    // the default weights (0.1416, 0.1416, 0.0433, 0.0433; sum 0.3698) the centre of gravity
    // moves (0.1416 * 3.9 + 0.0433 * 5.8) / 0.3698 = (0.55224 + 0.25114) / 0.3698 mm forwards.
    Recording recording;
    for (int k = 0; k <= 10; ++k) {
        planner::BodyFrame frame = standing();
        frame.joints[static_cast<std::size_t>(planner::Joint::LeftKnee)].x() += k;
        recording.time.push_back(0.1 * k);
        recording.frames.push_back(frame);
    }
    QString error;
    const auto imported = importRecording(recording, gBalance(), {}, &error);
    QVERIFY2(imported, qPrintable(error));
    QCOMPARE(imported->project.viaPoints.size(), std::size_t(2));
    const Row &row = imported->project.viaPoints[1];
    const double expected = (0.55224 + 0.25114) / 0.3698; // 2.1725 mm
    QVERIFY2(std::abs(row[0] - expected) < kTol, qPrintable(rowText(row)));
    QVERIFY(std::abs(row[0] - 2.1725) < 1e-4);
    QVERIFY(std::abs(row[1]) < kTol && std::abs(row[2]) < kTol);
    // A recording built in code has no file: the project is named for what it is.
    QVERIFY(!imported->project.name.isEmpty());
}

void TestRecordingImport::partialLastIntervalIsDropped()
{
    // 10.5 s at 1 s: via points at 0, 1, ..., 10 s; the last 0.5 s are dropped and the notes say
    // so. 10 s at 0.1 s keeps all 100 intervals (10 / 0.1 must not round down to 99).
    const auto still = [](double) -> Eigen::Vector3d { return Eigen::Vector3d::Zero(); };
    const auto upright = [](double) { return std::pair{0.0, 0.0}; };
    QString error;
    auto imported =
        importRecording(bodyMovedAsOne(0, 50, 10.5, still, upright), gBalance(), {}, &error);
    QVERIFY2(imported, qPrintable(error));
    QCOMPARE(imported->project.viaPoints.size(), std::size_t(11));
    QCOMPARE(imported->project.policy.totalTime, 10.0);
    QCOMPARE(imported->notes.size(), 1);
    QVERIFY2(imported->notes[0].contains(u"0.500 s"_s) && imported->notes[0].contains(u"10.000"_s),
             qPrintable(imported->notes[0]));

    RecordingImportSettings fine;
    fine.intervalS = 0.1;
    imported =
        importRecording(bodyMovedAsOne(0, 50, 10.0, still, upright), gBalance(), fine, &error);
    QVERIFY2(imported, qPrintable(error));
    QCOMPARE(imported->project.viaPoints.size(), std::size_t(101));
    QVERIFY(std::abs(imported->project.policy.totalTime - 10.0) < 1e-12);
    QVERIFY2(imported->notes.isEmpty(), qPrintable(imported->notes.join(u" | "_s)));
}

void TestRecordingImport::gapsGoIntoTheNotes()
{
    Recording recording = gentleSway(5.0);
    RecordingGap gap;
    gap.from = 1.2;
    gap.to = 1.32;
    gap.firstLine = 64;
    gap.lastLine = 68;
    gap.frames = 5;
    gap.reason = u"NaN in LKnee.PosY"_s;
    recording.gaps.push_back(gap);
    QString error;
    const auto imported = importRecording(recording, gBalance(), {}, &error);
    QVERIFY2(imported, qPrintable(error));
    QCOMPARE(imported->notes.size(), 1);
    const QString &note = imported->notes[0];
    for (const QString &part :
         {u"64"_s, u"68"_s, u"5"_s, u"1.200"_s, u"1.320"_s, u"NaN in LKnee.PosY"_s})
        QVERIFY2(note.contains(part), qPrintable(note));
}

void TestRecordingImport::provenanceIsRecorded()
{
    RecordingImportSettings settings;
    settings.intervalS = 0.5;
    settings.fractions = planner::kDeLevaFractions;
    settings.weights.mu = {1, 2, 3, 4};
    settings.translationGain = 1.5;
    settings.tiltGain = 0.25;
    QString error;
    const auto imported = importRecording(gentleSway(3.0), gBalance(), settings, &error);
    QVERIFY2(imported, qPrintable(error));
    const QJsonObject extra = imported->project.extra;
    QCOMPARE(extra.keys(), QStringList{u"recording_import"_s});
    const QJsonObject p = extra[u"recording_import"_s].toObject();
    QCOMPARE(p[u"recording"_s].toString(), u"/recordings/sway.tsv"_s);
    QCOMPARE(p[u"interval_s"_s].toDouble(), 0.5);
    QCOMPARE(p[u"thigh_fraction"_s].toDouble(), 0.4095);
    QCOMPARE(p[u"calf_fraction"_s].toDouble(), 0.4459);
    QCOMPARE(p[u"translation_gain"_s].toDouble(), 1.5);
    QCOMPARE(p[u"tilt_gain"_s].toDouble(), 0.25);
    const QJsonObject w = p[u"weights"_s].toObject();
    QCOMPARE(w[u"left_thigh"_s].toDouble(), 1.0);
    QCOMPARE(w[u"right_thigh"_s].toDouble(), 2.0);
    QCOMPARE(w[u"left_calf"_s].toDouble(), 3.0);
    QCOMPARE(w[u"right_calf"_s].toDouble(), 4.0);
    QCOMPARE(p.size(), 7);
}

void TestRecordingImport::hugeMotionIsClamped()
{
    // The centre of gravity swings 400 mm sideways and the trunk 25 deg: far beyond the stroke
    // at the swing's ends, within it near the middle.
    const auto shift = [](double t) {
        return Eigen::Vector3d(0, 400 * std::sin(2 * kPi * t / 8), 0);
    };
    const auto tilt = [](double t) {
        return std::pair{qDegreesToRadians(25.0) * std::sin(2 * kPi * t / 8), 0.0};
    };
    const Recording recording = bodyMovedAsOne(0, 50, 16, shift, tilt);
    const PlatformSpec platform = gBalance();
    QString error;
    const auto imported = importRecording(recording, platform, {}, &error);
    QVERIFY2(imported, qPrintable(error));
    const Project &project = imported->project;
    QCOMPARE(project.viaPoints.size(), std::size_t(17));
    const double min = platform.limits.strokeMin;
    const double max = platform.limits.strokeMax;
    std::vector<int> clampedRows;
    for (const ClampedViaPoint &c : imported->clamped)
        clampedRows.push_back(c.viaPoint - 1);
    // Via points at 0, 4, 8, 12, 16 s are at home; the others 283 mm (sin 45 deg) or more away.
    QVERIFY2(clampedRows.size() >= 8 && clampedRows.size() <= 12,
             qPrintable(QString::number(clampedRows.size())));
    for (int i = 0; i < 17; ++i) {
        const Eigen::Vector3d d = shift(i) - shift(0);
        const Row wanted{d.x(), d.y(), d.z(), qRadiansToDegrees(tilt(i).first), 0, 0};
        const Row &row = project.viaPoints[i];
        const auto clamp = std::find(clampedRows.begin(), clampedRows.end(), i);
        if (clamp == clampedRows.end()) {
            // Untouched, and reachable as it was.
            for (int c = 0; c < 6; ++c)
                QVERIFY2(std::abs(row[c] - wanted[c]) < kTol,
                         qPrintable(u"via point %1: %2, wanted %3"_s.arg(i + 1).arg(
                             rowText(row), rowText(wanted))));
            QVERIFY(worstOutside(row, platform.geometry, min, max) <= 0);
            continue;
        }
        // Within the stroke with the margin, and as far out as it may be: 1e-5 more of the
        // wanted motion would cross the margin.
        const ClampedViaPoint &c = imported->clamped[clamp - clampedRows.begin()];
        QVERIFY2(worstOutside(row, platform.geometry, min + kImportStrokeMarginMm,
                              max - kImportStrokeMarginMm) <= 1e-5,
                 qPrintable(u"via point %1: %2"_s.arg(i + 1).arg(rowText(row))));
        QVERIFY(worstOutside(wanted, platform.geometry, min, max) > 0); // it had to be clamped
        QVERIFY(c.scale > 0.0 && c.scale < 1.0);
        Row further = wanted;
        for (double &v : further)
            v *= c.scale + 1e-5;
        QVERIFY2(worstOutside(further, platform.geometry, min + kImportStrokeMarginMm,
                              max - kImportStrokeMarginMm) > 0,
                 qPrintable(u"via point %1 could keep more than %2"_s.arg(i + 1).arg(c.scale)));
        for (int k = 0; k < 6; ++k)
            QVERIFY(std::abs(row[k] - c.scale * wanted[k]) < kTol);
        QCOMPARE(c.time, double(i));
        QVERIFY(std::abs(c.shiftMm - (1 - c.scale) * d.norm()) < 1e-9);
        QVERIFY(std::abs(c.tiltDeg - (1 - c.scale) * std::abs(wanted[3])) < 1e-9);
        // The notes name the via point, its time and the share kept.
        const QString name = u"Via point %1 at %2 s"_s.arg(i + 1).arg(double(i), 0, 'f', 3);
        const auto note = std::find_if(imported->notes.begin(), imported->notes.end(),
                                       [&](const QString &n) { return n.startsWith(name); });
        QVERIFY2(note != imported->notes.end(), qPrintable(imported->notes.join(u" | "_s)));
        QVERIFY2(note->contains(QString::number(100 * c.scale, 'f', 1) + u" %"_s),
                 qPrintable(*note));
    }
    QCOMPARE(imported->notes.size(), int(imported->clamped.size()));
}

void TestRecordingImport::importedProjectPlansExportsAndVerifies()
{
    QString error;
    const auto imported = importRecording(gentleSway(20.0), gBalance(), {}, &error);
    QVERIFY2(imported, qPrintable(error));
    const QString path = m_dir.filePath(u"imported.json"_s);
    QVERIFY2(saveProject(imported->project, path, &error), qPrintable(error));

    const PlannedProject planned = loadAndPlan({path, {}, {}, {}});
    QCOMPARE(planned.failure, PlannedProject::Failure::None);
    QVERIFY2(planned.result.status == planner::PlanStatus::Ok, planned.result.message.c_str());
    QCOMPARE(planned.result.arrivalTimes.size(), std::size_t(21));
    for (std::size_t i = 0; i < planned.result.arrivalTimes.size(); ++i)
        QVERIFY(std::abs(planned.result.arrivalTimes[i] - double(i)) < 1e-9);
    QVERIFY(std::abs(planned.result.totalTime - 20.0) < 1e-9);
    const planner::Verification check = planner::verify(planned.result.spline, planned.input);
    QVERIFY2(check.ok, qPrintable(QString::number(check.violations.size())));

    ExportRequest request;
    request.project = planned.project;
    request.projectPath = path;
    request.input = std::make_shared<const planner::PlanInput>(planned.input);
    request.result = std::make_shared<const planner::PlanResult>(planned.result);
    const QString out = m_dir.filePath(u"imported.motion.json"_s);
    request.target = {out, ExportFormat::Motion, {}};
    const ExportResult written = exportPlan(request);
    QVERIFY2(written.ok, qPrintable(written.message));
    const MotionCheck motion = verifyMotionFile(out);
    QVERIFY2(motion.ok, qPrintable(motion.message));
    QVERIFY(std::abs(motion.totalTime - 20.0) < 1e-6);
}

void TestRecordingImport::savedProjectReopensEqual()
{
    RecordingImportSettings settings;
    settings.intervalS = 0.7;
    settings.weights.mu = {0.3, 0.1, 0.07, 0.011};
    settings.tiltGain = 1.3;
    QString error;
    const auto imported = importRecording(gentleSway(9.0), gBalance(), settings, &error);
    QVERIFY2(imported, qPrintable(error));
    const QByteArray text = serializeProject(imported->project);
    const auto reopened = parseProject(text, u"imported.json"_s, &error);
    QVERIFY2(reopened, qPrintable(error));
    const QString difference = test::firstDifference(imported->project, *reopened);
    QVERIFY2(difference.isEmpty(), qPrintable(difference));
    QCOMPARE(reopened->timing, imported->project.timing);
    QVERIFY(text.contains("\"recording_import\""));
    // Rounded to 6 decimals: no 11.756000000000004 in the file.
    const QByteArray rows = text.mid(text.indexOf("\"via_points\""));
    const QRegularExpression noise(u"\\d\\.\\d{7,}"_s);
    const QRegularExpressionMatch match =
        noise.match(QString::fromUtf8(rows.left(rows.indexOf("\"via_point_timing\""))));
    QVERIFY2(!match.hasMatch(), qPrintable(match.captured()));
    QCOMPARE(serializeProject(*reopened), text);
}

void TestRecordingImport::settingsOutOfRange_data()
{
    QTest::addColumn<RecordingImportSettings>("settings");
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("value");
    const auto with = [](const std::function<void(RecordingImportSettings &)> &change) {
        RecordingImportSettings s;
        change(s);
        return s;
    };
    const double nan = std::numeric_limits<double>::quiet_NaN();
    QTest::newRow("interval 0") << with([](auto &s) { s.intervalS = 0; }) << u"interval_s"_s
                                << u"got 0"_s;
    QTest::newRow("interval 0.04")
        << with([](auto &s) { s.intervalS = 0.04; }) << u"interval_s"_s << u"0.04"_s;
    QTest::newRow("interval 61") << with([](auto &s) { s.intervalS = 61; }) << u"interval_s"_s
                                 << u"61"_s;
    QTest::newRow("interval nan") << with([nan](auto &s) { s.intervalS = nan; }) << u"interval_s"_s
                                  << u"nan"_s;
    QTest::newRow("thigh 0") << with([](auto &s) { s.fractions.thigh = 0; }) << u"thigh_fraction"_s
                             << u"got 0"_s;
    QTest::newRow("thigh 1") << with([](auto &s) { s.fractions.thigh = 1; }) << u"thigh_fraction"_s
                             << u"got 1"_s;
    QTest::newRow("calf 1.2") << with([](auto &s) { s.fractions.calf = 1.2; }) << u"calf_fraction"_s
                              << u"1.2"_s;
    QTest::newRow("calf -0.4") << with([](auto &s) { s.fractions.calf = -0.4; })
                               << u"calf_fraction"_s << u"-0.4"_s;
    QTest::newRow("weights 0") << with([](auto &s) {
        s.weights.mu = {0, 0, 0, 0};
    }) << u"weights"_s << u"0, 0, 0, 0"_s;
    QTest::newRow("weight -1") << with([](auto &s) {
        s.weights.mu = {1, 1, -1, 1};
    }) << u"weights"_s << u"1, 1, -1, 1"_s;
    QTest::newRow("gain -0.1") << with([](auto &s) { s.translationGain = -0.1; })
                               << u"translation_gain"_s << u"-0.1"_s;
    QTest::newRow("gain 10.5") << with([](auto &s) { s.translationGain = 10.5; })
                               << u"translation_gain"_s << u"10.5"_s;
    QTest::newRow("tilt gain 11") << with([](auto &s) { s.tiltGain = 11; }) << u"tilt_gain"_s
                                  << u"11"_s;
    QTest::newRow("tilt gain nan")
        << with([nan](auto &s) { s.tiltGain = nan; }) << u"tilt_gain"_s << u"nan"_s;
}

void TestRecordingImport::settingsOutOfRange()
{
    QFETCH(RecordingImportSettings, settings);
    QFETCH(QString, name);
    QFETCH(QString, value);
    QString error;
    QVERIFY(!importRecording(gentleSway(5.0), gBalance(), settings, &error));
    QVERIFY2(error.contains(name) && error.contains(value), qPrintable(error));
    // The bounds themselves are accepted.
    for (const double interval : {kImportMinIntervalS, kImportMaxIntervalS / 20})
        for (const double gain : {0.0, kImportMaxGain}) {
            RecordingImportSettings edge;
            edge.intervalS = interval;
            edge.translationGain = gain / 100; // within the stroke
            edge.tiltGain = gain / 100;
            QVERIFY2(importRecording(gentleSway(5.0), gBalance(), edge, &error), qPrintable(error));
        }
}

void TestRecordingImport::recordingsThatCannotBeImported()
{
    QString error;
    // Shorter than one interval.
    RecordingImportSettings settings;
    settings.intervalS = 2.0;
    QVERIFY(!importRecording(gentleSway(1.5), gBalance(), settings, &error));
    QVERIFY2(error.contains(u"sway.tsv"_s) && error.contains(u"1.5 s"_s) &&
                 error.contains(u"2 s"_s),
             qPrintable(error));
    // A single sample.
    Recording one = gentleSway(1.0);
    one.time.resize(1);
    one.frames.resize(1);
    QVERIFY(!importRecording(one, gBalance(), {}, &error));
    QVERIFY2(error.contains(u"sway.tsv"_s), qPrintable(error));
    // Time going backwards (a recording built in code, not by the reader).
    Recording backwards = gentleSway(3.0);
    backwards.time[10] = backwards.time[8];
    QVERIFY(!importRecording(backwards, gBalance(), {}, &error));
    QVERIFY2(error.contains(u"sample 11"_s), qPrintable(error));
    // A joint that is not a number.
    Recording broken = gentleSway(3.0);
    broken.frames[50].joints[0].x() = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(!importRecording(broken, gBalance(), {}, &error));
    QVERIFY2(error.contains(u"1 s"_s), qPrintable(error));
}

QTEST_GUILESS_MAIN(TestRecordingImport)
#include "tst_recording_import.moc"
