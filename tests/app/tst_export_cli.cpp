// balance-studio --export / --verify / --report as a script runs them: no display, one line per
// written file, one clear stderr line and a non-zero exit for every kind of bad input, and nothing
// half-written left behind.
#include "app_run.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace Qt::StringLiterals;
using app_test::example;
using app_test::readAll;
using app_test::Run;
using app_test::runApp;
using app_test::writeAll;

class TestExportCli : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void exportAndVerify_data();
    void exportAndVerify();
    void verifyJson();
    void verifyFailures();
    void badUsage_data();
    void badUsage();
    void badInput_data();
    void badInput();
    void planWarnsAboutAMissingScene();
    void report_data();
    void report();

private:
    QString projectWithScene(const QString &name, const QJsonObject &scene);
    QString projectWithoutScene(const QString &name);
    QTemporaryDir m_dir;
};

void TestExportCli::initTestCase()
{
    QVERIFY2(QFileInfo::exists(QStringLiteral(BS_APP_BINARY)), BS_APP_BINARY);
    QVERIFY(m_dir.isValid());
}

QString TestExportCli::projectWithScene(const QString &name, const QJsonObject &scene)
{
    QJsonObject root = QJsonDocument::fromJson(readAll(example("surf-waves.json"))).object();
    root[u"scene"_s] = scene;
    const QString path = m_dir.filePath(name);
    writeAll(path, QJsonDocument(root).toJson());
    return path;
}

//! The paper's Table 3 example with its scene link taken out.
QString TestExportCli::projectWithoutScene(const QString &name)
{
    QJsonObject root = QJsonDocument::fromJson(readAll(example("paper-table3.json"))).object();
    root.remove(u"scene"_s);
    const QString path = m_dir.filePath(name);
    writeAll(path, QJsonDocument(root).toJson());
    return path;
}

void TestExportCli::exportAndVerify_data()
{
    QTest::addColumn<QString>("project");
    QTest::addColumn<QString>("output");
    QTest::addColumn<QStringList>("extra");
    for (const char *file :
         {"paper-table2.json", "paper-table3.json", "surf-waves.json", "earthquake-room.json"}) {
        const QString base = QString::fromLatin1(file).chopped(5);
        QTest::addRow("%s, motion", file)
            << example(file) << base + u".motion.json"_s << QStringList{};
        QTest::addRow("%s, csv", file) << example(file) << base + u".csv"_s << QStringList{};
        QTest::addRow("%s, csv by --format", file)
            << example(file) << base + u".txt"_s << QStringList{u"--format"_s, u"csv"_s};
        // Every bundled example links a scene (the paper's examples the surf scene of its
        // Figure 5), so every one exports in every format.
        QTest::addRow("%s, gltf", file) << example(file) << base + u".glb"_s << QStringList{};
    }
    QTest::newRow("rate 1000") << example("earthquake-room.json") << u"quake-1000.json"_s
                               << QStringList{u"--rate"_s, u"1000"_s};
    QTest::newRow("rate 10, gltf") << example("surf-waves.json") << u"surf-10.glb"_s
                                   << QStringList{u"--rate"_s, u"10"_s, u"--format"_s, u"gltf"_s};
    QTest::newRow("scene override")
        << example("surf-waves.json") << u"override.json"_s
        << QStringList{u"--scene"_s, QStringLiteral(BS_SOURCE_DIR "/assets/scenes/surf.gltf")};
}

void TestExportCli::exportAndVerify()
{
    QFETCH(QString, project);
    QFETCH(QString, output);
    QFETCH(QStringList, extra);
    const QString path = m_dir.filePath(output);
    const Run exported = runApp(QStringList{u"--export"_s, path, u"--project"_s, project} + extra);
    QCOMPARE(exported.exitCode, 0);
    QVERIFY2(exported.err.isEmpty(), qPrintable(exported.describe()));
    QVERIFY2(exported.out.startsWith("Wrote the ") && exported.out.contains(path.toUtf8()),
             qPrintable(exported.describe()));
    QCOMPARE(exported.out.count('\n'), 1);
    QVERIFY(QFileInfo::exists(path));

    const Run verified = runApp({u"--verify"_s, path});
    QVERIFY2(verified.exitCode == 0, qPrintable(verified.describe()));
    QVERIFY2(verified.out.contains(": passed: "), qPrintable(verified.describe()));
    QVERIFY(verified.err.isEmpty());
}

void TestExportCli::verifyJson()
{
    const QString path = m_dir.filePath(u"json.motion.json"_s);
    QCOMPARE(runApp({u"--export"_s, path, u"--project"_s, example("surf-waves.json")}).exitCode, 0);
    Run run = runApp({u"--verify"_s, path, u"--json"_s});
    QCOMPARE(run.exitCode, 0);
    QJsonObject o = QJsonDocument::fromJson(run.out).object();
    QCOMPARE(o[u"status"_s].toString(), u"ok"_s);
    QCOMPARE(o[u"kind"_s].toString(), u"motion"_s);
    QCOMPARE(o[u"samples"_s].toInt(), 1201);
    QCOMPARE(o[u"rate_hz"_s].toDouble(), 100.0);
    QVERIFY(o[u"scene"_s].toString().endsWith(u"assets/scenes/surf.gltf"_s));
    QCOMPARE(o[u"samples_sha256"_s].toString().size(), 64);

    // A limit lowered in the file: failed, with the violation's parts.
    QByteArray data = readAll(path);
    data.replace("\"velocity_limit_mm_s\": [100, 100, 100, 100, 100, 100]",
                 "\"velocity_limit_mm_s\": [10, 100, 100, 100, 100, 100]");
    writeAll(path, data);
    run = runApp({u"--verify"_s, path, u"--json"_s});
    QCOMPARE(run.exitCode, 1);
    QCOMPARE(run.errLines().size(), 1);
    o = QJsonDocument::fromJson(run.out).object();
    QCOMPARE(o[u"status"_s].toString(), u"failed"_s);
    const QJsonObject v = o[u"violation"_s].toObject();
    QCOMPARE(v[u"cylinder"_s].toInt(), 1);
    QCOMPARE(v[u"quantity"_s].toString(), u"velocity"_s);
    QCOMPARE(v[u"limit"_s].toDouble(), 10.0);
    QVERIFY(v[u"value"_s].toDouble() > 10.0);
    QVERIFY(v[u"time_s"_s].isDouble());
}

void TestExportCli::verifyFailures()
{
    const QString path = m_dir.filePath(u"fail.csv"_s);
    QCOMPARE(runApp({u"--export"_s, path, u"--project"_s, example("paper-table3.json")}).exitCode,
             0);
    const QByteArray good = readAll(path);
    struct Case
    {
        QByteArray data;
        const char *mentions;
    };
    QByteArray flipped = good;
    flipped.replace("\n4.000000,", "\n4.000000,1");
    const Case cases[] = {
        {flipped, "the samples do not match their checksum"},
        {good.left(good.size() - 30), "the samples do not match their checksum"},
        {QByteArray("{\"format\": \"something-else\"}"),
         "format: must be \"balance-studio-motion\""},
        {QByteArray("PK\x03\x04 zip"), "not a Balance Studio motion file"},
    };
    for (const Case &c : cases) {
        writeAll(path, c.data);
        const Run run = runApp({u"--verify"_s, path});
        QCOMPARE(run.exitCode, 1);
        QVERIFY(run.out.isEmpty());
        QCOMPARE(run.errLines().size(), 1);
        QVERIFY2(run.err.contains(c.mentions), qPrintable(run.describe()));
    }
    const Run missing = runApp({u"--verify"_s, m_dir.filePath(u"absent.json"_s)});
    QCOMPARE(missing.exitCode, 1);
    QVERIFY2(missing.err.contains("cannot be read (No such file or directory)"),
             qPrintable(missing.describe()));
}

void TestExportCli::badUsage_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("mentions");
    const QString p = example("paper-table3.json");
    const QString out = u"OUT/m.json"_s;
    QTest::newRow("rate too low") << QStringList{u"--export"_s, out,   u"--project"_s, p,
                                                 u"--rate"_s,   u"5"_s}
                                  << "--rate";
    QTest::newRow("rate too high")
        << QStringList{u"--export"_s, out, u"--project"_s, p, u"--rate=2000"_s} << "2000";
    QTest::newRow("rate not a number")
        << QStringList{u"--export"_s, out, u"--project"_s, p, u"--rate"_s, u"fast"_s} << "fast";
    QTest::newRow("unknown format")
        << QStringList{u"--export"_s, out, u"--project"_s, p, u"--format"_s, u"xml"_s} << "xml";
    QTest::newRow("gltf needs .glb or .gltf")
        << QStringList{u"--export"_s, u"OUT/m.json"_s, u"--project"_s, p, u"--format=gltf"_s}
        << ".gltf";
    QTest::newRow("export without project") << QStringList{u"--export"_s, out} << "--project";
    QTest::newRow("rate without export")
        << QStringList{u"--plan"_s, p, u"--rate"_s, u"50"_s} << "--export";
    QTest::newRow("export and verify")
        << QStringList{u"--export"_s, out, u"--project"_s, p, u"--verify"_s, out}
        << "cannot be combined";
    QTest::newRow("report as jpg")
        << QStringList{u"--report"_s, u"OUT/r.jpg"_s, u"--project"_s, p} << ".png";
}

void TestExportCli::badUsage()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, mentions);
    arguments.replaceInStrings(u"OUT/"_s, m_dir.filePath(u"usage/"_s));
    QVERIFY(QDir(m_dir.path()).mkpath(u"usage"_s));
    const Run run = runApp(arguments);
    QCOMPARE(run.exitCode, 2);
    QCOMPARE(run.errLines().size(), 1);
    QVERIFY2(run.err.contains(mentions.toUtf8()), qPrintable(run.describe()));
    QCOMPARE(QDir(m_dir.filePath(u"usage"_s)).entryList(QDir::NoDotAndDotDot | QDir::AllEntries),
             QStringList());
}

void TestExportCli::badInput_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("mentions");
    const QString scene = QStringLiteral(BS_SOURCE_DIR "/assets/scenes/surf.gltf");
    const QString missingScene = projectWithScene(
        u"missing-scene.json"_s, {{"file", "nowhere.gltf"}, {"platform_node", "surfboard"}});
    const QString wrongNode =
        projectWithScene(u"wrong-node.json"_s, {{"file", scene}, {"platform_node", "raft"}});
    const QString changed =
        projectWithScene(u"changed.json"_s, {{"file", scene},
                                             {"platform_node", "surfboard"},
                                             {"sha256", QString(64, QLatin1Char('0'))}});
    const QString garbage = m_dir.filePath(u"garbage.glb"_s);
    writeAll(garbage, "not a scene at all");
    const QString p3 = example("paper-table3.json");
    const QString unlinked = projectWithoutScene(u"no-scene.json"_s);
    const QString out = u"OUT/m.json"_s;
    QTest::newRow("output folder missing")
        << QStringList{u"--export"_s, m_dir.filePath(u"no/such/folder/m.json"_s), u"--project"_s,
                       p3}
        << 1 << "does not exist";
    QTest::newRow("output is a folder")
        << QStringList{u"--export"_s, m_dir.filePath(u"input"_s), u"--project"_s, p3} << 1
        << "is a folder";
    QTest::newRow("project missing")
        << QStringList{u"--export"_s, out, u"--project"_s, m_dir.filePath(u"nope.json"_s)} << 1
        << "cannot be read (No such file or directory)";
    QTest::newRow("infeasible plan")
        << QStringList{u"--export"_s, out, u"--project"_s, p3, u"--total-time"_s, u"2"_s} << 3
        << "nothing written";
    QTest::newRow("missing scene")
        << QStringList{u"--export"_s, out, u"--project"_s, missingScene} << 1
        << "scene.file: the scene file \"nowhere.gltf\" does not exist";
    QTest::newRow("node the scene lacks")
        << QStringList{u"--export"_s, out, u"--project"_s, wrongNode} << 1
        << "scene.platform_node: the scene has no node named \"raft\"";
    QTest::newRow("changed scene") << QStringList{u"--export"_s, out, u"--project"_s, changed} << 1
                                   << "has changed since it was linked";
    QTest::newRow("unreadable --scene")
        << QStringList{u"--export"_s, out,    u"--project"_s, example("surf-waves.json"),
                       u"--scene"_s,  garbage}
        << 1 << "cannot read the scene";
    QTest::newRow("gltf without a scene")
        << QStringList{u"--export"_s, u"OUT/m.glb"_s, u"--project"_s, unlinked} << 1
        << "needs a scene";
    QTest::newRow("--scene without a link")
        << QStringList{u"--export"_s, out, u"--project"_s, unlinked, u"--scene"_s, scene} << 1
        << "links no scene";
}

void TestExportCli::badInput()
{
    QFETCH(QStringList, arguments);
    QFETCH(int, exitCode);
    QFETCH(QString, mentions);
    const QString folder = m_dir.filePath(u"input"_s);
    QVERIFY(QDir(m_dir.path()).mkpath(u"input"_s));
    arguments.replaceInStrings(u"OUT/"_s, folder + QLatin1Char('/'));
    const Run run = runApp(arguments);
    QCOMPARE(run.exitCode, exitCode);
    QVERIFY(run.out.isEmpty());
    QCOMPARE(run.errLines().size(), 1);
    QVERIFY2(run.err.contains(mentions.toUtf8()), qPrintable(run.describe()));
    QCOMPARE(QDir(folder).entryList(QDir::NoDotAndDotDot | QDir::AllEntries), QStringList());
}

void TestExportCli::planWarnsAboutAMissingScene()
{
    const QString project = projectWithScene(u"plan-missing-scene.json"_s,
                                             {{"file", "gone.glb"}, {"platform_node", "board"}});
    const Run run = runApp({u"--plan"_s, project});
    QCOMPARE(run.exitCode, 0);
    QCOMPARE(run.errLines().size(), 1);
    QVERIFY2(run.err.startsWith("warning: ") &&
                 run.err.contains("scene.file: the scene file \"gone.glb\" does not exist"),
             qPrintable(run.describe()));
    QVERIFY(run.out.contains("feasible"));
}

void TestExportCli::report_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("magic");
    QTest::newRow("png") << u"report.png"_s << QByteArray("\x89PNG");
    QTest::newRow("pdf") << u"report.pdf"_s << QByteArray("%PDF");
}

void TestExportCli::report()
{
    QFETCH(QString, file);
    QFETCH(QByteArray, magic);
    const QString path = m_dir.filePath(file);
    const Run run = runApp({u"--report"_s, path, u"--project"_s, example("surf-waves.json")});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    QVERIFY2(run.out.startsWith("Wrote the report "), qPrintable(run.describe()));
    const QByteArray data = readAll(path);
    QVERIFY(data.startsWith(magic));
    QVERIFY(data.size() > 10000);
}

QTEST_GUILESS_MAIN(TestExportCli)
#include "tst_export_cli.moc"
