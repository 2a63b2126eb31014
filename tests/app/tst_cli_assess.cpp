// balance-studio --assess as a script runs it: the documented JSON keys with the model's values
// worked out here for a synthetic circle, the phases between events, --from/--to, --compare with
// a wider copy, the PDF report, and every newcomer's mistake: one line, exit 2 for usage, exit 1
// for a bad file, nothing written, never a crash.
#include "app_run.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace app_test;

namespace {

//! A recording in D-Flow's style (metres; X right, Y up, Z backward): the body moves as one on a
//! horizontal circle of `radiusMm` at `hz`, 30 s at 50 Hz, events A at 10 s and B at 20 s.
QByteArray circleRecording(double radiusMm, double hz)
{
    QByteArray text = "TimeStamp\tFrameNumber";
    const char *joints[] = {"LHip", "RHip", "LKnee", "RKnee", "LAnkle", "RAnkle"};
    for (const char *j : joints)
        for (const char *axis : {"PosX", "PosY", "PosZ"})
            text += QByteArray("\t") + j + "." + axis;
    text += "\tTrunk.Roll\tTrunk.Pitch\n";
    const double height[] = {0.9, 0.9, 0.5, 0.5, 0.08, 0.08};
    const double side[] = {-0.1, 0.1, -0.1, 0.1, -0.1, 0.1}; // left is -X
    for (int i = 0; i <= 1500; ++i) {
        const double t = i / 50.0;
        if (i == 500)
            text += "# EVENT A - COUNT 1\n";
        if (i == 1000)
            text += "# EVENT B - COUNT 1\n";
        const double a = 2 * std::numbers::pi * hz * t;
        const double forward = radiusMm / 1000 * std::cos(a), left = radiusMm / 1000 * std::sin(a);
        text += QByteArray::number(t, 'f', 6) + "\t" + QByteArray::number(i);
        for (int j = 0; j < 6; ++j)
            text += "\t" + QByteArray::number(side[j] - left, 'f', 6) + "\t" +
                    QByteArray::number(height[j], 'f', 6) + "\t" +
                    QByteArray::number(-forward, 'f', 6);
        text += "\t0.000000\t0.000000\n";
    }
    return text;
}

} // namespace

class TestCliAssess : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void jsonOfACircle();
    void textListsEveryPhase();
    void rangeAndComparison();
    void writesAPdfReport();
    void usageMistakes_data();
    void usageMistakes();
    void badFiles_data();
    void badFiles();
    void aRecordingIsNotAProject();

private:
    QString write(const QString &name, const QByteArray &content);
    QTemporaryDir m_dir;
    QString m_circle, m_wide;
};

QString TestCliAssess::write(const QString &name, const QByteArray &content)
{
    const QString path = m_dir.filePath(name);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(content) != content.size())
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

void TestCliAssess::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_circle = write(QStringLiteral("circle.tsv"), circleRecording(20.0, 0.2));
    m_wide = write(QStringLiteral("wide.tsv"), circleRecording(30.0, 0.2));
}

void TestCliAssess::jsonOfACircle()
{
    const Run run = runApp({QStringLiteral("--assess"), m_circle, QStringLiteral("--json")});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    const QJsonObject json = QJsonDocument::fromJson(run.out).object();
    QCOMPARE(json.value(u"status").toString(), QStringLiteral("ok"));
    const QJsonObject m = json.value(u"measures").toObject();
    // Six turns of a circle of 20 mm (the body moved as one moves its centre as much): 2 pi r k,
    // within 1 % (the 25 Hz polygon is 1e-4 shorter; the filter's ends, well under 1 %).
    const double length = 2 * std::numbers::pi * 20.0 * 6;
    QVERIFY2(std::abs(m.value(u"path_length_horizontal_mm").toDouble() - length) < 0.01 * length,
             run.out.constData());
    QVERIFY(std::abs(m.value(u"path_length_3d_mm").toDouble() - length) < 0.01 * length);
    QVERIFY(std::abs(m.value(u"mean_velocity_horizontal_mm_s").toDouble() - length / 30.0) <
            0.01 * length / 30.0);
    // D-Flow's -Z is forward (x), -X is left (y): both RMS r / sqrt(2), nothing up.
    const QJsonObject rms = m.value(u"rms_mm").toObject();
    QVERIFY(std::abs(rms.value(u"x").toDouble() - 20.0 / std::sqrt(2.0)) < 0.2);
    QVERIFY(std::abs(rms.value(u"y").toDouble() - 20.0 / std::sqrt(2.0)) < 0.2);
    QVERIFY(rms.value(u"z").toDouble() < 1e-3);
    QVERIFY(m.value(u"range_mm").toObject().value(u"x").toDouble() > 39.0);
    for (const char *key : {"ellipse_area_95_mm2", "ellipsoid_volume_95_mm3"})
        QVERIFY2(m.value(QLatin1String(key)).isDouble(), key);
    // Both frequencies at the circle's 0.2 Hz, within a bin of the spectrum.
    QVERIFY(std::abs(m.value(u"mean_frequency_hz").toDouble() - 0.2) < 0.05);
    QVERIFY(std::abs(m.value(u"median_frequency_hz").toDouble() - 0.2) < 0.05);
    const QJsonArray phases = json.value(u"phases").toArray();
    QCOMPARE(phases.size(), 3);
    QCOMPARE(phases[1].toObject().value(u"from_event").toString(), QStringLiteral("A"));
    QCOMPARE(phases[1].toObject().value(u"to_event").toString(), QStringLiteral("B"));
    QVERIFY(std::abs(phases[1].toObject().value(u"from_s").toDouble() - 10.0) < 0.05);
}

void TestCliAssess::textListsEveryPhase()
{
    const Run run = runApp({QStringLiteral("--assess"), m_circle});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    const QString out = QString::fromUtf8(run.out);
    for (const char *line :
         {"Whole range", "Before A", "A to B", "After B", "Path length (3D) [mm]",
          "95 % confidence ellipse area", "Median power frequency [Hz]"})
        QVERIFY2(out.contains(QLatin1String(line)), line);
    QVERIFY(run.err.isEmpty());
}

void TestCliAssess::rangeAndComparison()
{
    const Run run =
        runApp({QStringLiteral("--assess"), m_circle, QStringLiteral("--compare"), m_wide,
                QStringLiteral("--from"), QStringLiteral("5"), QStringLiteral("--to"),
                QStringLiteral("25"), QStringLiteral("--json")});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    const QJsonObject json = QJsonDocument::fromJson(run.out).object();
    QVERIFY(std::abs(json.value(u"from_s").toDouble() - 5.0) < 0.05);
    QVERIFY(std::abs(json.value(u"to_s").toDouble() - 25.0) < 0.05);
    const QJsonObject compared = json.value(u"compared").toObject();
    QCOMPARE(compared.value(u"recording").toString(), m_wide);
    // A circle 1.5 times as wide: the path 1.5 times as long, the area 2.25 times as large.
    const double a =
        json.value(u"measures").toObject().value(u"path_length_horizontal_mm").toDouble();
    const double b =
        compared.value(u"measures").toObject().value(u"path_length_horizontal_mm").toDouble();
    QVERIFY2(std::abs(b / a - 1.5) < 1e-3, qPrintable(QString::number(b / a)));
    const double areaA =
        json.value(u"measures").toObject().value(u"ellipse_area_95_mm2").toDouble();
    const double areaB =
        compared.value(u"measures").toObject().value(u"ellipse_area_95_mm2").toDouble();
    QVERIFY(std::abs(areaB / areaA - 2.25) < 1e-3);

    const Run text =
        runApp({QStringLiteral("--assess"), m_circle, QStringLiteral("--compare"), m_wide});
    QVERIFY2(text.exitCode == 0, qPrintable(text.describe()));
    QVERIFY2(text.out.contains("+50.0 %"), text.out.constData());
    QVERIFY(text.out.contains("+125.0 %"));
}

void TestCliAssess::writesAPdfReport()
{
    const QString pdf = m_dir.filePath(QStringLiteral("report.pdf"));
    const Run run = runApp({QStringLiteral("--assess"), m_circle, QStringLiteral("--report"), pdf});
    QVERIFY2(run.exitCode == 0, qPrintable(run.describe()));
    QVERIFY2(run.out.contains(pdf.toUtf8()), run.out.constData());
    QFile file(pdf);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.read(5) == "%PDF-");
    // Into a folder that does not exist: exit 1, the path named, nothing written.
    const QString nowhere = m_dir.filePath(QStringLiteral("none/r.pdf"));
    const Run bad =
        runApp({QStringLiteral("--assess"), m_circle, QStringLiteral("--report"), nowhere});
    QCOMPARE(bad.exitCode, 1);
    QVERIFY2(bad.err.contains(nowhere.toUtf8()), qPrintable(bad.describe()));
    QVERIFY(!QFile::exists(nowhere));
}

void TestCliAssess::usageMistakes_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("expected");
    const QString rec = QStringLiteral("x.tsv");
    QTest::newRow("no file") << QStringList{QStringLiteral("--assess")}
                             << QStringLiteral("Missing value after '--assess'");
    QTest::newRow("decimal comma")
        << QStringList{QStringLiteral("--assess"), rec, QStringLiteral("--from"),
                       QStringLiteral("2,5")}
        << QStringLiteral("--from: expected a time in seconds, got \"2,5\"");
    QTest::newRow("to before from") << QStringList{QStringLiteral("--assess"), rec,
                                                   QStringLiteral("--from"),   QStringLiteral("20"),
                                                   QStringLiteral("--to"),     QStringLiteral("10")}
                                    << QStringLiteral("--to 10 must be after --from 20");
    QTest::newRow("compare alone") << QStringList{QStringLiteral("--compare"), rec}
                                   << QStringLiteral("--compare needs --assess");
    QTest::newRow("from with plan")
        << QStringList{QStringLiteral("--plan"), QStringLiteral("p.json"), QStringLiteral("--from"),
                       QStringLiteral("1")}
        << QStringLiteral("--from needs --assess");
    QTest::newRow("png report") << QStringList{QStringLiteral("--assess"), rec,
                                               QStringLiteral("--report"), QStringLiteral("r.png")}
                                << QStringLiteral("OUT must end with .pdf");
    QTest::newRow("a project too")
        << QStringList{QStringLiteral("--assess"), rec, QStringLiteral("p.json")}
        << QStringLiteral("--assess takes a recording and no PROJECT");
    QTest::newRow("with plan") << QStringList{QStringLiteral("--assess"), rec,
                                              QStringLiteral("--plan"), QStringLiteral("p.json")}
                               << QStringLiteral("cannot be combined");
    QTest::newRow("unknown table")
        << QStringList{QStringLiteral("--assess"), rec, QStringLiteral("--segment-table"),
                       QStringLiteral("leva")}
        << QStringLiteral("--segment-table: unknown table \"leva\"");
    QTest::newRow("twice") << QStringList{QStringLiteral("--assess"), rec,
                                          QStringLiteral("--assess"), QStringLiteral("y.tsv")}
                           << QStringLiteral(
                                  "--assess is given 2 times (x.tsv, y.tsv); give it once");
    QTest::newRow("compare twice")
        << QStringList{QStringLiteral("--assess"),  rec, QStringLiteral("--compare"), rec,
                       QStringLiteral("--compare"), rec}
        << QStringLiteral("--compare is given 2 times");
    QTest::newRow("gain") << QStringList{QStringLiteral("--assess"), rec, QStringLiteral("--gain"),
                                         QStringLiteral("2")}
                          << QStringLiteral("--gain needs --import-recording");
}

void TestCliAssess::usageMistakes()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, expected);
    const Run run = runApp(arguments);
    QVERIFY2(run.exitCode == 2, qPrintable(run.describe()));
    QCOMPARE(run.errLines().size(), 1);
    QVERIFY2(run.errLines().first().contains(expected), qPrintable(run.describe()));
    QVERIFY(run.out.isEmpty());
}

void TestCliAssess::badFiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("expected");
    QTest::newRow("missing") << QStringLiteral("missing.tsv") << QStringList{}
                             << QStringLiteral("missing.tsv");
    QTest::newRow("not a recording")
        << QStringLiteral("notes.tsv") << QStringList{} << QStringLiteral("notes.tsv, line 1");
    QTest::newRow("a project") << QStringLiteral("project.json") << QStringList{}
                               << QStringLiteral("project.json: this is a Balance Studio project, "
                                                 "not a recording");
    QTest::newRow("range past the end")
        << QStringLiteral("circle.tsv")
        << QStringList{QStringLiteral("--from"), QStringLiteral("40")}
        << QStringLiteral("start of the range, 40 s");
    QTest::newRow("range too short") << QStringLiteral("circle.tsv")
                                     << QStringList{QStringLiteral("--from"), QStringLiteral("10"),
                                                    QStringLiteral("--to"), QStringLiteral("11")}
                                     << QStringLiteral("shorter than the 2 s");
}

void TestCliAssess::badFiles()
{
    QFETCH(QString, file);
    QFETCH(QStringList, extra);
    QFETCH(QString, expected);
    write(QStringLiteral("notes.tsv"), "shopping list\nmilk\n");
    QFile::remove(m_dir.filePath(QStringLiteral("project.json")));
    QFile::copy(example("paper-table3.json"), m_dir.filePath(QStringLiteral("project.json")));
    const QString path = m_dir.filePath(file);
    for (bool json : {false, true}) {
        QStringList arguments{QStringLiteral("--assess"), path};
        arguments += extra;
        if (json)
            arguments << QStringLiteral("--json");
        const Run run = runApp(arguments);
        QVERIFY2(run.exitCode == 1, qPrintable(run.describe()));
        QCOMPARE(run.errLines().size(), 1);
        QVERIFY2(run.errLines().first().contains(expected), qPrintable(run.describe()));
        if (json)
            QCOMPARE(QJsonDocument::fromJson(run.out).object().value(u"status").toString(),
                     QStringLiteral("error"));
    }
}

void TestCliAssess::aRecordingIsNotAProject()
{
    const Run run = runApp({QStringLiteral("--plan"), m_circle});
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.errLines().value(0).contains(
                 QStringLiteral("this is a recording of the trainee's joints (import it to make "
                                "a project), not a Balance Studio project")),
             qPrintable(run.describe()));
}

QTEST_GUILESS_MAIN(TestCliAssess)
#include "tst_cli_assess.moc"
