// The scene link: Assimp reads the demo scenes and lists their nodes, unreadable files are clear
// errors (never a crash), and a project's "scene" object is read, written and checked against
// the file (missing, changed, unknown node) with one-line messages.
#include "model/project.h"
#include "model/scene_link.h"
#include "project_compare.h"
#include "test_files.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace bs;

namespace {

QString source(const char *path)
{
    return QStringLiteral(BS_SOURCE_DIR "/") + QLatin1String(path);
}

//! The surf example with its "scene" object replaced.
QByteArray surfWithScene(const QJsonValue &scene)
{
    QJsonObject root =
        QJsonDocument::fromJson(readAll(source("assets/examples/surf-waves.json"))).object();
    if (scene.isUndefined())
        root.remove(QStringLiteral("scene"));
    else
        root[QStringLiteral("scene")] = scene;
    return QJsonDocument(root).toJson();
}

} // namespace

class TestSceneLink : public QObject
{
    Q_OBJECT
private slots:
    void demoScenesHaveTheirNodes_data();
    void demoScenesHaveTheirNodes();
    void unreadableScenesAreErrors_data();
    void unreadableScenesAreErrors();
    void examplesLinkTheirScenes_data();
    void examplesLinkTheirScenes();
    void sceneRoundTrip();
    void badSceneObjects_data();
    void badSceneObjects();
    void linkProblemsAreNamed();
};

void TestSceneLink::demoScenesHaveTheirNodes_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QStringList>("nodes");
    QTest::newRow("surf") << source("assets/scenes/surf.gltf")
                          << QStringList{"surf_scene", "ocean", "surfboard", "wave_crest", "beach"};
    QTest::newRow("earthquake room")
        << source("assets/scenes/earthquake-room.gltf")
        << QStringList{"earthquake_room", "room_floor", "wall_north",
                       "table",           "bookshelf",  "ceiling_lamp"};
}

void TestSceneLink::demoScenesHaveTheirNodes()
{
    QFETCH(QString, file);
    QFETCH(QStringList, nodes);
    QString error;
    const auto scene = loadSceneInfo(file, &error);
    QVERIFY2(scene, qPrintable(error));
    for (const QString &node : nodes)
        QVERIFY2(scene->nodeNames.contains(node), qPrintable(scene->nodeNames.join(", ")));
    QCOMPARE(scene->sha256, *fileSha256(file, &error));
    QCOMPARE(scene->sha256.size(), 64);
    // Small, as the demo assets must be.
    QVERIFY(QFileInfo(file).size() < 200 * 1024);
}

void TestSceneLink::unreadableScenesAreErrors_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("contents");
    QTest::newRow("garbage gltf") << "scene.gltf" << QByteArray("{ this is not json");
    QTest::newRow("empty glb") << "scene.glb" << QByteArray();
    QTest::newRow("random fbx") << "scene.fbx" << QByteArray(4096, '\x5a');
    QTest::newRow("text file") << "notes.txt" << QByteArray("a shopping list\n");
    QTest::newRow("truncated gltf")
        << "cut.gltf" << readAll(source("assets/scenes/surf.gltf")).left(3000);
}

void TestSceneLink::unreadableScenesAreErrors()
{
    QFETCH(QString, name);
    QFETCH(QByteArray, contents);
    QTemporaryDir dir;
    const QString path = dir.filePath(name);
    writeAll(path, contents);
    QString error;
    QVERIFY(!loadSceneInfo(path, &error));
    QVERIFY2(error.startsWith(path + QStringLiteral(": cannot read the scene: ")),
             qPrintable(error));
    QVERIFY(!error.contains(QLatin1Char('\n')));

    QVERIFY(!loadSceneInfo(dir.filePath(QStringLiteral("absent.gltf")), &error));
    QVERIFY2(error.endsWith(QStringLiteral("the scene file does not exist")), qPrintable(error));
}

void TestSceneLink::examplesLinkTheirScenes_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("node");
    QTest::newRow("surf-waves") << "surf-waves.json"
                                << "surfboard";
    QTest::newRow("earthquake-room") << "earthquake-room.json"
                                     << "room_floor";
}

void TestSceneLink::examplesLinkTheirScenes()
{
    QFETCH(QString, file);
    QFETCH(QString, node);
    const QString path = QStringLiteral(BS_SOURCE_DIR "/assets/examples/") + file;
    QString error;
    const auto project = loadProject(path, &error);
    QVERIFY2(project, qPrintable(error));
    QVERIFY(project->scene);
    QCOMPARE(project->scene->platformNode, node);
    QCOMPARE(project->scene->cues.size(), std::size_t(3));
    QVERIFY2(checkSceneLink(*project->scene, path, &error), qPrintable(error));
    QCOMPARE(sceneLinkWarning(*project, path), QString());
    // The recorded hash is the file's (assets/scenes/make_scenes.py keeps them in step).
    QCOMPARE(project->scene->sha256, *fileSha256(resolveScenePath(*project->scene, path), &error));
    // Stored exactly as the writer writes it.
    QCOMPARE(QString::fromUtf8(serializeProject(*project)), QString::fromUtf8(readAll(path)));
    // And it plans.
    QVERIFY2(toPlanInput(*project, path, &error), qPrintable(error));
}

void TestSceneLink::sceneRoundTrip()
{
    const QJsonObject scene{
        {"file", "scenes/forest.glb"},
        {"platform_node", "path \"A\""},
        {"sha256", QString(64, QLatin1Char('a'))},
        {"cues", QJsonArray{QJsonObject{{"name", "bird"}, {"via_point", 2}, {"node", "tree"}},
                            QJsonObject{{"name", "end"}, {"via_point", 7}}}}};
    QString error;
    const auto project = parseProject(surfWithScene(scene), QStringLiteral("p.json"), &error);
    QVERIFY2(project, qPrintable(error));
    QVERIFY(project->scene);
    QCOMPARE(project->scene->file, QStringLiteral("scenes/forest.glb"));
    QCOMPARE(project->scene->platformNode, QStringLiteral("path \"A\""));
    QCOMPARE(project->scene->cues.size(), std::size_t(2));
    QCOMPARE(project->scene->cues[0].node, QStringLiteral("tree"));
    QCOMPARE(project->scene->cues[1].viaPoint, 7);
    QVERIFY(project->extra.isEmpty());
    const QByteArray written = serializeProject(*project);
    const auto again = parseProject(written, QStringLiteral("p.json"), &error);
    QVERIFY2(again, qPrintable(error));
    QCOMPARE(test::firstDifference(*project, *again), QString());
    QCOMPARE(serializeProject(*again), written);

    // Without a scene there is no "scene" key.
    const auto none =
        parseProject(surfWithScene(QJsonValue::Undefined), QStringLiteral("p.json"), &error);
    QVERIFY2(none, qPrintable(error));
    QVERIFY(!none->scene);
    QVERIFY(!serializeProject(*none).contains("\"scene\""));
}

void TestSceneLink::badSceneObjects_data()
{
    QTest::addColumn<QJsonValue>("scene");
    QTest::addColumn<QString>("message");
    const QJsonObject good{{"file", "a.glb"}, {"platform_node", "board"}};
    auto with = [&good](const char *key, const QJsonValue &value) {
        QJsonObject o = good;
        if (value.isUndefined())
            o.remove(QLatin1String(key));
        else
            o[QLatin1String(key)] = value;
        return QJsonValue(o);
    };
    QTest::newRow("not an object")
        << QJsonValue("a.glb") << "p.json: scene: must be an object, got \"a.glb\"";
    QTest::newRow("no file") << with("file", QJsonValue::Undefined)
                             << "p.json: scene.file: a required key is missing";
    QTest::newRow("empty node") << with("platform_node", "")
                                << "p.json: scene.platform_node: must not be empty, got \"\"";
    QTest::newRow("unknown key") << with("offset_mm", 3)
                                 << "p.json: scene.offset_mm: unknown key; known keys here: file, "
                                    "platform_node, sha256, cues";
    QTest::newRow("bad hash") << with("sha256", "abc")
                              << "p.json: scene.sha256: must be 64 lower-case hexadecimal digits, "
                                 "got \"abc\"";
    QTest::newRow("cues not a list")
        << with("cues", 3) << "p.json: scene.cues: must be a list of cues, got 3";
    QTest::newRow("cue past the end")
        << with("cues", QJsonArray{QJsonObject{{"name", "x"}, {"via_point", 8}}})
        << "p.json: scene.cues, cue 1, via_point: must be a via point from 1 to 7, got 8";
    QTest::newRow("cue via point 0")
        << with("cues", QJsonArray{QJsonObject{{"name", "x"}, {"via_point", 1}},
                                   QJsonObject{{"name", "y"}, {"via_point", 0}}})
        << "p.json: scene.cues, cue 2, via_point: must be a via point from 1 to 7, got 0";
    QTest::newRow("cue without name")
        << with("cues", QJsonArray{QJsonObject{{"via_point", 2}}})
        << "p.json: scene.cues, cue 1, name: a required key is missing";
}

void TestSceneLink::badSceneObjects()
{
    QFETCH(QJsonValue, scene);
    QFETCH(QString, message);
    QString error;
    QVERIFY(!parseProject(surfWithScene(scene), QStringLiteral("p.json"), &error));
    QCOMPARE(error, message);
}

void TestSceneLink::linkProblemsAreNamed()
{
    QTemporaryDir dir;
    QVERIFY(
        QFile::copy(source("assets/scenes/surf.gltf"), dir.filePath(QStringLiteral("surf.gltf"))));
    const QString projectPath = dir.filePath(QStringLiteral("p.json"));
    QString error;
    auto project = parseProject(
        surfWithScene(QJsonObject{{"file", "surf.gltf"}, {"platform_node", "surfboard"}}),
        projectPath, &error);
    QVERIFY2(project, qPrintable(error));
    QVERIFY2(checkSceneLink(*project->scene, projectPath, &error), qPrintable(error));

    SceneLink link = *project->scene;
    link.platformNode = QStringLiteral("X");
    QVERIFY(!checkSceneLink(link, projectPath, &error));
    QCOMPARE(error, projectPath +
                        QStringLiteral(": scene.platform_node: the scene has no node named \"X\""));

    link = *project->scene;
    link.cues.push_back({QStringLiteral("gull"), 2, QStringLiteral("seagull")});
    QVERIFY(!checkSceneLink(link, projectPath, &error));
    QCOMPARE(error, projectPath +
                        QStringLiteral(
                            ": scene.cues, cue 1, node: the scene has no node named \"seagull\""));

    link = *project->scene;
    link.file = QStringLiteral("missing.gltf");
    QVERIFY(!checkSceneLink(link, projectPath, &error));
    QVERIFY2(error.startsWith(
                 projectPath +
                 QStringLiteral(": scene.file: the scene file \"missing.gltf\" does not exist")),
             qPrintable(error));
    Project withMissing = *project;
    withMissing.scene = link;
    QCOMPARE(sceneLinkWarning(withMissing, projectPath), error);

    // A changed scene: the recorded hash no longer matches.
    link = *project->scene;
    link.sha256 = *fileSha256(dir.filePath(QStringLiteral("surf.gltf")), &error);
    QVERIFY2(checkSceneLink(link, projectPath, &error), qPrintable(error));
    QFile scene(dir.filePath(QStringLiteral("surf.gltf")));
    QVERIFY(scene.open(QIODevice::Append));
    scene.write("\n");
    scene.close();
    QVERIFY(!checkSceneLink(link, projectPath, &error));
    QVERIFY2(
        error.startsWith(
            projectPath +
            QStringLiteral(
                ": scene.sha256: the scene file \"surf.gltf\" has changed since it was linked")),
        qPrintable(error));
}

QTEST_GUILESS_MAIN(TestSceneLink)
#include "tst_scene_link.moc"
