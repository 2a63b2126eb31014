// --import-recording REC --out PROJECT (issue 13), run as a script runs it: a recording written
// here becomes a project whose via points are the body's known displacement, which plans, exports
// and verifies; the summary and --json name the via points, the duration, the clamped via points
// and the bridged gaps; every newcomer's mistake is one line and exit 2, a bad recording or an
// unwritable --out one line and exit 1, and neither writes anything.
#include "app_run.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace Qt::StringLiterals;
using app_test::Run;
using app_test::runApp;

namespace {

//! A recording in the D-Flow style [m]: a person standing (X right, Y up, Z backward) whose whole
//! body moves `rightMmPerS` to the right, the trunk rolled `rollDeg` and pitched 1 deg, at 50 Hz
//! for `seconds`. `badLine` (a data line, from 1) gets `badCell` in LKnee.PosY.
QByteArray recording(double seconds, double rightMmPerS, double rollDeg = 0.0, int badLine = 0,
                     const QByteArray &badCell = {})
{
    const QByteArrayList joints = {"LHip", "RHip", "LKnee", "RKnee", "LAnkle", "RAnkle"};
    const double base[6][3] = {{-0.1, 0.9, 0},    {0.1, 0.9, 0},      {-0.1, 0.5, -0.02},
                               {0.1, 0.5, -0.02}, {-0.1, 0.08, 0.05}, {0.1, 0.08, 0.05}};
    QByteArray text = "# A person standing, moved as one (written by tst_cli_import)\nTimeStamp";
    for (const QByteArray &joint : joints)
        for (const char *axis : {".PosX", ".PosY", ".PosZ"})
            text += '\t' + joint + axis;
    text += "\tTrunk.Roll\tTrunk.Pitch\n";
    const int samples = int(std::lround(seconds * 50)) + 1;
    for (int k = 0; k < samples; ++k) {
        const double t = k / 50.0;
        QByteArrayList row{QByteArray::number(t, 'f', 3)};
        for (int j = 0; j < 6; ++j) {
            row << QByteArray::number(base[j][0] + 0.001 * rightMmPerS * t, 'f', 6);
            row << (j == 2 && k + 1 == badLine ? badCell : QByteArray::number(base[j][1], 'f', 6));
            row << QByteArray::number(base[j][2], 'f', 6);
        }
        row << QByteArray::number(rollDeg, 'f', 4) << "1.0000";
        text += row.join('\t') + '\n';
    }
    return text;
}

QJsonObject jsonOf(const QByteArray &text)
{
    return QJsonDocument::fromJson(text).object();
}

QJsonObject readJson(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return jsonOf(file.readAll());
}

} // namespace

class TestCliImport : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void importsTheKnownDisplacement();
    void importedProjectPlansExportsAndVerifies();
    void bundledRecordingPlansExportsAndVerifies();
    void optionsReachTheImport();
    void jsonSummary();
    void clampedViaPointsAndGapsAreListed();
    void usageMistakes_data();
    void usageMistakes();
    void badInput_data();
    void badInput();
    void summaryInChinese();
    void helpAndManPageTellOfImport();

private:
    QString write(const QString &name, const QByteArray &content);
    QTemporaryDir m_dir;
    QString m_recording; //!< 10.5 s, 5 mm/s to the right, roll 2 deg
};

QString TestCliImport::write(const QString &name, const QByteArray &content)
{
    const QString path = m_dir.filePath(name);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
        file.write(content) != content.size())
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

void TestCliImport::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_recording = write(u"walk.tsv"_s, recording(10.5, 5.0, 2.0));
}

void TestCliImport::importsTheKnownDisplacement()
{
    // 5 mm/s to the right is y = -5 t mm on the platform's axes (y left); the roll as recorded,
    // the pitch 1 deg; via points every second up to 10 s, the last 0.5 s dropped.
    const QString out = m_dir.filePath(u"walk.json"_s);
    const Run run = runApp({u"--import-recording"_s, m_recording, u"--out"_s, out});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    QVERIFY2(run.err.isEmpty(), run.err.constData());
    const QString text = QString::fromUtf8(run.out);
    for (const QString &part :
         {u"11 via points"_s, u"every 1 s"_s, u"10.000 s"_s, u"Clamped: none"_s,
          u"Gaps bridged by the reader: 0"_s, u"last 0.500 s"_s, out})
        QVERIFY2(text.contains(part), qPrintable(part + u" not in: "_s + text));
    const QJsonObject project = readJson(out);
    const QJsonArray rows = project[u"via_points"_s].toArray();
    QCOMPARE(rows.size(), 11);
    for (int i = 0; i < 11; ++i) {
        const QJsonArray row = rows[i].toArray();
        const double expected[6] = {0, -5.0 * i, 0, 2, 1, 0};
        for (int c = 0; c < 6; ++c)
            QVERIFY2(std::abs(row[c].toDouble() - expected[c]) < 1e-6,
                     qPrintable(u"via point %1, column %2: %3"_s.arg(i + 1).arg(c + 1).arg(
                         row[c].toDouble())));
    }
    const QJsonArray timing = project[u"via_point_timing"_s].toArray();
    QCOMPARE(timing.size(), 11);
    for (int i = 0; i < 11; ++i)
        QCOMPARE(timing[i].toObject()[u"arrival_s"_s].toDouble(), double(i));
    const QJsonObject policy = project[u"time_policy"_s].toObject();
    QCOMPARE(policy[u"kind"_s].toString(), u"fixed"_s);
    QCOMPARE(policy[u"total_time_s"_s].toDouble(), 10.0);
    const QJsonObject provenance = project[u"recording_import"_s].toObject();
    QCOMPARE(provenance[u"recording"_s].toString(), QDir(m_recording).absolutePath());
    QCOMPARE(provenance[u"interval_s"_s].toDouble(), 1.0);
    QCOMPARE(provenance[u"thigh_fraction"_s].toDouble(), 0.39);
    QCOMPARE(provenance[u"calf_fraction"_s].toDouble(), 0.42);
}

void TestCliImport::importedProjectPlansExportsAndVerifies()
{
    const QString out = m_dir.filePath(u"planned.json"_s);
    Run run = runApp({u"--import-recording"_s, m_recording, u"--out"_s, out});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    run = runApp({u"--plan"_s, out, u"--json"_s});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    const QJsonObject plan = jsonOf(run.out);
    QCOMPARE(plan[u"status"_s].toString(), u"ok"_s);
    const QJsonArray arrivals = plan[u"arrival_times_s"_s].toArray();
    QCOMPARE(arrivals.size(), 11);
    for (int i = 0; i < 11; ++i)
        QVERIFY(std::abs(arrivals[i].toDouble() - i) < 1e-9);
    const QString motion = m_dir.filePath(u"planned.motion.json"_s);
    run = runApp({u"--export"_s, motion, u"--project"_s, out});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    run = runApp({u"--verify"_s, motion});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
}

void TestCliImport::bundledRecordingPlansExportsAndVerifies()
{
    // The bundled synthetic weight shift (60 s at 50 Hz, two bridged losses): 61 via points,
    // none clamped, a feasible plan whose export passes --verify.
    const QString rec = app_test::example("weight-shift.tsv");
    const QString out = m_dir.filePath(u"weight-shift.json"_s);
    Run run = runApp({u"--import-recording"_s, rec, u"--out"_s, out, u"--json"_s});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    const QJsonObject summary = jsonOf(run.out);
    QCOMPARE(summary[u"via_points"_s].toInt(), 61);
    QCOMPARE(summary[u"total_time_s"_s].toDouble(), 60.0);
    QVERIFY(summary[u"clamped"_s].toArray().isEmpty());
    QCOMPARE(summary[u"gaps"_s].toArray().size(), 2);
    QCOMPARE(summary[u"notes"_s].toArray().size(), 3); // the two gaps, the tilted start
    run = runApp({u"--plan"_s, out});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    const QString motion = m_dir.filePath(u"weight-shift.motion.json"_s);
    run = runApp({u"--export"_s, motion, u"--project"_s, out});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    run = runApp({u"--verify"_s, motion});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
}

void TestCliImport::optionsReachTheImport()
{
    const QString out = m_dir.filePath(u"options.json"_s);
    const Run run = runApp({u"--import-recording"_s, m_recording, u"--out="_s + out,
                            u"--interval=0.5"_s, u"--segment-table"_s, u"de-leva"_s, u"--gain"_s,
                            u"2"_s, u"--tilt-gain"_s, u"0.5"_s, u"--preset"_s, u"g-balance"_s});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    QVERIFY2(run.out.contains("22 via points") && run.out.contains("every 0.5 s"),
             run.out.constData());
    const QJsonObject project = readJson(out);
    const QJsonArray rows = project[u"via_points"_s].toArray();
    QCOMPARE(rows.size(), 22); // 0, 0.5, ..., 10.5 s: no partial interval left
    // Via point 5 at 2 s: y = -2 * 5 * 2 = -20 mm, roll 0.5 * 2 = 1 deg, pitch 0.5 deg.
    const QJsonArray row = rows[4].toArray();
    QVERIFY(std::abs(row[1].toDouble() + 20.0) < 1e-6);
    QVERIFY(std::abs(row[3].toDouble() - 1.0) < 1e-6);
    QVERIFY(std::abs(row[4].toDouble() - 0.5) < 1e-6);
    QCOMPARE(project[u"platform"_s].toObject()[u"preset"_s].toString(), u"g-balance"_s);
    const QJsonObject p = project[u"recording_import"_s].toObject();
    QCOMPARE(p[u"interval_s"_s].toDouble(), 0.5);
    QCOMPARE(p[u"thigh_fraction"_s].toDouble(), 0.4095);
    QCOMPARE(p[u"calf_fraction"_s].toDouble(), 0.4459);
    QCOMPARE(p[u"translation_gain"_s].toDouble(), 2.0);
    QCOMPARE(p[u"tilt_gain"_s].toDouble(), 0.5);
}

void TestCliImport::jsonSummary()
{
    const QString out = m_dir.filePath(u"json.json"_s);
    const Run run = runApp({u"--import-recording"_s, m_recording, u"--out"_s, out, u"--json"_s});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    const QJsonObject summary = jsonOf(run.out);
    QCOMPARE(summary[u"status"_s].toString(), u"ok"_s);
    QCOMPARE(summary[u"via_points"_s].toInt(), 11);
    QCOMPARE(summary[u"interval_s"_s].toDouble(), 1.0);
    QCOMPARE(summary[u"total_time_s"_s].toDouble(), 10.0);
    QCOMPARE(summary[u"recording_duration_s"_s].toDouble(), 10.5);
    QCOMPARE(summary[u"project_file"_s].toString(), out);
    QCOMPARE(summary[u"recording_file"_s].toString(), m_recording);
    QVERIFY(summary[u"clamped"_s].isArray() && summary[u"clamped"_s].toArray().isEmpty());
    QVERIFY(summary[u"gaps"_s].isArray() && summary[u"gaps"_s].toArray().isEmpty());
    QCOMPARE(summary[u"notes"_s].toArray().size(), 2); // the tilted start, the dropped 0.5 s
}

void TestCliImport::clampedViaPointsAndGapsAreListed()
{
    // 60 mm/s to the right for 6 s, times 5: 300 mm at 1 s, far beyond the stroke from via point
    // 2 on. A NaN in line 100 (t = 1.98 s) is one frame the reader bridges.
    const QString rec = write(u"far.tsv"_s, recording(6.0, 60.0, 0.0, 100, "NaN"));
    const QString out = m_dir.filePath(u"far.json"_s);
    Run run = runApp({u"--import-recording"_s, rec, u"--out"_s, out, u"--gain"_s, u"5"_s});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    QVERIFY2(run.out.contains("Clamped into the stroke: 6 via points (2, 3, 4, 5, 6, 7)"),
             run.out.constData());
    QVERIFY2(run.out.contains("Gaps bridged by the reader: 1"), run.out.constData());
    QVERIFY2(run.out.contains("Via point 2 at 1.000 s: clamped to "), run.out.constData());
    QVERIFY2(run.out.contains("LKnee.PosY"), run.out.constData());

    run = runApp({u"--import-recording"_s, rec, u"--out"_s, out, u"--gain"_s, u"5"_s, u"--json"_s});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    const QJsonObject summary = jsonOf(run.out);
    const QJsonArray clamped = summary[u"clamped"_s].toArray();
    QCOMPARE(clamped.size(), 6);
    double previousShare = 1.0;
    for (int i = 0; i < clamped.size(); ++i) {
        const QJsonObject c = clamped[i].toObject();
        QCOMPARE(c[u"via_point"_s].toInt(), i + 2);
        QCOMPARE(c[u"time_s"_s].toDouble(), double(i + 1));
        const double scale = c[u"scale"_s].toDouble();
        // The further the body went, the smaller the share kept; what was given up is the rest.
        QVERIFY2(scale > 0 && scale < previousShare, qPrintable(QString::number(scale)));
        previousShare = scale;
        QVERIFY(std::abs(c[u"shift_mm"_s].toDouble() - (1 - scale) * 300.0 * (i + 1)) < 1e-3);
        // The trunk's constant 1 deg of pitch is scaled with the rest.
        QVERIFY(std::abs(c[u"tilt_deg"_s].toDouble() - (1 - scale) * 1.0) < 1e-6);
    }
    const QJsonArray gaps = summary[u"gaps"_s].toArray();
    QCOMPARE(gaps.size(), 1);
    QCOMPARE(gaps[0].toObject()[u"frames"_s].toInt(), 1);
    // Every clamped via point of the written project is within the stroke: it plans or says why,
    // never an unreachable via point.
    run = runApp({u"--plan"_s, out, u"--json"_s});
    QVERIFY2(!run.err.contains("outside the stroke"), qPrintable(run.describe()));
}

void TestCliImport::usageMistakes_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("named"); //!< what the one line must name
    const QString rec = QStringLiteral("REC");
    const QString out = QStringLiteral("OUT");
    const auto import = [&](const QStringList &more) {
        return QStringList{u"--import-recording"_s, rec, u"--out"_s, out} + more;
    };
    QTest::newRow("no --out") << QStringList{u"--import-recording"_s, rec} << u"--out"_s;
    QTest::newRow("--out alone") << QStringList{u"--out"_s, out} << u"--import-recording"_s;
    QTest::newRow("--interval alone")
        << QStringList{u"--interval"_s, u"2"_s, u"--plan"_s, out} << u"--import-recording"_s;
    QTest::newRow("--gain with --plan")
        << QStringList{u"--plan"_s, out, u"--gain"_s, u"2"_s} << u"--import-recording"_s;
    QTest::newRow("decimal comma") << import({u"--interval"_s, u"1,5"_s}) << u"\"1,5\""_s;
    QTest::newRow("not a number") << import({u"--interval"_s, u"abc"_s}) << u"\"abc\""_s;
    QTest::newRow("zero interval") << import({u"--interval"_s, u"0"_s}) << u"--interval"_s;
    QTest::newRow("interval 61 s") << import({u"--interval=61"_s}) << u"\"61\""_s;
    QTest::newRow("negative interval") << import({u"--interval=-1"_s}) << u"\"-1\""_s;
    QTest::newRow("unknown table")
        << import({u"--segment-table"_s, u"vaughan"_s}) << u"\"vaughan\""_s;
    QTest::newRow("underscore in the table")
        << import({u"--segment-table"_s, u"de_leva"_s}) << u"de-leva"_s;
    QTest::newRow("gain 11") << import({u"--gain"_s, u"11"_s}) << u"--gain"_s;
    QTest::newRow("negative tilt gain") << import({u"--tilt-gain=-0.5"_s}) << u"--tilt-gain"_s;
    QTest::newRow("gain nan") << import({u"--gain"_s, u"nan"_s}) << u"\"nan\""_s;
    QTest::newRow("unknown preset")
        << import({u"--preset"_s, u"g-balance-2"_s}) << u"g-balance-2"_s;
    QTest::newRow("a PROJECT instead of --out")
        << QStringList{u"--import-recording"_s, rec, out} << u"--out"_s;
    QTest::newRow("--out is the recording")
        << QStringList{u"--import-recording"_s, rec, u"--out"_s, rec} << u"recording itself"_s;
    QTest::newRow("the option as the value")
        << QStringList{u"--import-recording"_s, u"--out"_s, out} << u"right after it"_s;
    QTest::newRow("with --plan") << import({u"--plan"_s, out}) << u"cannot be combined"_s;
    QTest::newRow("with --policy") << import({u"--policy"_s, u"fixed"_s}) << u"--policy"_s;
}

void TestCliImport::usageMistakes()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, named);
    const QString out = m_dir.filePath(u"mistake.json"_s);
    arguments.replaceInStrings(u"REC"_s, m_recording);
    arguments.replaceInStrings(u"OUT"_s, out);
    named.replace(u"REC"_s, m_recording);
    const Run run = runApp(arguments);
    QVERIFY2(run.exitCode == 2, qPrintable(run.describe()));
    QCOMPARE(run.errLines().size(), 1);
    QVERIFY2(run.errLines().constFirst().contains(named), qPrintable(run.describe()));
    QVERIFY(run.out.isEmpty());
    QVERIFY(!QFile::exists(out));
}

void TestCliImport::badInput_data()
{
    QTest::addColumn<QString>("recordingName");
    QTest::addColumn<QByteArray>("content"); //!< written to the recording when not empty
    QTest::addColumn<QString>("outName");    //!< relative to the temporary folder
    QTest::addColumn<QStringList>("more");
    QTest::addColumn<QStringList>("named");
    const QByteArray good = recording(10.5, 5.0);
    QTest::newRow("missing recording") << u"missing.tsv"_s << QByteArray() << u"o.json"_s
                                       << QStringList() << QStringList{u"missing.tsv"_s};
    QTest::newRow("a project, not a recording")
        << u"project.json"_s << QByteArray("{\"format\": \"balance-studio-project\"}\n")
        << u"o.json"_s << QStringList() << QStringList{u"project.json"_s, u"line 1"_s};
    QTest::newRow("a word in a cell")
        << u"word.tsv"_s << recording(3.0, 5.0, 0.0, 20, "left") << u"o.json"_s << QStringList()
        << QStringList{u"word.tsv"_s, u"LKnee.PosY"_s, u"left"_s};
    QTest::newRow("shorter than the interval")
        << u"short.tsv"_s << recording(3.0, 5.0) << u"o.json"_s
        << QStringList{u"--interval"_s, u"30"_s} << QStringList{u"short.tsv"_s, u"30 s"_s};
    QTest::newRow("--out in a missing folder")
        << u"good.tsv"_s << good << u"no/such/folder/o.json"_s << QStringList()
        << QStringList{u"no/such/folder"_s};
    QTest::newRow("--out is a folder")
        << u"good.tsv"_s << good << u"."_s << QStringList() << QStringList{m_dir.path()};
}

void TestCliImport::badInput()
{
    QFETCH(QString, recordingName);
    QFETCH(QByteArray, content);
    QFETCH(QString, outName);
    QFETCH(QStringList, more);
    QFETCH(QStringList, named);
    const QString rec =
        content.isEmpty() ? m_dir.filePath(recordingName) : write(recordingName, content);
    const QString out = QDir::cleanPath(m_dir.filePath(outName));
    const QStringList arguments = QStringList{u"--import-recording"_s, rec, u"--out"_s, out} + more;
    Run run = runApp(arguments);
    QVERIFY2(run.exitCode == 1, qPrintable(run.describe()));
    QCOMPARE(run.errLines().size(), 1);
    for (const QString &part : named)
        QVERIFY2(run.errLines().constFirst().contains(part),
                 qPrintable(part + u" not named: "_s + run.describe()));
    QVERIFY(run.out.isEmpty());
    if (outName != u"."_s)
        QVERIFY(!QFile::exists(out));

    // With --json the same line as {"status": "error", "message": ...} on stdout.
    run = runApp(arguments + QStringList{u"--json"_s});
    QCOMPARE(run.exitCode, 1);
    const QJsonObject object = jsonOf(run.out);
    QCOMPARE(object[u"status"_s].toString(), u"error"_s);
    QCOMPARE(object[u"message"_s].toString(), run.errLines().value(0));
}

void TestCliImport::summaryInChinese()
{
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(u"LANG"_s, u"zh_CN.UTF-8"_s);
    env.remove(u"LC_ALL"_s);
    env.remove(u"LANGUAGE"_s);
    process.setProcessEnvironment(env);
    const QString out = m_dir.filePath(u"chinese.json"_s);
    process.start(QStringLiteral(BS_APP_BINARY),
                  {u"--import-recording"_s, m_recording, u"--out"_s, out});
    QVERIFY(process.waitForFinished(app_test::kTimeoutMs));
    QCOMPARE(process.exitCode(), 0);
    const QString text = QString::fromUtf8(process.readAllStandardOutput());
    const QStringList lines = text.split(u'\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 5); // written, clamped, gaps, the tilted start, the dropped tail
    for (const QString &line : lines)
        QVERIFY2(
            std::any_of(line.begin(), line.end(),
                        [](QChar c) { return c.unicode() >= 0x4e00 && c.unicode() <= 0x9fff; }),
            qPrintable(line));
}

void TestCliImport::helpAndManPageTellOfImport()
{
    const Run run = runApp({u"--help"_s});
    QCOMPARE(run.exitCode, 0);
    QFile man(QStringLiteral(BS_SOURCE_DIR "/docs/balance-studio.1"));
    QVERIFY(man.open(QIODevice::ReadOnly));
    const QByteArray page = man.readAll();
    QFile readme(QStringLiteral(BS_SOURCE_DIR "/README.md"));
    QVERIFY(readme.open(QIODevice::ReadOnly));
    const QByteArray guide = readme.readAll();
    for (const QByteArray option : {"--import-recording", "--out", "--interval", "--segment-table",
                                    "--gain", "--tilt-gain", "--preset"}) {
        QVERIFY2(run.out.contains(option), option.constData());
        // The man page escapes its hyphens.
        QVERIFY2(page.contains(QByteArray(option).replace("-", "\\-")), option.constData());
        QVERIFY2(guide.contains(option), option.constData());
    }
}

QTEST_GUILESS_MAIN(TestCliImport)
#include "tst_cli_import.moc"
