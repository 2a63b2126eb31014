// Project files: presets, parsing, writing, the load/save round trip and every kind of bad input.
#include "model/project.h"
#include "project_compare.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

#include <unistd.h>

using namespace bs;

namespace {

const QString kSource = QStringLiteral("test.json");

// The example of the issue, verbatim.
const QByteArray kIssueExample = R"({
  "format": "balance-studio-project", "version": 1, "name": "Paper example",
  "platform": { "preset": "g-balance", "velocity_limit_mm_s": 100 },
  "via_points": [[0,0,0,0,0,0], [15,20,15,4,5,12]],
  "boundary": { "start_velocity_mm_s": 0, "end_velocity_mm_s": 0,
                "start_acceleration_mm_s2": 0, "end_acceleration_mm_s2": 0 },
  "time_policy": { "kind": "fixed", "total_time_s": 8 },
  "virtual_knots": "midpoint"
})";

// A custom platform: explicit hinge points, per-cylinder limits, odd decimals.
const QByteArray kFullGeometry = R"({
  "format": "balance-studio-project", "version": 1, "name": "Custom rig B",
  "platform": {
    "base_joints_mm": [[600, 50, 0], [-250, 550, 0], [-350, 500, 0], [-350, -500, 0],
                       [-250, -550, 0], [600, -50.125, 0]],
    "platform_joints_mm": [[150, 250, 0], [150, 250.5, 0], [-300, 10, 0], [-300, -10, 0],
                           [150, -250, 0], [0.1, -0.2, 0.30000000000000004]],
    "home_height_mm": 480.5,
    "stroke_mm": [450, 850],
    "velocity_limit_mm_s": [100, 110, 120, 130, 140, 150.5],
    "acceleration_limit_mm_s2": 350,
    "min_speed_mm_s": [5, 5, 5, 5, 5, 6]
  },
  "via_points": [[0, 0, 0, 0, 0, 0], [1.5, -2.25, 3e-3, -179.5, 180, -180], [0.1, 0.2, 0.3, 1, 2, 3]],
  "boundary": { "start_velocity_mm_s": [1, 2, 3, 4, 5, 6], "end_acceleration_mm_s2": -2.5 },
  "time_policy": { "kind": "weighted", "time_weight": 0.5, "jerk_weight": 1e-7 },
  "virtual_knots": "optimized"
})";

QByteArray readAll(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

QJsonObject issueObject()
{
    return QJsonDocument::fromJson(kIssueExample).object();
}

//! `root` with the value at `path` replaced (an undefined value removes the key).
QJsonObject with(QJsonObject root, const QStringList &path, const QJsonValue &value)
{
    if (path.size() == 1) {
        if (value.isUndefined())
            root.remove(path[0]);
        else
            root.insert(path[0], value);
        return root;
    }
    root.insert(path[0], with(root.value(path[0]).toObject(), path.mid(1), value));
    return root;
}

QByteArray text(const QJsonObject &object)
{
    return QJsonDocument(object).toJson(QJsonDocument::Compact);
}

QByteArray issueWith(const QStringList &path, const QJsonValue &value)
{
    return text(with(issueObject(), path, value));
}

//! The issue's example with platform replaced by a full custom geometry, then `path` changed.
QByteArray customWith(const QStringList &path, const QJsonValue &value)
{
    QJsonObject full = QJsonDocument::fromJson(kFullGeometry).object();
    QJsonObject root = issueObject();
    root.insert(QStringLiteral("platform"), full.value(QStringLiteral("platform")));
    return text(with(root, path, value));
}

QJsonArray array(std::initializer_list<double> values)
{
    QJsonArray a;
    for (double v : values)
        a.append(v);
    return a;
}

QJsonArray rows(std::initializer_list<QJsonArray> values)
{
    QJsonArray a;
    for (const QJsonArray &row : values)
        a.append(row);
    return a;
}

} // namespace

class ProjectTest : public QObject
{
    Q_OBJECT

private slots:
    void presetsAreCompiledIn();
    void gBalancePresetIsThePapersGeometry();
    void unknownPresetListsTheKnownOnes();
    void parsesTheIssueExample();
    void parsesAFullGeometry();
    void presetKeysOverride();
    void optionalKeysHaveDefaults();
    void keepsUnknownTopLevelKeys();
    void roundTrip_data();
    void roundTrip();
    void examplesAreWrittenAsTheyAreStored_data();
    void examplesAreWrittenAsTheyAreStored();
    void saveAndLoad();
    void saveFailureLeavesNothingBehind();
    void missingFileNamesPathAndReason();
    void directoryIsNotAProject();
    void unreadableFile();
    void readErrorNamesPathAndReason();
    void badInput_data();
    void badInput();
    void damagedFilesNeverCrash();
};

void ProjectTest::presetsAreCompiledIn()
{
    QCOMPARE(presetNames(), QStringList{QStringLiteral("g-balance")});
    QVERIFY(QFile::exists(QStringLiteral(":/presets/g-balance.json")));
}

void ProjectTest::gBalancePresetIsThePapersGeometry()
{
    QString error;
    const auto preset = loadPreset(QStringLiteral("g-balance"), &error);
    QVERIFY2(preset, qPrintable(error));
    QCOMPARE(preset->preset, QStringLiteral("g-balance"));
    // paper-data.json "recovered_geometry".
    const auto expected = planner::Geometry::semiRegular(656, 328, 450, 5.237, 10.686);
    QVERIFY(preset->geometry.baseJoints == expected.baseJoints);
    QVERIFY(preset->geometry.platformJoints == expected.platformJoints);
    QCOMPARE(preset->geometry.homeHeight, 450.0);
    // The assumed limits (Table 4 is blank; docs/project-format.md).
    QCOMPARE(preset->limits.strokeMin, 500.0);
    QCOMPARE(preset->limits.strokeMax, 800.0);
    QVERIFY(preset->limits.velocity == planner::uniform(100.0));
    QVERIFY(preset->limits.acceleration == planner::uniform(400.0));
    QVERIFY(preset->limits.minSpeed == planner::uniform(10.0));
    // Home leg length 656.7 mm, which Table 3 prints as 657.
    for (double length : planner::legLengths(preset->geometry, {}))
        QVERIFY2(std::abs(length - 656.7) < 0.05, qPrintable(QString::number(length)));
}

void ProjectTest::unknownPresetListsTheKnownOnes()
{
    QString error;
    QVERIFY(!loadPreset(QStringLiteral("z-balance"), &error));
    QCOMPARE(error, QStringLiteral("unknown preset \"z-balance\"; known presets: g-balance"));
    QVERIFY(!loadPreset(QStringLiteral("../g-balance"), &error));
}

void ProjectTest::parsesTheIssueExample()
{
    QString error;
    const auto project = parseProject(kIssueExample, kSource, &error);
    QVERIFY2(project, qPrintable(error));
    QCOMPARE(project->name, QStringLiteral("Paper example"));
    QCOMPARE(project->platform.preset, QStringLiteral("g-balance"));
    QCOMPARE(project->platform.limits.velocity[5], 100.0);
    QCOMPARE(project->space, ViaPointSpace::Workspace);
    QCOMPARE(project->viaPoints.size(), std::size_t(2));
    QVERIFY((project->viaPoints[1] == Row{15, 20, 15, 4, 5, 12}));
    QVERIFY(project->boundary.startVelocity == planner::CylinderValues{});
    QCOMPARE(project->policy.kind, planner::PolicyKind::Fixed);
    QCOMPARE(project->policy.totalTime, 8.0);
    QCOMPARE(project->virtualKnots, planner::VirtualKnots::Midpoint);
    QVERIFY(project->extra.isEmpty());
}

void ProjectTest::parsesAFullGeometry()
{
    QString error;
    const auto project = parseProject(kFullGeometry, kSource, &error);
    QVERIFY2(project, qPrintable(error));
    const PlatformSpec &p = project->platform;
    QCOMPARE(project->name, QStringLiteral("Custom rig B"));
    QVERIFY(p.preset.isEmpty());
    QCOMPARE(p.geometry.baseJoints[5], Eigen::Vector3d(600, -50.125, 0));
    QCOMPARE(p.geometry.platformJoints[5], Eigen::Vector3d(0.1, -0.2, 0.30000000000000004));
    QCOMPARE(p.geometry.homeHeight, 480.5);
    QCOMPARE(p.limits.strokeMin, 450.0);
    QCOMPARE(p.limits.strokeMax, 850.0);
    QVERIFY((p.limits.velocity == planner::CylinderValues{100, 110, 120, 130, 140, 150.5}));
    QVERIFY(p.limits.acceleration == planner::uniform(350));
    QVERIFY((p.limits.minSpeed == planner::CylinderValues{5, 5, 5, 5, 5, 6}));
    QVERIFY((project->viaPoints[1] == Row{1.5, -2.25, 3e-3, -179.5, 180, -180}));
    QVERIFY((project->boundary.startVelocity == planner::CylinderValues{1, 2, 3, 4, 5, 6}));
    QVERIFY(project->boundary.endVelocity == planner::CylinderValues{});
    QVERIFY(project->boundary.endAcceleration == planner::uniform(-2.5));
    QCOMPARE(project->policy.kind, planner::PolicyKind::Weighted);
    QCOMPARE(project->policy.timeWeight, 0.5);
    QCOMPARE(project->policy.jerkWeight, 1e-7);
    QCOMPARE(project->virtualKnots, planner::VirtualKnots::Optimized);
}

void ProjectTest::presetKeysOverride()
{
    QJsonObject platform{{"preset", "g-balance"},
                         {"stroke_mm", array({520, 780})},
                         {"velocity_limit_mm_s", array({90, 91, 92, 93, 94, 95})},
                         {"home_height_mm", 460}};
    QString error;
    const auto project =
        parseProject(issueWith({QStringLiteral("platform")}, platform), kSource, &error);
    QVERIFY2(project, qPrintable(error));
    const auto preset = loadPreset(QStringLiteral("g-balance"));
    QVERIFY(preset);
    QCOMPARE(project->platform.preset, QStringLiteral("g-balance"));
    QCOMPARE(project->platform.limits.strokeMin, 520.0);
    QCOMPARE(project->platform.limits.strokeMax, 780.0);
    QCOMPARE(project->platform.limits.velocity[5], 95.0);
    QVERIFY(project->platform.limits.acceleration == preset->limits.acceleration);
    QCOMPARE(project->platform.geometry.homeHeight, 460.0);
    QVERIFY(project->platform.geometry.baseJoints == preset->geometry.baseJoints);

    // A preset's hexagon can be replaced by another semi-regular one.
    platform = QJsonObject{{"preset", "g-balance"},
                           {"semi_regular", QJsonObject{{"base_radius_mm", 700},
                                                        {"platform_radius_mm", 300},
                                                        {"base_half_spacing_deg", 6},
                                                        {"platform_half_spacing_deg", 11}}}};
    const auto other =
        parseProject(issueWith({QStringLiteral("platform")}, platform), kSource, &error);
    QVERIFY2(other, qPrintable(error));
    const auto expected = planner::Geometry::semiRegular(700, 300, 450, 6, 11);
    QVERIFY(other->platform.geometry.baseJoints == expected.baseJoints);
    QVERIFY(other->platform.geometry.platformJoints == expected.platformJoints);
    QCOMPARE(other->platform.geometry.homeHeight, 450.0);
}

void ProjectTest::optionalKeysHaveDefaults()
{
    QJsonObject root = issueObject();
    for (const char *key : {"name", "boundary", "virtual_knots"})
        root.remove(QLatin1String(key));
    root = with(root, {QStringLiteral("time_policy")}, QJsonObject{{"kind", "weighted"}});
    QString error;
    const auto project = parseProject(text(root), kSource, &error);
    QVERIFY2(project, qPrintable(error));
    QVERIFY(project->name.isEmpty());
    QVERIFY(project->boundary.startVelocity == planner::CylinderValues{});
    QVERIFY(project->boundary.endAcceleration == planner::CylinderValues{});
    QCOMPARE(project->virtualKnots, planner::VirtualKnots::Midpoint);
    QCOMPARE(project->policy.kind, planner::PolicyKind::Weighted);
    QCOMPARE(project->policy.timeWeight, planner::TimePolicy{}.timeWeight);
    QCOMPARE(project->policy.jerkWeight, planner::TimePolicy{}.jerkWeight);
    QCOMPARE(project->policy.timeWeight, 1.0);
    QCOMPARE(project->policy.jerkWeight, 1e-5);

    // min_speed needs nothing but the platform's min_speed_mm_s.
    const auto minSpeed =
        parseProject(issueWith({QStringLiteral("time_policy")}, QJsonObject{{"kind", "min_speed"}}),
                     kSource, &error);
    QVERIFY2(minSpeed, qPrintable(error));
    QCOMPARE(minSpeed->policy.kind, planner::PolicyKind::MinSpeed);

    // A custom platform may leave out min_speed_mm_s (only the min_speed policy uses it).
    const auto custom = parseProject(
        customWith({"platform", "min_speed_mm_s"}, QJsonValue::Undefined), kSource, &error);
    QVERIFY2(custom, qPrintable(error));
    QVERIFY(custom->platform.limits.minSpeed == planner::Limits{}.minSpeed);
}

void ProjectTest::keepsUnknownTopLevelKeys()
{
    const QJsonObject scene{{"file", "scenes/forest.glb"}, {"offset_mm", array({0, 0, -100})}};
    QJsonObject root = issueObject();
    root.insert(QStringLiteral("soundtrack"), scene);
    root.insert(QStringLiteral("zz_note"), QStringLiteral("kept"));
    QString error;
    const auto project = parseProject(text(root), kSource, &error);
    QVERIFY2(project, qPrintable(error));
    QCOMPARE(project->extra.size(), 2);
    QCOMPARE(project->extra.value(QStringLiteral("soundtrack")).toObject(), scene);

    const auto again = parseProject(serializeProject(*project), kSource, &error);
    QVERIFY2(again, qPrintable(error));
    QCOMPARE(again->extra, project->extra);
}

void ProjectTest::roundTrip_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::newRow("issue example") << kIssueExample;
    QTest::newRow("full geometry") << kFullGeometry;
    QTest::newRow("preset overrides") << issueWith(
        {QStringLiteral("platform")},
        QJsonObject{{"preset", "g-balance"},
                    {"stroke_mm", array({520, 780})},
                    {"acceleration_limit_mm_s2", array({1, 2, 3, 4, 5, 6.25})},
                    {"min_speed_mm_s", 0.1},
                    {"base_joints_mm",
                     rows({array({1, 2, 3}), array({4, 5, 6}), array({7, 8, 9}),
                           array({10, 11, 12}), array({13, 14, 15}), array({16, 17, 18.5})})}});
    QTest::newRow("joint space, equal")
        << issueWith({QStringLiteral("time_policy")},
                     QJsonObject{{"kind", "equal"}, {"total_time_s", 1.6}})
               .replace("\"via_points\"", "\"joint_via_points_mm\"")
               .replace("[0,0,0,0,0,0]", "[657,657,657,657,657,657]")
               .replace("[15,20,15,4,5,12]", "[712,634,725,657,715,585.5]");
    QTest::newRow("weighted keeps a total time")
        << issueWith({QStringLiteral("time_policy")},
                     QJsonObject{{"kind", "weighted"}, {"total_time_s", 12.5}, {"jerk_weight", 0}});
    QTest::newRow("fixed keeps weights")
        << issueWith({QStringLiteral("time_policy")},
                     QJsonObject{{"kind", "fixed"}, {"total_time_s", 8}, {"time_weight", 3}});
    // Quotes, control characters and non-ASCII text survive (moc cannot read these in a raw
    // string).
    QTest::newRow("awkward name") << issueWith(
        {QStringLiteral("name")},
        QString::fromUtf8("Rig \"B\" \\ \u00e9\u6b65\u884c\n\ttab \U0001F600"));
    QTest::newRow("unknown keys") << issueWith(
        {QStringLiteral("soundtrack")},
        QJsonObject{{"nested", QJsonObject{{"a", QJsonArray{1, "two", true}}}}});
}

void ProjectTest::roundTrip()
{
    QFETCH(QByteArray, json);
    QString error;
    const auto first = parseProject(json, kSource, &error);
    QVERIFY2(first, qPrintable(error));
    const QByteArray written = serializeProject(*first);
    const auto second = parseProject(written, kSource, &error);
    QVERIFY2(second, qPrintable(error + QLatin1Char('\n') + QString::fromUtf8(written)));
    const QString difference = test::firstDifference(*first, *second);
    QVERIFY2(difference.isEmpty(),
             qPrintable(difference + QLatin1Char('\n') + QString::fromUtf8(written)));
    // Writing is deterministic: the second save is byte for byte the first.
    QCOMPARE(serializeProject(*second), written);
}

void ProjectTest::examplesAreWrittenAsTheyAreStored_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("paper-table2") << QStringLiteral("paper-table2.json");
    QTest::newRow("paper-table3") << QStringLiteral("paper-table3.json");
}

void ProjectTest::examplesAreWrittenAsTheyAreStored()
{
    QFETCH(QString, file);
    const QString path = QStringLiteral(BS_SOURCE_DIR "/assets/examples/") + file;
    QString error;
    const auto project = loadProject(path, &error);
    QVERIFY2(project, qPrintable(error));
    QCOMPARE(project->platform.preset, QStringLiteral("g-balance"));
    QCOMPARE(project->viaPoints.size(), std::size_t(6));
    QCOMPARE(project->policy.kind, planner::PolicyKind::Fixed);
    QCOMPARE(project->policy.totalTime, 8.0);
    QCOMPARE(QString::fromUtf8(serializeProject(*project)), QString::fromUtf8(readAll(path)));
}

void ProjectTest::saveAndLoad()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("custom.json"));
    QString error;
    const auto project = parseProject(kFullGeometry, kSource, &error);
    QVERIFY2(project, qPrintable(error));
    QVERIFY2(saveProject(*project, path, &error), qPrintable(error));
    const auto loaded = loadProject(path, &error);
    QVERIFY2(loaded, qPrintable(error));
    QCOMPARE(test::firstDifference(*project, *loaded), QString());

    // Overwriting replaces the file as a whole.
    Project renamed = *project;
    renamed.name = QStringLiteral("renamed");
    QVERIFY2(saveProject(renamed, path, &error), qPrintable(error));
    QCOMPARE(loadProject(path, &error)->name, QStringLiteral("renamed"));
}

void ProjectTest::saveFailureLeavesNothingBehind()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("no-such-folder/p.json"));
    const auto project = parseProject(kIssueExample, kSource, nullptr);
    QVERIFY(project);
    QString error;
    QVERIFY(!saveProject(*project, path, &error));
    QVERIFY2(error.startsWith(path + QStringLiteral(": cannot write the file: ")),
             qPrintable(error));
    QVERIFY(!error.contains(QLatin1Char('\n')));
    QCOMPARE(QDir(dir.path()).entryList(QDir::NoDotAndDotDot | QDir::AllEntries), QStringList());
}

void ProjectTest::missingFileNamesPathAndReason()
{
    const QString path = QStringLiteral("/nonexistent-folder/project.json");
    QString error;
    QVERIFY(!loadProject(path, &error));
    QCOMPARE(error, path + QStringLiteral(": cannot be read (No such file or directory)"));
}

void ProjectTest::directoryIsNotAProject()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QString error;
    QVERIFY(!loadProject(dir.path(), &error));
    QCOMPARE(error, dir.path() + QStringLiteral(": is a folder, not a file"));
}

void ProjectTest::unreadableFile()
{
    if (::geteuid() == 0)
        QSKIP("root reads files without read permission");
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("locked.json"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(kIssueExample);
    file.close();
    QVERIFY(file.setPermissions(QFileDevice::WriteOwner));
    QString error;
    QVERIFY(!loadProject(path, &error));
    QCOMPARE(error, path + QStringLiteral(": cannot be read (Permission denied)"));
}

void ProjectTest::readErrorNamesPathAndReason()
{
    // Opens, but reading fails (EIO at address 0); works as root too, unlike a chmod 000 file.
    const QString path = QStringLiteral("/proc/self/mem");
    if (!QFile::exists(path))
        QSKIP("needs Linux's /proc");
    QString error;
    QVERIFY(!loadProject(path, &error));
    QCOMPARE(error, path + QStringLiteral(": cannot be read (Input/output error)"));
}

void ProjectTest::badInput_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("message"); // what follows "test.json: "

    // Not JSON. Qt 6.4 rejects numbers beyond double's range (1e400) as "illegal number" rather
    // than reading them as inf, and JSON has no NaN: both end up here.
    QTest::newRow("empty") << QByteArray()
                           << "line 1, column 1 (offset 0): not valid JSON: "
                              "illegal value";
    QTest::newRow("truncated") << kIssueExample.left(30)
                               << "line 2, column 29 (offset 30): not valid JSON: unterminated "
                                  "string";
    QTest::newRow("trailing comma") << QByteArray("{\"a\": 1,\n}")
                                    << "line 2, column 2 (offset 10): not valid JSON: object is "
                                       "missing after a comma";
    QTest::newRow("1e400")
        << QByteArray(kIssueExample).replace("[15,20,15,4,5,12]", "[15,20,1e400,4,5,12]")
        << "line 4, column 45 (offset 192): not valid JSON: illegal number";
    QTest::newRow("NaN")
        << QByteArray(kIssueExample).replace("[15,20,15,4,5,12]", "[15,20,NaN,4,5,12]")
        << "line 4, column 40 (offset 187): not valid JSON: illegal number";
    QTest::newRow("top level array")
        << QByteArray("[1, 2]") << "top level: must be a JSON object, got [1,2]";

    // Header.
    QTest::newRow("format missing")
        << issueWith({"format"}, QJsonValue::Undefined) << "format: a required key is missing";
    QTest::newRow("wrong format")
        << issueWith({"format"}, "balance-studio-motion")
        << "format: must be \"balance-studio-project\", got \"balance-studio-motion\"";
    QTest::newRow("version missing")
        << issueWith({"version"}, QJsonValue::Undefined) << "version: a required key is missing";
    QTest::newRow("newer version")
        << issueWith({"version"}, 4)
        << "version: the file is from a newer Balance Studio; supported versions: 1, 2, 3, got 4";
    QTest::newRow("version zero")
        << issueWith({"version"}, 0)
        << "version: unsupported version; supported versions: 1, 2, 3, got 0";
    QTest::newRow("version string")
        << issueWith({"version"}, "1") << "version: must be a whole number, got \"1\"";
    QTest::newRow("version fraction")
        << issueWith({"version"}, 1.5) << "version: must be a whole number, got 1.5";

    // Top-level keys.
    QTest::newRow("name not a string") << issueWith({"name"}, 7) << "name: must be a string, got 7";
    QTest::newRow("platform missing")
        << issueWith({"platform"}, QJsonValue::Undefined) << "platform: a required key is missing";
    QTest::newRow("platform a string")
        << issueWith({"platform"}, "g-balance")
        << "platform: must be an object such as {\"preset\": \"g-balance\"}, got \"g-balance\"";
    QTest::newRow("unknown preset")
        << issueWith({"platform", "preset"}, "h-balance")
        << "platform.preset: unknown preset; known presets: g-balance, got \"h-balance\"";
    QTest::newRow("preset not a string")
        << issueWith({"platform", "preset"}, 1) << "platform.preset: must be a string, got 1";
    QTest::newRow("unknown platform key")
        << issueWith({"platform", "velocity_limit"}, 50)
        << "platform.velocity_limit: unknown key; known keys here: preset, semi_regular, "
           "base_joints_mm, platform_joints_mm, home_height_mm, stroke_mm, velocity_limit_mm_s, "
           "acceleration_limit_mm_s2, min_speed_mm_s, limit_use_percent";

    // Custom geometry.
    QTest::newRow("base joints missing")
        << customWith({"platform", "base_joints_mm"}, QJsonValue::Undefined)
        << "platform.base_joints_mm: a required key is missing";
    QTest::newRow("stroke missing") << customWith({"platform", "stroke_mm"}, QJsonValue::Undefined)
                                    << "platform.stroke_mm: a required key is missing";
    QTest::newRow("velocity limit missing")
        << customWith({"platform", "velocity_limit_mm_s"}, QJsonValue::Undefined)
        << "platform.velocity_limit_mm_s: a required key is missing";
    QTest::newRow("five base joints")
        << customWith({"platform", "base_joints_mm"},
                      rows({array({1, 0, 0}), array({2, 0, 0}), array({3, 0, 0}), array({4, 0, 0}),
                            array({5, 0, 0})}))
        << "platform.base_joints_mm: must be a list of 6 points [x, y, z] (one per cylinder), "
           "got [[1,0,0],[2,0,0],[3,0,0],[4,0,0],[5,0,0]]";
    QTest::newRow("joint of two numbers")
        << customWith({"platform", "platform_joints_mm"},
                      rows({array({1, 0, 0}), array({2, 0}), array({3, 0, 0}), array({4, 0, 0}),
                            array({5, 0, 0}), array({6, 0, 0})}))
        << "platform.platform_joints_mm, cylinder 2: must be a list of 3 numbers [x, y, z], got "
           "[2,0]";
    QTest::newRow("absurd joint")
        << customWith({"platform", "base_joints_mm"},
                      rows({array({1, 0, 0}), array({2, 0, 0}), array({3, 0, 0}), array({4, 0, 0}),
                            array({5, 2e5, 0}), array({6, 0, 0})}))
        << "platform.base_joints_mm, cylinder 5, y: must be within \u00b1100000 mm, got 200000";
    QTest::newRow("zero-length leg")
        << customWith({"platform", "base_joints_mm"},
                      rows({array({150, 250, 480.5}), array({2, 0, 0}), array({3, 0, 0}),
                            array({4, 0, 0}), array({5, 0, 0}), array({6, 0, 0})}))
        << "platform: cylinder 1 has zero length at the home pose";
    QTest::newRow("semi_regular and joints")
        << customWith({"platform", "semi_regular"}, QJsonObject{})
        << "platform.semi_regular: give either semi_regular or base_joints_mm and "
           "platform_joints_mm, not both";
    QTest::newRow("semi_regular key missing")
        << issueWith({"platform", "semi_regular"}, QJsonObject{{"base_radius_mm", 600},
                                                               {"platform_radius_mm", 300},
                                                               {"base_half_spacing_deg", 5}})
        << "platform.semi_regular.platform_half_spacing_deg: a required key is missing";
    QTest::newRow("half spacing 60")
        << issueWith({"platform", "semi_regular"}, QJsonObject{{"base_radius_mm", 600},
                                                               {"platform_radius_mm", 300},
                                                               {"base_half_spacing_deg", 60},
                                                               {"platform_half_spacing_deg", 5}})
        << "platform.semi_regular.base_half_spacing_deg: must be below 60 deg, got 60";
    QTest::newRow("radius zero") << issueWith({"platform", "semi_regular"},
                                              QJsonObject{{"base_radius_mm", 0},
                                                          {"platform_radius_mm", 300},
                                                          {"base_half_spacing_deg", 5},
                                                          {"platform_half_spacing_deg", 5}})
                                 << "platform.semi_regular.base_radius_mm: must be positive, got 0";
    QTest::newRow("home height zero") << issueWith({"platform", "home_height_mm"}, 0)
                                      << "platform.home_height_mm: must be positive, got 0";
    QTest::newRow("home height absurd")
        << issueWith({"platform", "home_height_mm"}, 1e6)
        << "platform.home_height_mm: must be at most 100000 mm, got 1000000";

    // Stroke and limits.
    QTest::newRow("stroke min > max")
        << issueWith({"platform", "stroke_mm"}, array({800, 500}))
        << "platform.stroke_mm: the minimum must be below the maximum, got [800,500]";
    QTest::newRow("stroke min = max")
        << issueWith({"platform", "stroke_mm"}, array({600, 600}))
        << "platform.stroke_mm: the minimum must be below the maximum, got [600,600]";
    QTest::newRow("stroke one number")
        << issueWith({"platform", "stroke_mm"}, 800)
        << "platform.stroke_mm: must be a list of 2 numbers [min, max], got 800";
    QTest::newRow("stroke negative") << issueWith({"platform", "stroke_mm"}, array({-1, 800}))
                                     << "platform.stroke_mm, min: must be positive, got -1";
    QTest::newRow("stroke absurd")
        << issueWith({"platform", "stroke_mm"}, array({500, 1e7}))
        << "platform.stroke_mm, max: must be at most 1000000 mm, got 10000000";
    QTest::newRow("velocity limit zero") << issueWith({"platform", "velocity_limit_mm_s"}, 0)
                                         << "platform.velocity_limit_mm_s: must be positive, got 0";
    QTest::newRow("velocity limit negative, cylinder 3")
        << issueWith({"platform", "velocity_limit_mm_s"}, array({100, 100, -1, 100, 100, 100}))
        << "platform.velocity_limit_mm_s, cylinder 3: must be positive, got -1";
    QTest::newRow("velocity limit five numbers")
        << issueWith({"platform", "velocity_limit_mm_s"}, array({100, 100, 100, 100, 100}))
        << "platform.velocity_limit_mm_s: must be a number or a list of 6 numbers (one per "
           "cylinder), got [100,100,100,100,100]";
    QTest::newRow("velocity limit a string")
        << issueWith({"platform", "velocity_limit_mm_s"}, "fast")
        << "platform.velocity_limit_mm_s: must be a number or a list of 6 numbers (one per "
           "cylinder), got \"fast\"";
    QTest::newRow("velocity limit absurd")
        << issueWith({"platform", "velocity_limit_mm_s"}, 1e7)
        << "platform.velocity_limit_mm_s: must be at most 1000000 mm/s, got 10000000";
    QTest::newRow("acceleration limit zero")
        << issueWith({"platform", "acceleration_limit_mm_s2"}, 0)
        << "platform.acceleration_limit_mm_s2: must be positive, got 0";
    QTest::newRow("acceleration limit null, cylinder 6")
        << issueWith({"platform", "acceleration_limit_mm_s2"},
                     QJsonArray{400, 400, 400, 400, 400, QJsonValue::Null})
        << "platform.acceleration_limit_mm_s2, cylinder 6: must be a number, got null";
    QTest::newRow("min speed negative") << issueWith({"platform", "min_speed_mm_s"}, -10)
                                        << "platform.min_speed_mm_s: must be positive, got -10";

    // Via points.
    QTest::newRow("no via points")
        << issueWith({"via_points"}, QJsonValue::Undefined)
        << "via_points: a required key is missing (or give joint_via_points_mm)";
    QTest::newRow("both kinds of via points")
        << issueWith({"joint_via_points_mm"}, QJsonArray{})
        << "joint_via_points_mm: give either via_points or joint_via_points_mm, not both";
    QTest::newRow("via points not a list")
        << issueWith({"via_points"}, 3) << "via_points: must be a list of rows, got 3";
    QTest::newRow("one via point") << issueWith({"via_points"}, rows({array({0, 0, 0, 0, 0, 0})}))
                                   << "via_points: at least 2 via points are needed, got 1";
    QTest::newRow("zero via points") << issueWith({"via_points"}, QJsonArray{})
                                     << "via_points: at least 2 via points are needed, got 0";
    QTest::newRow("row of five")
        << issueWith({"via_points"}, rows({array({0, 0, 0, 0, 0, 0}), array({1, 2, 3, 4, 5})}))
        << "via point 2: must be a list of 6 numbers [x, y, z, roll, pitch, yaw], got [1,2,3,4,5]";
    QTest::newRow("row of seven")
        << issueWith({"via_points"},
                     rows({array({0, 0, 0, 0, 0, 0}), array({1, 2, 3, 4, 5, 6, 7})}))
        << "via point 2: must be a list of 6 numbers [x, y, z, roll, pitch, yaw], got "
           "[1,2,3,4,5,6,7]";
    QTest::newRow("row not a list")
        << issueWith({"via_points"}, QJsonArray{array({0, 0, 0, 0, 0, 0}), "up"})
        << "via point 2: must be a list of 6 numbers [x, y, z, roll, pitch, yaw], got \"up\"";
    QTest::newRow("string in a row")
        << issueWith({"via_points"},
                     rows({array({0, 0, 0, 0, 0, 0}), QJsonArray{1, 2, "3", 4, 5, 6}}))
        << "via point 2, z: must be a number, got \"3\"";
    QTest::newRow("absurd x") << issueWith({"via_points"}, rows({array({0, 0, 0, 0, 0, 0}),
                                                                 array({0, 0, 0, 0, 0, 0}),
                                                                 array({2e5, 0, 0, 0, 0, 0})}))
                              << "via point 3, x: must be within \u00b1100000 mm, got 200000";
    QTest::newRow("roll 200") << issueWith({"via_points"}, rows({array({0, 0, 0, 200, 0, 0}),
                                                                 array({0, 0, 0, 0, 0, 0})}))
                              << "via point 1, roll: must be within \u00b1180 deg, got 200";
    QTest::newRow("yaw -181") << issueWith({"via_points"}, rows({array({0, 0, 0, 0, 0, 0}),
                                                                 array({0, 0, 0, 0, 0, -181})}))
                              << "via point 2, yaw: must be within \u00b1180 deg, got -181";
    const QJsonArray jointRows =
        rows({array({657, 657, 657, 657, 657, 657}), array({700, 700, -5, 700, 700, 700})});
    QJsonObject joint = issueObject();
    joint.remove(QStringLiteral("via_points"));
    QTest::newRow("negative cylinder length")
        << text(with(joint, {"joint_via_points_mm"}, jointRows))
        << "via point 2, cylinder 3: must be positive, got -5";
    QTest::newRow("absurd cylinder length")
        << text(with(joint, {"joint_via_points_mm"},
                     rows({array({657, 657, 657, 657, 657, 2e6}),
                           array({657, 657, 657, 657, 657, 657})})))
        << "via point 1, cylinder 6: must be at most 1000000 mm, got 2000000";
    QTest::newRow("joint row of five")
        << text(with(
               joint, {"joint_via_points_mm"},
               rows({array({657, 657, 657, 657, 657}), array({657, 657, 657, 657, 657, 657})})))
        << "via point 1: must be a list of 6 cylinder lengths [L1, ..., L6], got "
           "[657,657,657,657,657]";

    // Boundary.
    QTest::newRow("boundary not an object")
        << issueWith({"boundary"}, 0) << "boundary: must be an object, got 0";
    QTest::newRow("unknown boundary key")
        << issueWith({"boundary", "start_velocity"}, 0)
        << "boundary.start_velocity: unknown key; known keys here: start_velocity_mm_s, "
           "end_velocity_mm_s, start_acceleration_mm_s2, end_acceleration_mm_s2";
    QTest::newRow("absurd boundary")
        << issueWith({"boundary", "end_acceleration_mm_s2"}, -2e6)
        << "boundary.end_acceleration_mm_s2: must be within \u00b11000000 mm/s^2, got -2000000";
    QTest::newRow("boundary, cylinder 4")
        << issueWith({"boundary", "start_velocity_mm_s"}, QJsonArray{0, 0, 0, true, 0, 0})
        << "boundary.start_velocity_mm_s, cylinder 4: must be a number, got true";

    // Time policy.
    QTest::newRow("time policy missing") << issueWith({"time_policy"}, QJsonValue::Undefined)
                                         << "time_policy: a required key is missing";
    QTest::newRow("time policy a string")
        << issueWith({"time_policy"}, "fixed") << "time_policy: must be an object, got \"fixed\"";
    QTest::newRow("kind missing") << issueWith({"time_policy", "kind"}, QJsonValue::Undefined)
                                  << "time_policy.kind: a required key is missing";
    QTest::newRow("unknown kind")
        << issueWith({"time_policy", "kind"}, "fastest")
        << "time_policy.kind: unknown kind; known kinds: fixed, weighted, min_speed, equal, got "
           "\"fastest\"";
    QTest::newRow("kind a number")
        << issueWith({"time_policy", "kind"}, 1) << "time_policy.kind: must be a string, got 1";
    QTest::newRow("unknown policy key")
        << issueWith({"time_policy", "total_time"}, 8)
        << "time_policy.total_time: unknown key; known keys here: kind, total_time_s, "
           "time_weight, jerk_weight";
    QTest::newRow("fixed without T")
        << issueWith({"time_policy", "total_time_s"}, QJsonValue::Undefined)
        << "time_policy.total_time_s: a required key is missing";
    QTest::newRow("equal without T") << issueWith({"time_policy"}, QJsonObject{{"kind", "equal"}})
                                     << "time_policy.total_time_s: a required key is missing";
    QTest::newRow("T zero") << issueWith({"time_policy", "total_time_s"}, 0)
                            << "time_policy.total_time_s: must be positive, got 0";
    QTest::newRow("T negative") << issueWith({"time_policy", "total_time_s"}, -8)
                                << "time_policy.total_time_s: must be positive, got -8";
    QTest::newRow("T absurd") << issueWith({"time_policy", "total_time_s"}, 2e5)
                              << "time_policy.total_time_s: must be at most 100000 s, got 200000";
    QTest::newRow("T a string") << issueWith({"time_policy", "total_time_s"}, "8 s")
                                << "time_policy.total_time_s: must be a number, got \"8 s\"";
    QTest::newRow("both weights zero")
        << issueWith({"time_policy"},
                     QJsonObject{{"kind", "weighted"}, {"time_weight", 0}, {"jerk_weight", 0}})
        << "time_policy: time_weight and jerk_weight cannot both be zero, got time_weight 0, "
           "jerk_weight 0";
    QTest::newRow("negative weight")
        << issueWith({"time_policy"}, QJsonObject{{"kind", "weighted"}, {"jerk_weight", -1e-5}})
        << "time_policy.jerk_weight: must not be negative, got -1e-05";
    QTest::newRow("absurd weight")
        << issueWith({"time_policy"}, QJsonObject{{"kind", "weighted"}, {"time_weight", 1e9}})
        << "time_policy.time_weight: must be at most 1000000, got 1000000000";

    // Virtual knots.
    QTest::newRow("unknown virtual knots")
        << issueWith({"virtual_knots"}, "middle")
        << "virtual_knots: must be \"midpoint\" or \"optimized\", got \"middle\"";
    QTest::newRow("virtual knots a number")
        << issueWith({"virtual_knots"}, 1) << "virtual_knots: must be a string, got 1";

    // Long values are shortened in the message.
    QTest::newRow("long value shortened")
        << issueWith({"name"}, QJsonArray{QString(100, QLatin1Char('a'))})
        << QStringLiteral("name: must be a string, got [\"") + QString(55, QLatin1Char('a')) +
               QStringLiteral("...");
    QTest::newRow("control characters escaped")
        << issueWith({"platform", "a\nb"}, "c\td")
        << "platform.a\\u000ab: unknown key; known keys here: preset, semi_regular, "
           "base_joints_mm, platform_joints_mm, home_height_mm, stroke_mm, velocity_limit_mm_s, "
           "acceleration_limit_mm_s2, min_speed_mm_s, limit_use_percent";
    QTest::newRow("control characters in a value")
        << issueWith({"time_policy", "kind"}, "fixed\n")
        << "time_policy.kind: unknown kind; known kinds: fixed, weighted, min_speed, equal, got "
           "\"fixed\\u000a\"";
}

void ProjectTest::badInput()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, message);
    QString error;
    QVERIFY(!parseProject(json, kSource, &error));
    QCOMPARE(error, kSource + QStringLiteral(": ") + message);
    QVERIFY(!error.contains(QLatin1Char('\n')));
}

void ProjectTest::damagedFilesNeverCrash()
{
    // Seeded, so that a failure can be replayed; every outcome is a project or one line.
    QRandomGenerator random(20240601);
    const QByteArray good = serializeProject(*parseProject(kFullGeometry, kSource, nullptr));
    const QByteArray alphabet = "{}[],:\"0123456789.-+eE \n\\aZ";
    int errors = 0;
    for (int round = 0; round < 3000; ++round) {
        QByteArray damaged = good;
        if (round < int(good.size())) {
            damaged.truncate(round);
        } else {
            const int edits = 1 + int(random.bounded(4));
            for (int e = 0; e < edits; ++e) {
                const qsizetype at = random.bounded(int(damaged.size()));
                damaged[at] = alphabet[random.bounded(int(alphabet.size()))];
            }
        }
        QString error;
        const auto project = parseProject(damaged, kSource, &error);
        if (!project) {
            ++errors;
            QVERIFY2(error.startsWith(kSource + QStringLiteral(": ")), qPrintable(error));
            QVERIFY2(!error.contains(QLatin1Char('\n')), qPrintable(error));
        }
    }
    QVERIFY(errors > 1000);
}

QTEST_GUILESS_MAIN(ProjectTest)
#include "tst_project.moc"
