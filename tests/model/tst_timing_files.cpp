// The timing of issue 9 in the files: via_point_timing, limit_use_percent and cues at a time in
// the project file (round trips, every error naming the file, the field and the value, the
// version written), the planning limits of toPlanInput, the wording of the timing's input errors
// and unmet pins, and holds in the motion file: written as constant pieces, checked by --verify's
// independent verifier, which names a hold that a tampered sample or piece breaks.
#include "model/gltf_export.h"
#include "model/messages.h"
#include "model/motion_file.h"
#include "model/motion_verify.h"
#include "model/project.h"
#include "plan_example.h"
#include "planner/plan.h"
#include "planner/spline.h"
#include "test_files.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>

using namespace bs;
using namespace bs::test;

namespace {

const QString kSource = QStringLiteral("p.json");

//! The paper's Table 3 project (6 joint via points) as JSON, to add timing keys to.
QJsonObject paperJson()
{
    return QJsonDocument::fromJson(readAll(example(QStringLiteral("paper-table3.json")))).object();
}

QByteArray text(const QJsonObject &object)
{
    return QJsonDocument(object).toJson();
}

//! `object` with `value` at `path` (objects created on the way; Undefined removes the key).
QJsonObject with(QJsonObject object, const QStringList &path, const QJsonValue &value)
{
    if (path.size() == 1) {
        if (value.isUndefined())
            object.remove(path.front());
        else
            object[path.front()] = value;
        return object;
    }
    object[path.front()] = with(object[path.front()].toObject(), path.mid(1), value);
    return object;
}

planner::ViaPointTiming pin(double arrival)
{
    planner::ViaPointTiming t;
    t.arrival = arrival;
    return t;
}

//! The paper project with a pin, a hold, interval bounds, a margin and a scene with two cues.
Project timedProject()
{
    QString error;
    std::optional<Project> project = parseProject(text(paperJson()), kSource, &error);
    if (!project)
        qFatal("%s", qPrintable(error));
    project->timing.assign(project->viaPoints.size(), {});
    project->timing[2] = pin(4.0);
    project->timing[4].hold = 2.5;
    project->timing[1].minInterval = 0.5;
    project->timing[1].maxInterval = 3.0;
    project->platform.limitUsePercent = 90.0;
    SceneLink scene;
    scene.file = QStringLiteral("../scenes/surf.gltf");
    scene.platformNode = QStringLiteral("surfboard");
    SceneCue onVia;
    onVia.name = QStringLiteral("wave rises");
    onVia.viaPoint = 2;
    onVia.node = QStringLiteral("wave_crest");
    SceneCue atTime;
    atTime.name = QStringLiteral("gull cries");
    atTime.viaPoint = 0;
    atTime.time = 9.5;
    scene.cues = {onVia, atTime};
    project->scene = scene;
    return *project;
}

//! Until the timing planner is merged, plan() ignores the timing: a held input gets no holds.
bool plannerHonoursTiming()
{
    const QString path = example(QStringLiteral("surf-sync.json"));
    QString error;
    const auto project = loadProject(path, &error);
    const auto input = project ? toPlanInput(*project, path, &error) : std::nullopt;
    return input && !planner::plan(*input).holds.empty();
}

int writtenVersion(const QByteArray &json)
{
    return QJsonDocument::fromJson(json).object().value(QLatin1String("version")).toInt();
}

//! A held motion built without the planner: the paper's via points in two rest-to-rest moves
//! (via points 1-3 and 3-6, each a spline of section 3 with its own two virtual knots) joined at
//! via point 3 by a hold of `hold` seconds; samples at `rate`.
Motion heldMotion(double hold, double rate = kDefaultSampleRateHz)
{
    Exported e = planExample(QStringLiteral("paper-table3.json"), rate);
    Motion motion = *e.motion;
    const std::vector<planner::CylinderValues> &via = e.input.viaPoints;
    const std::vector<planner::CylinderValues> first(via.begin(), via.begin() + 3);
    const std::vector<planner::CylinderValues> second(via.begin() + 2, via.end());
    const planner::Boundary rest;
    const auto a = planner::buildSpline(
        first, planner::midpointKnotIntervals(std::vector<double>(2, 2.0)), rest);
    const auto b = planner::buildSpline(
        second, planner::midpointKnotIntervals(std::vector<double>(3, 2.0)), rest);
    if (!a || !b)
        qFatal("the test's moves cannot be built");
    std::vector<double> knots = a->knots();
    const double departure = knots.back() + hold;
    for (double t : b->knots())
        knots.push_back(departure + t);
    std::array<std::vector<double>, planner::kCylinders> q, m;
    for (int j = 0; j < planner::kCylinders; ++j) {
        q[j] = a->positions(j);
        m[j] = a->accelerations(j);
        q[j].insert(q[j].end(), b->positions(j).begin(), b->positions(j).end());
        m[j].insert(m[j].end(), b->accelerations(j).begin(), b->accelerations(j).end());
        // The hold's two knots: exactly the via point, exactly at rest.
        const std::size_t arrival = a->knots().size() - 1;
        q[j][arrival] = q[j][arrival + 1] = via[2][j];
        m[j][arrival] = m[j][arrival + 1] = 0.0;
    }
    // Move 1: via 0, virtual, via 1, virtual, via 2; move 2: via 2, virtual, 3, 4, virtual, 5.
    const std::vector<int> viaOfKnot{0, -1, 1, -1, 2, 2, -1, 3, 4, -1, 5};
    motion.spline = planner::JointSpline(knots, q, m, viaOfKnot);
    motion.totalTime = motion.spline.totalTime();
    // The project's cues fire on the new arrivals (after the hold, they are later).
    if (motion.scene)
        for (MotionCue &cue : motion.scene->cues)
            cue.time = motion.spline.arrivalTimes()[std::size_t(cue.viaPoint - 1)];
    return motion;
}

//! A motion file with one sample value changed and its checksum recomputed (a writer that lies):
//! value `column` (0 = time) of the first sample at or after `time`.
QByteArray withSampleChanged(const QByteArray &json, double time, int column, double value)
{
    QJsonObject root = QJsonDocument::fromJson(json).object();
    QJsonObject samples = root.value(QLatin1String("samples")).toObject();
    QJsonArray data = samples.value(QLatin1String("data")).toArray();
    QByteArray canonical;
    bool changed = false;
    for (qsizetype k = 0; k < data.size(); ++k) {
        QJsonArray row = data[k].toArray();
        if (!changed && row[0].toDouble() >= time) {
            row[column] = value;
            data[k] = row;
            changed = true;
        }
        std::vector<double> values;
        for (const QJsonValue &v : row)
            values.push_back(v.toDouble());
        canonical += canonicalSampleLine(values);
    }
    samples[QLatin1String("data")] = data;
    samples[QLatin1String("sha256")] = QString::fromLatin1(
        QCryptographicHash::hash(canonical, QCryptographicHash::Sha256).toHex());
    root[QLatin1String("samples")] = samples;
    return QJsonDocument(root).toJson();
}

MotionCheck verifyText(const QTemporaryDir &dir, const QString &name, const QByteArray &data)
{
    const QString path = dir.filePath(name);
    writeAll(path, data);
    return verifyMotionFile(path);
}

} // namespace

class TestTimingFiles : public QObject
{
    Q_OBJECT
private slots:
    void timingRoundTrips();
    void writerWritesOnlyWhatSaysSomething();
    void versionTwoOnlyForTheNewKeys_data();
    void versionTwoOnlyForTheNewKeys();
    void versionOneFilesStillRead();
    void timingFromTheFile();
    void badTimingIsNamed_data();
    void badTimingIsNamed();
    void nothingSavedFailsToLoad();
    void exampleIsAsTheWriterWritesIt();
    void planningLimitsKeepTheMargin();
    void plannerTimingErrorsSurfaceInToPlanInput();
    void timingErrorsAreWorded_data();
    void timingErrorsAreWorded();
    void unmetPinsAreWorded();
    void holdsAreWrittenAsConstantPieces();
    void verifyNamesATamperedHoldSample();
    void verifyNamesATamperedHoldPiece();
    void verifyChecksTheHoldsList();
    void csvAndGltfKeepWorkingWithHolds();
    void marginIsVerified();
    void cueAtATimeKeepsItsTime();
    void cueOutsideTheMotionIsRefused();
    void plannedHoldsAndPinsExport();
    void holdsAtTheEndsExportAFileThatVerifies();
};

void TestTimingFiles::timingRoundTrips()
{
    const Project project = timedProject();
    const QByteArray once = serializeProject(project);
    QString error;
    const std::optional<Project> loaded = parseProject(once, kSource, &error);
    QVERIFY2(loaded, qPrintable(error));
    QCOMPARE(loaded->timing.size(), project.viaPoints.size());
    QVERIFY(loaded->timing == project.timing);
    QCOMPARE(loaded->platform.limitUsePercent, 90.0);
    QVERIFY(loaded->platform == project.platform);
    QVERIFY(loaded->scene == project.scene);
    QVERIFY(loaded->scene->cues[1].time.has_value());
    QCOMPARE(*loaded->scene->cues[1].time, 9.5);
    QCOMPARE(loaded->scene->cues[1].viaPoint, 0);
    QCOMPARE(serializeProject(*loaded), once); // save -> load -> save: the same bytes
    QCOMPARE(writtenVersion(once), 2);
}

void TestTimingFiles::writerWritesOnlyWhatSaysSomething()
{
    const QByteArray json = serializeProject(timedProject());
    // One entry per line, only the keys that differ from free, in via-point order.
    QVERIFY2(json.contains("    \"via_point_timing\": [\n"
                           "        {\"via_point\": 2, \"min_interval_s\": 0.5, "
                           "\"max_interval_s\": 3},\n"
                           "        {\"via_point\": 3, \"arrival_s\": 4},\n"
                           "        {\"via_point\": 5, \"hold_s\": 2.5}\n"
                           "    ],\n"),
             json.constData());
    QVERIFY(json.contains("\"limit_use_percent\": 90"));
    QVERIFY(json.contains("{\"name\": \"gull cries\", \"time_s\": 9.5}"));

    // A timing that says nothing is not written, and reads back as none.
    Project free = timedProject();
    free.timing.assign(free.viaPoints.size(), {});
    const QByteArray plain = serializeProject(free);
    QVERIFY(!plain.contains("via_point_timing"));
    QString error;
    const auto loaded = parseProject(plain, kSource, &error);
    QVERIFY2(loaded, qPrintable(error));
    QVERIFY(loaded->timing.empty());
}

void TestTimingFiles::versionTwoOnlyForTheNewKeys_data()
{
    QTest::addColumn<int>("feature");
    QTest::addColumn<int>("version");
    QTest::newRow("none") << 0 << 1;
    QTest::newRow("timing") << 1 << 2;
    QTest::newRow("margin") << 2 << 2;
    QTest::newRow("cue at a time") << 3 << 2;
}

void TestTimingFiles::versionTwoOnlyForTheNewKeys()
{
    QFETCH(int, feature);
    QFETCH(int, version);
    Project project = timedProject();
    project.timing.clear();
    project.platform.limitUsePercent = 100.0;
    project.scene->cues.pop_back();
    if (feature == 1)
        project.timing = {pin(0.0), {}, {}, {}, {}, {}};
    if (feature == 1)
        project.timing[3].hold = 1.0;
    if (feature == 2)
        project.platform.limitUsePercent = 95.0;
    if (feature == 3)
        project.scene = timedProject().scene;
    const QByteArray json = serializeProject(project);
    QCOMPARE(writtenVersion(json), version);
    QString error;
    QVERIFY2(parseProject(json, kSource, &error), qPrintable(error));
}

void TestTimingFiles::versionOneFilesStillRead()
{
    // Every bundled version-1 example reads, and has no timing.
    for (const char *file :
         {"paper-table2.json", "paper-table3.json", "surf-waves.json", "earthquake-room.json"}) {
        QString error;
        const auto project = loadProject(example(QLatin1String(file)), &error);
        QVERIFY2(project, qPrintable(error));
        QVERIFY(project->timing.empty());
        QCOMPARE(project->platform.limitUsePercent, 100.0);
    }
}

void TestTimingFiles::timingFromTheFile()
{
    // The example: several keys in one entry, entries in any order.
    const QJsonArray timing{
        QJsonObject{{"via_point", 3}, {"arrival_s", 4.0}},
        QJsonObject{{"via_point", 5}, {"hold_s", 2.5}},
        QJsonObject{{"via_point", 2}, {"min_interval_s", 0.5}, {"max_interval_s", 3.0}}};
    QJsonObject json = with(paperJson(), {"via_point_timing"}, timing);
    json = with(json, {"platform", "limit_use_percent"}, 90);
    QString error;
    const auto project = parseProject(text(json), kSource, &error);
    QVERIFY2(project, qPrintable(error));
    QCOMPARE(project->timing.size(), std::size_t(6));
    QCOMPARE(project->timing[2].arrival, 4.0);
    QCOMPARE(project->timing[4].hold, 2.5);
    QCOMPARE(project->timing[1].minInterval, 0.5);
    QCOMPARE(project->timing[1].maxInterval, 3.0);
    for (std::size_t i : {0, 3, 5})
        QVERIFY(project->timing[i].isFree());
    QCOMPARE(project->platform.limitUsePercent, 90.0);

    // An empty list is no timing.
    const auto none =
        parseProject(text(with(paperJson(), {"via_point_timing"}, QJsonArray{})), kSource, &error);
    QVERIFY2(none, qPrintable(error));
    QVERIFY(none->timing.empty());
}

void TestTimingFiles::badTimingIsNamed_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("message");
    auto timing = [](const QJsonArray &entries) {
        return text(with(paperJson(), {"via_point_timing"}, entries));
    };
    const QJsonObject hold{{"via_point", 5}, {"hold_s", 2.5}};
    QTest::newRow("not a list") << text(with(paperJson(), {"via_point_timing"}, QJsonObject{}))
                                << "via_point_timing: must be a list such as [{\"via_point\": 3, "
                                   "\"arrival_s\": 4.0}], got {}";
    QTest::newRow("entry not an object")
        << timing({3}) << "via_point_timing[1]: must be an object, got 3";
    QTest::newRow("negative hold") << timing({hold, QJsonObject{{"via_point", 2}, {"hold_s", -1}}})
                                   << "via_point_timing[2].hold_s: must not be negative, got -1";
    QTest::newRow("arrival not a number")
        << timing({QJsonObject{{"via_point", 3}, {"arrival_s", "4 s"}}})
        << "via_point_timing[1].arrival_s: must be a number, got \"4 s\"";
    QTest::newRow("arrival absurd")
        << timing({QJsonObject{{"via_point", 3}, {"arrival_s", 1e6}}})
        << "via_point_timing[1].arrival_s: must be at most 100000 s, got 1000000";
    QTest::newRow("negative min interval")
        << timing({QJsonObject{{"via_point", 2}, {"min_interval_s", -0.5}}})
        << "via_point_timing[1].min_interval_s: must not be negative, got -0.5";
    QTest::newRow("zero max interval")
        << timing({QJsonObject{{"via_point", 2}, {"max_interval_s", 0}}})
        << "via_point_timing[1].max_interval_s: must be positive, got 0";
    QTest::newRow("via point out of range")
        << timing({QJsonObject{{"via_point", 9}, {"hold_s", 1}}})
        << "via_point_timing[1].via_point: must be a via point from 1 to 6, got 9";
    QTest::newRow("via point zero") << timing({QJsonObject{{"via_point", 0}, {"hold_s", 1}}})
                                    << "via_point_timing[1].via_point: must be a via point from "
                                       "1 to 6, got 0";
    QTest::newRow("via point fraction")
        << timing({QJsonObject{{"via_point", 2.5}, {"hold_s", 1}}})
        << "via_point_timing[1].via_point: must be a via point from 1 to 6, got 2.5";
    QTest::newRow("via point missing")
        << timing({QJsonObject{{"hold_s", 1}}})
        << "via_point_timing[1].via_point: a required key is missing";
    QTest::newRow("via point named twice")
        << timing({QJsonObject{{"via_point", 3}, {"arrival_s", 4}}, hold,
                   QJsonObject{{"via_point", 3}, {"hold_s", 1}}})
        << "via_point_timing[3].via_point: via point 3 is timed already by "
           "via_point_timing[1], got 3";
    QTest::newRow("unknown key")
        << timing({QJsonObject{{"via_point", 3}, {"hold", 1}}})
        << "via_point_timing[1].hold: unknown key; known keys here: via_point, arrival_s, "
           "hold_s, min_interval_s, max_interval_s";
    QTest::newRow("margin above 100")
        << text(with(paperJson(), {"platform", "limit_use_percent"}, 120))
        << "platform.limit_use_percent: must be at most 100 %, got 120";
    QTest::newRow("margin zero") << text(with(paperJson(), {"platform", "limit_use_percent"}, 0))
                                 << "platform.limit_use_percent: must be positive, got 0";
    QTest::newRow("margin as a fraction")
        << text(with(paperJson(), {"platform", "limit_use_percent"}, 0.9))
        << "platform.limit_use_percent: is a percentage from 1 to 100 (write 90 for 90 %), got 0.9";
    QTest::newRow("margin not a number")
        << text(with(paperJson(), {"platform", "limit_use_percent"}, "90%"))
        << "platform.limit_use_percent: must be a number, got \"90%\"";
    auto scene = [](const QJsonObject &cue) {
        return text(with(paperJson(), {"scene"},
                         QJsonObject{{"file", "s.gltf"},
                                     {"platform_node", "board"},
                                     {"cues", QJsonArray{cue}}}));
    };
    QTest::newRow("cue with both") << scene({{"name", "x"}, {"via_point", 2}, {"time_s", 3}})
                                   << "scene.cues, cue 1: a cue needs exactly one of via_point "
                                      "and time_s";
    QTest::newRow("cue with neither")
        << scene({{"name", "x"}})
        << "scene.cues, cue 1: a cue needs exactly one of via_point and time_s";
    QTest::newRow("cue at a negative time")
        << scene({{"name", "x"}, {"time_s", -1}})
        << "scene.cues, cue 1, time_s: must not be negative, got -1";
    QTest::newRow("cue time not a number")
        << scene({{"name", "x"}, {"time_s", "noon"}})
        << "scene.cues, cue 1, time_s: must be a number, got \"noon\"";
}

void TestTimingFiles::badTimingIsNamed()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, message);
    QString error;
    QVERIFY(!parseProject(json, kSource, &error));
    QCOMPARE(error, kSource + QStringLiteral(": ") + message);
}

void TestTimingFiles::nothingSavedFailsToLoad()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // Timing the planner will refuse (pins out of order) is still a project: it saves and loads,
    // so that the therapist can fix it in the window.
    Project unordered = timedProject();
    unordered.timing[1] = pin(5.0);
    const QString path = dir.filePath(QStringLiteral("unordered.json"));
    QString error;
    QVERIFY2(saveProject(unordered, path, &error), qPrintable(error));
    const auto loaded = loadProject(path, &error);
    QVERIFY2(loaded, qPrintable(error));
    QVERIFY(loaded->timing == unordered.timing);

    // Timing for a via point that does not exist would not load: it is not written at all.
    Project beyond = timedProject();
    beyond.timing.push_back(pin(20.0));
    const QString bad = dir.filePath(QStringLiteral("beyond.json"));
    QVERIFY(!saveProject(beyond, bad, &error));
    QVERIFY2(error.contains(QStringLiteral("via_point_timing[4].via_point")), qPrintable(error));
    QVERIFY(!QFile::exists(bad));
}

void TestTimingFiles::exampleIsAsTheWriterWritesIt()
{
    const QString path = example(QStringLiteral("surf-sync.json"));
    QString error;
    const auto project = loadProject(path, &error);
    QVERIFY2(project, qPrintable(error));
    QCOMPARE(serializeProject(*project), readAll(path));
    QVERIFY(project->timing[1].pinned() && project->timing[3].pinned());
    QVERIFY(project->timing[5].held());
    QCOMPARE(project->platform.limitUsePercent, 90.0);
    // The pins sit on the scene's cues.
    QCOMPARE(project->scene->cues[0].viaPoint, 2);
    QCOMPARE(project->scene->cues[1].viaPoint, 4);
    QVERIFY(project->scene->cues[2].time.has_value());
    QVERIFY2(toPlanInput(*project, path, &error), qPrintable(error));
}

void TestTimingFiles::planningLimitsKeepTheMargin()
{
    Project project = timedProject();
    project.timing.clear();
    QString error;
    const auto input = toPlanInput(project, kSource, &error);
    QVERIFY2(input, qPrintable(error));
    const planner::Limits &limits = project.platform.limits;
    for (int j = 0; j < planner::kCylinders; ++j) {
        QCOMPARE(input->limits.velocity[j], 0.9 * limits.velocity[j]);
        QCOMPARE(input->limits.acceleration[j], 0.9 * limits.acceleration[j]);
        QCOMPARE(input->limits.minSpeed[j], limits.minSpeed[j]); // not scaled
    }
    QCOMPARE(input->limits.strokeMin, limits.strokeMin); // not scaled
    QCOMPARE(input->limits.strokeMax, limits.strokeMax);

    // 100 % plans against the limits exactly; the timing is passed on as it is.
    Project full = timedProject();
    full.platform.limitUsePercent = 100.0;
    const planner::Limits same = planningLimits(full.platform);
    QVERIFY(same == full.platform.limits);
    full.timing = {pin(0.0), {}, {}, {}, {}, {}};
    full.timing[3].hold = 1.0;
    const auto timed = toPlanInput(full, kSource, &error);
    QVERIFY2(timed, qPrintable(error));
    QVERIFY(timed->timing == full.timing);

    // A plan with the margin keeps within it.
    const planner::PlanResult result = planner::plan(*input);
    QCOMPARE(result.status, planner::PlanStatus::Ok);
    for (int j = 0; j < planner::kCylinders; ++j) {
        QVERIFY(result.maxVelocity[j] <= 0.9 * limits.velocity[j] * (1 + 1e-9));
        QVERIFY(result.maxAcceleration[j] <= 0.9 * limits.acceleration[j] * (1 + 1e-9));
    }
}

void TestTimingFiles::plannerTimingErrorsSurfaceInToPlanInput()
{
    Project project = timedProject();
    project.timing.assign(project.viaPoints.size(), {});
    project.timing[1] = pin(3.0);
    project.timing[2] = pin(2.0);
    if (!plannerHonoursTiming())
        QSKIP("needs the timing planner");
    QString error;
    const auto input = toPlanInput(project, kSource, &error);
    QVERIFY(!input);
    QCOMPARE(error, QStringLiteral("p.json: via point 3 is pinned at 2 s, not after via point 2, "
                                   "which is pinned at 3 s"));
}

void TestTimingFiles::timingErrorsAreWorded_data()
{
    using C = planner::InputError;
    QTest::addColumn<int>("code");
    QTest::addColumn<int>("viaPoint");
    QTest::addColumn<int>("other");
    QTest::addColumn<int>("cylinder");
    QTest::addColumn<double>("value");
    QTest::addColumn<double>("limit");
    QTest::addColumn<QString>("message");
    QTest::newRow("count") << int(C::TimingCount) << 0 << 0 << 0 << 3.0 << 6.0
                           << "the timing has 3 entries for 6 via points: give one per via "
                              "point or none";
    QTest::newRow("arrival") << int(C::ArrivalNotValid) << 1 << 0 << 0 << 2.0 << 0.0
                             << "via point 1: an arrival time must be a finite, non-negative "
                                "number of seconds (0 on the first via point), got 2 s";
    QTest::newRow("order") << int(C::PinOrder) << 4 << 2 << 0 << 3.5 << 5.0
                           << "via point 4 is pinned at 3.5 s, not after via point 2, which is "
                              "pinned at 5 s";
    QTest::newRow("velocity bound")
        << int(C::PinBeforeVelocityBound) << 3 << 0 << 2 << 0.5 << 1.25
        << "via point 3 is pinned at 0.5 s, before 1.25 s, the earliest arrival cylinder 2 "
           "allows at its velocity limit (eq. (23))";
    // An import at 0.05 s: the pin and the bound agree to four digits (issue 14's note).
    QTest::newRow("velocity bound, close")
        << int(C::PinBeforeVelocityBound) << 562 << 0 << 3 << 28.05 << 28.0502
        << "via point 562 is pinned at 28.05 s, before 28.0502 s, the earliest arrival "
           "cylinder 3 allows at its velocity limit (eq. (23))";
    QTest::newRow("after T") << int(C::PinAfterTotalTime) << 5 << 0 << 0 << 9.0 << 8.0
                             << "via point 5 is pinned at 9 s, after the total time 8 s";
    QTest::newRow("equal") << int(C::PinOnEqual) << 2 << 0 << 0 << 0.0 << 0.0
                           << "via point 2: the equal policy does not optimise times, so it "
                              "takes no pinned arrival and no interval bounds; use the fixed "
                              "policy";
    QTest::newRow("hold") << int(C::HoldNotValid) << 3 << 0 << 0 << -1.0 << 0.0
                          << "via point 3: a hold must be a finite, non-negative number of "
                             "seconds, got -1 s";
    QTest::newRow("hold moving") << int(C::HoldWhileMoving) << 6 << 0 << 4 << 12.0 << 0.0
                                 << "via point 6 cannot be held: the boundary velocity or "
                                    "acceleration of cylinder 4 there is 12, and a hold starts "
                                    "and ends at rest";
    QTest::newRow("holds exceed T") << int(C::HoldsExceedTotalTime) << 0 << 0 << 0 << 9.0 << 8.0
                                    << "the holds add up to 9 s, which leaves no time to move "
                                       "within the total time 8 s";
    QTest::newRow("bound") << int(C::IntervalBoundNotValid) << 6 << 0 << 0 << 2.0 << 0.0
                           << "via point 6: an interval bound must be a finite, non-negative "
                              "number of seconds on a via point that has a next one, got 2 s";
    QTest::newRow("bounds order") << int(C::IntervalBoundsOrder) << 2 << 0 << 0 << 3.0 << 1.0
                                  << "via point 2: the minimum interval 3 s is above the maximum "
                                     "interval 1 s";
    QTest::newRow("speed cap") << int(C::MinIntervalAboveSpeedCap) << 2 << 0 << 0 << 4.0 << 2.5
                               << "via point 2: the minimum interval 4 s is above 2.5 s, the "
                                  "longest interval the minimum speed allows (eq. (21))";
    QTest::newRow("pins and minimums")
        << int(C::PinsAndIntervalBounds) << 5 << 2 << 0 << 1.0 << 1.5
        << "via points 2 and 5 are pinned 1 s apart, but the minimum intervals between them add "
           "up to 1.5 s";
    QTest::newRow("pins and maximums")
        << int(C::PinsAndIntervalBounds) << 5 << 2 << 0 << 6.0 << 4.5
        << "via points 2 and 5 are pinned 6 s apart, but the maximum intervals between them add "
           "up to only 4.5 s";
}

void TestTimingFiles::timingErrorsAreWorded()
{
    QFETCH(int, code);
    QFETCH(int, viaPoint);
    QFETCH(int, other);
    QFETCH(int, cylinder);
    QFETCH(double, value);
    QFETCH(double, limit);
    QFETCH(QString, message);
    planner::InputError error;
    error.code = planner::InputError::Code(code);
    error.viaPoint = viaPoint;
    error.otherViaPoint = other;
    error.cylinder = cylinder;
    error.value = value;
    error.limit = limit;
    error.message = "the planner's English";
    QCOMPARE(describeInputError(error), message);
}

void TestTimingFiles::unmetPinsAreWorded()
{
    QCOMPARE(describeUnmetPin({4, 4.0, 5.37}),
             QStringLiteral("via point 5 is pinned at 4.00 s; the earliest arrival within the "
                            "limits is 5.37 s"));
    QCOMPARE(describeUnmetPin({0, 1.5, std::numeric_limits<double>::quiet_NaN()}),
             QStringLiteral("via point 1 is pinned at 1.50 s; no arrival within the limits was "
                            "found"));
    planner::PlanResult result;
    result.status = planner::PlanStatus::Infeasible;
    result.unmetPins = {{4, 4.0, 5.37}};
    QCOMPARE(describePlanFailure(result),
             QStringLiteral("No plan within the limits: via point 5 is pinned at 4.00 s; the "
                            "earliest arrival within the limits is 5.37 s."));
}

void TestTimingFiles::holdsAreWrittenAsConstantPieces()
{
    const Motion motion = heldMotion(1.5);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QByteArray json = serializeMotion(motion, dir.filePath(QStringLiteral("m.json")));
    const QJsonObject root = QJsonDocument::fromJson(json).object();
    // The held via point 3 has an arrival and a departure knot.
    const QJsonArray knots = root.value(QLatin1String("knots")).toArray();
    QCOMPARE(knots.size(), 11);
    QCOMPARE(knots[4].toObject().value(QLatin1String("via_point")).toInt(), 3);
    QCOMPARE(knots[5].toObject().value(QLatin1String("via_point")).toInt(), 3);
    const QJsonArray holds = root.value(QLatin1String("holds")).toArray();
    QCOMPARE(holds.size(), 1);
    const QJsonObject hold = holds[0].toObject();
    QCOMPARE(hold.value(QLatin1String("via_point")).toInt(), 3);
    const double start = hold.value(QLatin1String("start_s")).toDouble();
    const double end = hold.value(QLatin1String("end_s")).toDouble();
    QCOMPARE(start, knots[4].toObject().value(QLatin1String("time_s")).toDouble());
    QVERIFY(std::abs(end - start - 1.5) < 1e-12);
    // The hold piece is [0, 0, 0, L] for every cylinder.
    const QJsonArray cylinders =
        root.value(QLatin1String("pieces")).toObject().value(QLatin1String("cylinders")).toArray();
    for (int j = 0; j < planner::kCylinders; ++j) {
        const QJsonArray piece = cylinders[j].toArray()[4].toArray();
        for (int k = 0; k < 3; ++k)
            QCOMPARE(piece[k].toDouble(), 0.0);
        QCOMPARE(piece[3].toDouble(), motion.viaPoints[2][j]);
    }
    // The samples over the hold are still, and the file verifies.
    const MotionSamples samples = motion.samples();
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const MotionSample s = samples[k];
        if (s.time < start || s.time > end)
            continue;
        for (int j = 0; j < planner::kCylinders; ++j) {
            QVERIFY(std::abs(s.position[j] - motion.viaPoints[2][j]) <= 1e-6);
            QVERIFY(std::abs(s.velocity[j]) <= 1e-9);
            QVERIFY(std::abs(s.acceleration[j]) <= 1e-9);
        }
    }
    const MotionCheck check = verifyText(dir, QStringLiteral("m.json"), json);
    QVERIFY2(check.ok, qPrintable(check.message));
}

void TestTimingFiles::verifyNamesATamperedHoldSample()
{
    const Motion motion = heldMotion(1.5);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QByteArray json = serializeMotion(motion, dir.filePath(QStringLiteral("m.json")));
    const double middle = motion.spline.holds().front().start + 0.75;
    // A velocity of 0.01 mm/s in the middle of the hold (column 7: v1), checksum recomputed.
    const MotionCheck moving =
        verifyText(dir, QStringLiteral("v.json"), withSampleChanged(json, middle, 7, 0.01));
    QVERIFY(!moving.ok);
    QVERIFY2(moving.message.contains(QStringLiteral("in hold 1 at via point 3")) &&
                 moving.message.contains(QStringLiteral("velocity 0.01 mm/s breaks the hold")),
             qPrintable(moving.message));
    // A length 1e-5 mm off the via point (column 1: L1).
    const MotionCheck drifting =
        verifyText(dir, QStringLiteral("l.json"),
                   withSampleChanged(json, middle, 1, motion.viaPoints[2][0] + 1e-5));
    QVERIFY(!drifting.ok);
    QVERIFY2(drifting.message.contains(QStringLiteral("leaves the hold")),
             qPrintable(drifting.message));
    QCOMPARE(drifting.violation->cylinder, 1);
}

void TestTimingFiles::verifyNamesATamperedHoldPiece()
{
    const Motion motion = heldMotion(1.5);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QJsonObject root =
        QJsonDocument::fromJson(serializeMotion(motion, dir.filePath(QStringLiteral("m.json"))))
            .object();
    QJsonObject pieces = root.value(QLatin1String("pieces")).toObject();
    QJsonArray cylinders = pieces.value(QLatin1String("cylinders")).toArray();
    QJsonArray second = cylinders[1].toArray();
    QJsonArray hold = second[4].toArray();
    hold[2] = 1e-6; // a creep of 1 um/s
    second[4] = hold;
    cylinders[1] = second;
    pieces[QLatin1String("cylinders")] = cylinders;
    root[QLatin1String("pieces")] = pieces;
    const MotionCheck check =
        verifyText(dir, QStringLiteral("p.json"), QJsonDocument(root).toJson());
    QVERIFY(!check.ok);
    QVERIFY2(check.message.contains(QStringLiteral("holds, hold 1 at via point 3")) &&
                 check.message.contains(QStringLiteral("cylinder 2")),
             qPrintable(check.message));
}

void TestTimingFiles::verifyChecksTheHoldsList()
{
    const Motion motion = heldMotion(1.5);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QJsonObject root =
        QJsonDocument::fromJson(serializeMotion(motion, dir.filePath(QStringLiteral("m.json"))))
            .object();
    QJsonObject noList = root;
    noList.remove(QLatin1String("holds"));
    const MotionCheck missing =
        verifyText(dir, QStringLiteral("a.json"), QJsonDocument(noList).toJson());
    QVERIFY(!missing.ok);
    QVERIFY2(missing.message.contains(QStringLiteral("holds: 0 holds listed, the knots hold 1")),
             qPrintable(missing.message));
    QJsonObject moved = root;
    moved[QLatin1String("holds")] =
        QJsonArray{QJsonObject{{"via_point", 3}, {"start_s", 0.5}, {"end_s", 2.0}}};
    const MotionCheck wrong =
        verifyText(dir, QStringLiteral("b.json"), QJsonDocument(moved).toJson());
    QVERIFY(!wrong.ok);
    QVERIFY2(wrong.message.contains(QStringLiteral("as the knots give")),
             qPrintable(wrong.message));
}

void TestTimingFiles::csvAndGltfKeepWorkingWithHolds()
{
    Motion motion = heldMotion(1.5);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString csv = dir.filePath(QStringLiteral("m.csv"));
    writeAll(csv, serializeMotionCsv(motion, csv));
    const MotionCheck csvCheck = verifyMotionFile(csv);
    QVERIFY2(csvCheck.ok, qPrintable(csvCheck.message));
    QCOMPARE(csvCheck.samples, qint64(motion.samples().size()));

    // The glTF needs a scene: the surf scene, as the surf example links it.
    Project surf = *loadProject(example(QStringLiteral("surf-waves.json")), nullptr);
    QString error;
    std::optional<MotionScene> scene;
    QVERIFY2(resolveMotionScene(surf, example(QStringLiteral("surf-waves.json")), QString(), scene,
                                &error),
             qPrintable(error));
    scene->cues.clear();
    motion.scene = scene;
    const QString glb = dir.filePath(QStringLiteral("m.glb"));
    QVERIFY2(exportGltf(motion, glb, &error), qPrintable(error));
    const MotionCheck gltfCheck = verifyMotionFile(glb);
    QVERIFY2(gltfCheck.ok, qPrintable(gltfCheck.message));
    QCOMPARE(gltfCheck.samples, qint64(motion.samples().size()));
}

void TestTimingFiles::marginIsVerified()
{
    // Planned against three quarters of the limits: the file states the true limits and the share,
    // and the verifier checks the share.
    Exported e = planExample(QStringLiteral("paper-table3.json"));
    e.project.platform.limitUsePercent = 75.0;
    QString error;
    e.input = *toPlanInput(e.project, kSource, &error);
    e.result = planner::plan(e.input);
    QCOMPARE(e.result.status, planner::PlanStatus::Ok);
    const auto motion = buildMotion(e.project, e.input, e.result, kDefaultSampleRateHz,
                                    std::nullopt, kSource, &error);
    QVERIFY2(motion, qPrintable(error));
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("m.json"));
    const QByteArray json = serializeMotion(*motion, path);
    const QJsonObject platform =
        QJsonDocument::fromJson(json).object().value(QLatin1String("platform")).toObject();
    QCOMPARE(platform.value(QLatin1String("limit_use_percent")).toDouble(), 75.0);
    QCOMPARE(platform.value(QLatin1String("velocity_limit_mm_s")).toArray()[0].toDouble(),
             e.project.platform.limits.velocity[0]);
    const MotionCheck check = verifyText(dir, QStringLiteral("m.json"), json);
    QVERIFY2(check.ok, qPrintable(check.message));
    // The same motion declared at 20 % breaks the margin somewhere.
    QByteArray tighter = json;
    tighter.replace("\"limit_use_percent\": 75", "\"limit_use_percent\": 20");
    const MotionCheck tight = verifyText(dir, QStringLiteral("t.json"), tighter);
    QVERIFY(!tight.ok);
    QVERIFY2(tight.message.contains(QStringLiteral("exceeds the limit")),
             qPrintable(tight.message));
    QByteArray absurd = json;
    absurd.replace("\"limit_use_percent\": 75", "\"limit_use_percent\": 150");
    const MotionCheck bad = verifyText(dir, QStringLiteral("b.json"), absurd);
    QVERIFY(!bad.ok);
    QVERIFY2(bad.message.contains(QStringLiteral("platform.limit_use_percent")),
             qPrintable(bad.message));

    const QString csv = dir.filePath(QStringLiteral("m.csv"));
    QByteArray csvText = serializeMotionCsv(*motion, csv);
    QVERIFY(csvText.contains("# limit_use_percent: 75\n"));
    writeAll(csv, csvText.replace("# limit_use_percent: 75\n", "# limit_use_percent: 20\n"));
    QVERIFY(!verifyMotionFile(csv).ok);
}

void TestTimingFiles::cueAtATimeKeepsItsTime()
{
    Exported e = planExample(QStringLiteral("surf-waves.json"));
    const QString path = example(QStringLiteral("surf-waves.json"));
    SceneCue atTime;
    atTime.name = QStringLiteral("gull cries");
    atTime.viaPoint = 0;
    atTime.time = 9.5;
    e.project.scene->cues.push_back(atTime);
    QString error;
    std::optional<MotionScene> scene;
    QVERIFY2(resolveMotionScene(e.project, path, QString(), scene, &error), qPrintable(error));
    const auto motion =
        buildMotion(e.project, e.input, e.result, kDefaultSampleRateHz, scene, path, &error);
    QVERIFY2(motion, qPrintable(error));
    const std::vector<MotionCue> &cues = motion->scene->cues;
    QCOMPARE(cues.size(), std::size_t(4));
    QCOMPARE(cues[3].time, 9.5);
    QCOMPARE(cues[3].viaPoint, 0);
    // A cue on a via point fires on its arrival.
    QCOMPARE(cues[0].time, e.result.arrivalTimes[1]);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString out = dir.filePath(QStringLiteral("m.json"));
    const QByteArray json = serializeMotion(*motion, out);
    QVERIFY(json.contains("{\"name\": \"gull cries\", \"via_point\": null, \"time_s\": 9.5, "
                          "\"node\": null}"));
    const MotionCheck check = verifyText(dir, QStringLiteral("m.json"), json);
    QVERIFY2(check.ok, qPrintable(check.message));
    // A cue time moved beyond the end is caught.
    QByteArray late = json;
    late.replace("\"time_s\": 9.5", "\"time_s\": 99.5");
    const MotionCheck lateCheck = verifyText(dir, QStringLiteral("late.json"), late);
    QVERIFY(!lateCheck.ok);
    QVERIFY2(lateCheck.message.contains(QStringLiteral("scene.cues, cue 4")) &&
                 lateCheck.message.contains(QStringLiteral("outside the motion")),
             qPrintable(lateCheck.message));
}

void TestTimingFiles::cueOutsideTheMotionIsRefused()
{
    Exported e = planExample(QStringLiteral("surf-waves.json"));
    const QString path = example(QStringLiteral("surf-waves.json"));
    SceneCue late;
    late.name = QStringLiteral("too late");
    late.viaPoint = 0;
    late.time = 30.0;
    e.project.scene->cues.push_back(late);
    QString error;
    std::optional<MotionScene> scene;
    QVERIFY2(resolveMotionScene(e.project, path, QString(), scene, &error), qPrintable(error));
    QVERIFY(!buildMotion(e.project, e.input, e.result, kDefaultSampleRateHz, scene, path, &error));
    QCOMPARE(error, path + QStringLiteral(": cue \"too late\" at 30 s is outside the motion, "
                                          "which lasts 12.000 s"));
}

void TestTimingFiles::plannedHoldsAndPinsExport()
{
    // The example through the planner: pins met, the hold still, cues on the arrivals, verified.
    const QString path = example(QStringLiteral("surf-sync.json"));
    QString error;
    const Project project = *loadProject(path, &error);
    const planner::PlanInput input = *toPlanInput(project, path, &error);
    const planner::PlanResult result = planner::plan(input);
    if (result.holds.empty())
        QSKIP("needs the timing planner");
    QCOMPARE(result.status, planner::PlanStatus::Ok);
    QVERIFY(std::abs(result.arrivalTimes[1] - 2.5) <= 1e-9);
    QVERIFY(std::abs(result.arrivalTimes[3] - 6.0) <= 1e-9);
    QCOMPARE(result.holds.size(), std::size_t(1));
    QCOMPARE(result.holds[0].viaPoint, 5);
    QVERIFY(std::abs(result.holds[0].end - result.holds[0].start - 2.0) <= 1e-9);
    std::optional<MotionScene> scene;
    QVERIFY2(resolveMotionScene(project, path, QString(), scene, &error), qPrintable(error));
    const auto motion =
        buildMotion(project, input, result, kDefaultSampleRateHz, scene, path, &error);
    QVERIFY2(motion, qPrintable(error));
    QCOMPARE(motion->scene->cues[1].time, result.arrivalTimes[3]);
    QCOMPARE(motion->scene->cues[2].time, 12.0);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const MotionCheck check =
        verifyText(dir, QStringLiteral("m.json"),
                   serializeMotion(*motion, dir.filePath(QStringLiteral("m.json"))));
    QVERIFY2(check.ok, qPrintable(check.message));
    const MotionSamples samples = motion->samples();
    for (std::size_t k = 0; k < samples.size(); ++k)
        for (int j = 0; j < planner::kCylinders; ++j) {
            const MotionSample s = samples[k];
            QVERIFY(std::abs(s.velocity[j]) <= 0.9 * project.platform.limits.velocity[j] + 1e-6);
            QVERIFY(std::abs(s.acceleration[j]) <=
                    0.9 * project.platform.limits.acceleration[j] + 1e-6);
        }
}

void TestTimingFiles::holdsAtTheEndsExportAFileThatVerifies()
{
    // A hold on the first and on the last via point lies before the first move and after the
    // last: the verifier once counted a move per hold and refused what the writer had written.
    const QString path = example(QStringLiteral("surf-sync.json"));
    QString error;
    Project project = *loadProject(path, &error);
    project.timing.front().hold = 1.0;
    project.timing.back().hold = 1.5;
    project.policy.totalTime = 16.5;
    const planner::PlanInput input = *toPlanInput(project, path, &error);
    const planner::PlanResult result = planner::plan(input);
    QVERIFY2(result.status == planner::PlanStatus::Ok, result.message.c_str());
    QCOMPARE(result.holds.size(), std::size_t(3));
    std::optional<MotionScene> scene;
    QVERIFY2(resolveMotionScene(project, path, QString(), scene, &error), qPrintable(error));
    const auto motion =
        buildMotion(project, input, result, kDefaultSampleRateHz, scene, path, &error);
    QVERIFY2(motion, qPrintable(error));
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const MotionCheck check =
        verifyText(dir, QStringLiteral("m.json"),
                   serializeMotion(*motion, dir.filePath(QStringLiteral("m.json"))));
    QVERIFY2(check.ok, qPrintable(check.message));
}

QTEST_GUILESS_MAIN(TestTimingFiles)
#include "tst_timing_files.moc"
