// The recording reader (issue 13; docs/recording-format.md): what it reads (tab and comma, time_s
// and TimeStamp, metres and mm, events, ignored columns, CRLF; D-Flow's axes onto the platform's),
// the missing samples it bridges and reports, and every way it refuses a file, each message
// naming the file, the line, the column and the value; the bundled example reads with its gaps
// and events, and is the output of its script.
#include "model/recording.h"
#include "test_files.h"

#include <QDir>
#include <QLocale>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>

#include <cmath>
#include <numbers>

using namespace bs;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const QByteArrayList kNeeded = {"LHip.PosX",   "LHip.PosY",   "LHip.PosZ",   "RHip.PosX",
                                "RHip.PosY",   "RHip.PosZ",   "LKnee.PosX",  "LKnee.PosY",
                                "LKnee.PosZ",  "RKnee.PosX",  "RKnee.PosY",  "RKnee.PosZ",
                                "LAnkle.PosX", "LAnkle.PosY", "LAnkle.PosZ", "RAnkle.PosX",
                                "RAnkle.PosY", "RAnkle.PosZ", "Trunk.Roll",  "Trunk.Pitch"};

//! A recording as cells: a header and rows, written with a separator and a line end.
struct Table
{
    QByteArrayList header;
    QList<QByteArrayList> rows;
    QByteArray comments; //!< before the header

    int column(const QByteArray &name) const { return int(header.indexOf(name)); }
    QByteArray text(char separator = '\t', const QByteArray &end = "\n") const
    {
        QByteArray out = comments;
        out += header.join(separator) + end;
        for (const QByteArrayList &row : rows)
            out += row.join(separator) + end;
        return out;
    }
};

//! A person standing, D-Flow's axes (X right, Y up, Z backward) [m], moving by `k` mm to the
//! right per sample, the trunk rolled 1 degree and pitched 2.
QList<double> standing(int k)
{
    const double s = 0.001 * k;
    return {-0.1 + s, 0.9,   0.0,      0.1 + s, 0.9,  0.0,     -0.1 + s, 0.5,  -0.02, 0.1 + s,
            0.5,      -0.02, -0.1 + s, 0.08,    0.05, 0.1 + s, 0.08,     0.05, 1.0,   2.0};
}

QByteArray cell(double v, double scale = 1.0)
{
    return QByteArray::number(v * scale, 'f', 6);
}

//! `samples` samples at 50 Hz in the D-Flow style: TimeStamp, FrameNumber, the needed columns,
//! a force plate's column.
Table dflow(int samples, double scale = 1.0)
{
    Table t;
    t.header = QByteArrayList{"TimeStamp", "FrameNumber"} + kNeeded + QByteArrayList{"FP1.ForY"};
    for (int k = 0; k < samples; ++k) {
        QByteArrayList row{cell(10.0 + 0.02 * k), QByteArray::number(1000 + k)};
        const QList<double> v = standing(k);
        for (int c = 0; c < v.size(); ++c)
            row.push_back(cell(v[c], c < 18 ? scale : 1.0));
        row.push_back("612.500000");
        t.rows.push_back(row);
    }
    return t;
}

} // namespace

class TestRecording : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void readsGoodFiles_data();
    void readsGoodFiles();
    void readsInAnyLocale();
    void eventsTakeTheNextSampleTime();
    void unitsLines_data();
    void unitsLines();
    void bridgesShortGaps_data();
    void bridgesShortGaps();
    void bridgesATimeJump();
    void dropsADuplicatedLine();
    void refusesLongGaps_data();
    void refusesLongGaps();
    void refusesBadRecordings_data();
    void refusesBadRecordings();
    void refusesAHugeFileUnread();
    void refusesWhatIsNotARegularFile_data();
    void refusesWhatIsNotARegularFile();
    void refusesAnOverlongLine();
    void bundledWeightShift();
    void bundledWeightShiftIsItsScriptsOutput();

private:
    QString write(const QByteArray &content, const QString &suffix = QStringLiteral(".tsv"));
    QTemporaryDir m_dir;
    int m_files = 0;
};

void TestRecording::initTestCase()
{
    QVERIFY(m_dir.isValid());
}

QString TestRecording::write(const QByteArray &content, const QString &suffix)
{
    const QString path = m_dir.filePath(QStringLiteral("rec-%1%2").arg(++m_files).arg(suffix));
    writeAll(path, content);
    return path;
}

void TestRecording::readsGoodFiles_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<bool>("millimetres");
    QTest::newRow("D-Flow: tabs, TimeStamp, metres") << dflow(3).text() << false;
    QTest::newRow("commas, CRLF") << dflow(3).text(',', "\r\n") << false;
    Table mm = dflow(3, 1000.0);
    mm.comments = "# units: mm\n";
    QTest::newRow("mm") << mm.text() << true;
    // time_s, the columns in another order, nothing else.
    Table plain;
    plain.header = QByteArrayList{"Trunk.Pitch", "Trunk.Roll"};
    for (int c = 17; c >= 0; --c)
        plain.header.push_back(kNeeded[c]);
    plain.header.push_front("time_s");
    const Table d = dflow(3);
    for (const QByteArrayList &row : d.rows) {
        QByteArrayList r{row[0]};
        for (const QByteArray &name : plain.header.mid(1))
            r.push_back(row[d.column(name)]);
        plain.rows.push_back(r);
    }
    QTest::newRow("time_s, any order, commas, comments")
        << QByteArray("# made by hand\n\n") + plain.text(',') << false;
}

void TestRecording::readsGoodFiles()
{
    QFETCH(QByteArray, content);
    QFETCH(bool, millimetres);
    QString error;
    const auto rec = loadRecording(write(content), &error);
    QVERIFY2(rec, qPrintable(error));
    QCOMPARE(rec->millimetres, millimetres);
    QCOMPARE(rec->time.size(), std::size_t(3));
    QCOMPARE(rec->frames.size(), std::size_t(3));
    QVERIFY(rec->gaps.empty());
    QVERIFY(rec->events.empty());
    QVERIFY(std::abs(rec->time[2] - 10.04) < 1e-12);
    QVERIFY(std::abs(rec->rateHz - 50.0) < 1e-6);
    // Sample 2's left knee in D-Flow's axes: X = -0.098 (right), Y = 0.5 (up), Z = -0.02
    // (backward) m. The platform's: x = -Z = 20 mm forward, y = -X = 98 mm left, z = Y = 500 mm.
    const Eigen::Vector3d knee = rec->frames[2].joints[std::size_t(planner::Joint::LeftKnee)];
    QVERIFY2((knee - Eigen::Vector3d(20.0, 98.0, 500.0)).norm() < 1e-9,
             qPrintable(QStringLiteral("%1 %2 %3").arg(knee.x()).arg(knee.y()).arg(knee.z())));
    const Eigen::Vector3d rightAnkle =
        rec->frames[0].joints[std::size_t(planner::Joint::RightAnkle)];
    QVERIFY((rightAnkle - Eigen::Vector3d(-50.0, -100.0, 80.0)).norm() < 1e-9);
    // The tilt in degrees in the platform's convention, no change of axes.
    QVERIFY(std::abs(rec->frames[1].trunkRoll - 1.0 * kDeg) < 1e-12);
    QVERIFY(std::abs(rec->frames[1].trunkPitch - 2.0 * kDeg) < 1e-12);
}

void TestRecording::readsInAnyLocale()
{
    // A German user's decimal comma does not change how the file's '.' is read.
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    QString error;
    const auto rec = loadRecording(write(dflow(3).text()), &error);
    QLocale::setDefault(before);
    QVERIFY2(rec, qPrintable(error));
    QVERIFY(std::abs(rec->frames[2].joints[0].z() - 900.0) < 1e-9);
}

void TestRecording::eventsTakeTheNextSampleTime()
{
    Table t = dflow(6);
    QByteArray text = t.comments + t.header.join('\t') + '\n';
    for (int k = 0; k < 6; ++k) {
        if (k == 0)
            text += "# EVENT A - COUNT 1\n";
        if (k == 3)
            text += "# EVENT B - COUNT 2\n# a note\n";
        text += t.rows[k].join('\t') + '\n';
    }
    text += "# EVENT C - COUNT 1\n";
    QString error;
    const auto rec = loadRecording(write(text), &error);
    QVERIFY2(rec, qPrintable(error));
    QCOMPARE(rec->events.size(), std::size_t(3));
    QCOMPARE(rec->events[0].name, QStringLiteral("A"));
    QCOMPARE(rec->events[0].count, 1);
    QCOMPARE(rec->events[0].line, qsizetype(2));
    QCOMPARE(rec->events[0].time, 10.0);
    QCOMPARE(rec->events[1].name, QStringLiteral("B"));
    QCOMPARE(rec->events[1].count, 2);
    QCOMPARE(rec->events[1].line, qsizetype(6));
    QVERIFY(std::abs(rec->events[1].time - 10.06) < 1e-12);
    // After the last sample: at its time.
    QCOMPARE(rec->events[2].name, QStringLiteral("C"));
    QVERIFY(std::abs(rec->events[2].time - 10.10) < 1e-12);
}

void TestRecording::unitsLines_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("error"); // empty: loads in metres
    const Table t = dflow(3);
    const QByteArray body = t.text();
    QTest::newRow("# units: m") << QByteArray("# units: m\n") + body << QString();
    QTest::newRow("# Units : M, after the header")
        << t.header.join('\t') + "\n# Units : M\n" + t.rows[0].join('\t') + "\n" +
               t.rows[1].join('\t') + "\n"
        << QString();
    QTest::newRow("cm") << QByteArray("# units: cm\n") + body
                        << QStringLiteral(
                               "line 1: unknown units \"cm\" (the units line reads \"# units: "
                               "m\" or \"# units: mm\")");
    QTest::newRow("after a sample")
        << t.header.join('\t') + "\n" + t.rows[0].join('\t') + "\n# units: mm\n" +
               t.rows[1].join('\t') + "\n"
        << QStringLiteral("line 3: the units line \"units: mm\" must come before the first "
                          "sample (line 2)");
    QTest::newRow("contradicting") << QByteArray("# units: mm\n# units: m\n") + body
                                   << QStringLiteral("line 2: the units \"m\" contradict those "
                                                     "of line 1");
}

void TestRecording::unitsLines()
{
    QFETCH(QByteArray, content);
    QFETCH(QString, error);
    const QString path = write(content);
    QString message;
    const auto rec = loadRecording(path, &message);
    if (error.isEmpty()) {
        QVERIFY2(rec, qPrintable(message));
        QVERIFY(!rec->millimetres);
        QVERIFY(std::abs(rec->frames[0].joints[0].z() - 900.0) < 1e-9);
    } else {
        QVERIFY(!rec);
        QCOMPARE(message, path + QStringLiteral(", ") + error);
    }
}

void TestRecording::bridgesShortGaps_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<qsizetype>("firstLine");
    QTest::addColumn<qsizetype>("lastLine");
    QTest::addColumn<int>("frames");
    QTest::addColumn<QString>("reason");
    // Rows 3, 4, 5 (lines 5, 6, 7 with the header on line 1 and row k on line k + 2) missing.
    Table nan = dflow(10);
    for (int k = 3; k <= 5; ++k)
        nan.rows[k][nan.column("LKnee.PosY")] = "NaN";
    QTest::newRow("NaN") << nan.text() << qsizetype(5) << qsizetype(7) << 3
                         << QStringLiteral("NaN in LKnee.PosY (column 10)");
    Table empty = dflow(10);
    for (int k = 3; k <= 5; ++k)
        empty.rows[k][empty.column("Trunk.Pitch")] = "";
    QTest::newRow("empty cells") << empty.text(',') << qsizetype(5) << qsizetype(7) << 3
                                 << QStringLiteral("empty cell in Trunk.Pitch (column 22)");
    // D-Flow holds a frame it did not get at the last one's values (the time goes on).
    Table held = dflow(10);
    for (int k = 3; k <= 5; ++k) {
        for (const QByteArray &name : kNeeded)
            held.rows[k][held.column(name)] = held.rows[2][held.column(name)];
    }
    QTest::newRow("repeated frame")
        << held.text() << qsizetype(5) << qsizetype(7) << 3 << QStringLiteral("repeated frame");
}

void TestRecording::bridgesShortGaps()
{
    QFETCH(QByteArray, content);
    QFETCH(qsizetype, firstLine);
    QFETCH(qsizetype, lastLine);
    QFETCH(int, frames);
    QFETCH(QString, reason);
    QString error;
    const auto rec = loadRecording(write(content), &error);
    QVERIFY2(rec, qPrintable(error));
    QCOMPARE(rec->time.size(), std::size_t(10));
    QCOMPARE(rec->gaps.size(), std::size_t(1));
    const RecordingGap &gap = rec->gaps.front();
    QCOMPARE(gap.firstLine, firstLine);
    QCOMPARE(gap.lastLine, lastLine);
    QCOMPARE(gap.frames, frames);
    QCOMPARE(gap.reason, reason);
    QVERIFY(std::abs(gap.from - 10.04) < 1e-12);
    QVERIFY(std::abs(gap.to - 10.12) < 1e-12);
    // Linear between rows 2 and 6, which here is the motion itself: 1 mm a sample to the right.
    for (std::size_t k = 0; k < 10; ++k) {
        const planner::BodyFrame &f = rec->frames[k];
        QVERIFY(std::abs(f.joints[std::size_t(planner::Joint::LeftKnee)].y() -
                         (100.0 - double(k))) < 1e-9);
        QVERIFY(std::abs(f.joints[std::size_t(planner::Joint::LeftKnee)].z() - 500.0) < 1e-9);
        QVERIFY(std::abs(f.trunkPitch - 2.0 * kDeg) < 1e-12);
    }
}

void TestRecording::bridgesATimeJump()
{
    // Rows 4 to 7 were never written: 10.06 s is followed by 10.16 s.
    Table t = dflow(12);
    t.rows.remove(4, 4);
    QString error;
    const auto rec = loadRecording(write(t.text()), &error);
    QVERIFY2(rec, qPrintable(error));
    QCOMPARE(rec->time.size(), std::size_t(12));
    for (std::size_t k = 0; k < 12; ++k)
        QVERIFY(std::abs(rec->time[k] - (10.0 + 0.02 * double(k))) < 1e-9);
    QCOMPARE(rec->gaps.size(), std::size_t(1));
    const RecordingGap &gap = rec->gaps.front();
    QCOMPARE(gap.firstLine, qsizetype(5));
    QCOMPARE(gap.lastLine, qsizetype(6));
    QCOMPARE(gap.frames, 4);
    QCOMPARE(gap.reason,
             QStringLiteral("a jump in time from 10.06 s to 10.16 s (the median step is 0.02 s)"));
    QVERIFY(std::abs(rec->frames[6].joints[0].y() - (100.0 - 6.0)) < 1e-9);
    QVERIFY(std::abs(rec->rateHz - 50.0) < 1e-6);

    // Missing rows and a jump in one run: rows 3 and 4 NaN, rows 5 and 6 never written.
    Table both = dflow(12);
    for (int k = 3; k <= 4; ++k)
        both.rows[k][both.column("LHip.PosZ")] = "NaN";
    both.rows.remove(5, 2);
    const auto mixed = loadRecording(write(both.text()), &error);
    QVERIFY2(mixed, qPrintable(error));
    QCOMPARE(mixed->time.size(), std::size_t(12));
    QCOMPARE(mixed->gaps.size(), std::size_t(1));
    QCOMPARE(mixed->gaps[0].firstLine, qsizetype(5));
    QCOMPARE(mixed->gaps[0].lastLine, qsizetype(6));
    QCOMPARE(mixed->gaps[0].frames, 4);
    QCOMPARE(mixed->gaps[0].reason, QStringLiteral("NaN in LHip.PosZ (column 5)"));
    for (std::size_t k = 0; k < 12; ++k) {
        QVERIFY(std::abs(mixed->time[k] - (10.0 + 0.02 * double(k))) < 1e-9);
        QVERIFY(std::abs(mixed->frames[k].joints[0].y() - (100.0 - double(k))) < 1e-9);
        QVERIFY(std::abs(mixed->frames[k].joints[0].x()) < 1e-9);
    }
}

void TestRecording::dropsADuplicatedLine()
{
    Table t = dflow(5);
    t.rows.insert(3, t.rows[2]);
    QString error;
    const auto rec = loadRecording(write(t.text()), &error);
    QVERIFY2(rec, qPrintable(error));
    QCOMPARE(rec->time.size(), std::size_t(5));
    QCOMPARE(rec->gaps.size(), std::size_t(1));
    QCOMPARE(rec->gaps[0].firstLine, qsizetype(5));
    QCOMPARE(rec->gaps[0].frames, 0);
    QCOMPARE(rec->gaps[0].reason, QStringLiteral("a duplicate of line 4, dropped"));
}

void TestRecording::refusesLongGaps_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("error");
    // 12 rows missing at 50 Hz: 0.26 s between the complete frames, more than 0.25 s.
    Table nan = dflow(20);
    for (int k = 3; k <= 14; ++k)
        nan.rows[k][nan.column("RAnkle.PosZ")] = "nan";
    QTest::newRow("NaN") << nan.text()
                         << QStringLiteral("lines 5 to 16: no complete frame for 0.26 s (from "
                                           "10.04 s to 10.3 s: NaN in RAnkle.PosZ (column 20)), "
                                           "more than the 0.25 s the reader bridges");
    // 11 rows missing: 0.24 s, bridged (below); a jump of 0.3 s is not.
    Table jump = dflow(20);
    jump.rows.remove(4, 14);
    QTest::newRow("jump") << jump.text()
                          << QStringLiteral("lines 5 to 6: no complete frame for 0.3 s (from "
                                            "10.06 s to 10.36 s: a jump in time from 10.06 s to "
                                            "10.36 s (the median step is 0.02 s)), more than "
                                            "the 0.25 s the reader bridges");
    Table start = dflow(5);
    start.rows[0][start.column("LHip.PosX")] = "NaN";
    start.rows[1][start.column("LHip.PosX")] = "";
    QTest::newRow("at the start") << start.text()
                                  << QStringLiteral("lines 2 to 3 (10 s to 10.02 s): the "
                                                    "recording begins without a complete frame: "
                                                    "NaN in LHip.PosX (column 3)");
    Table end = dflow(5);
    end.rows[4] = end.rows[3];
    end.rows[4][0] = cell(10.08);
    QTest::newRow("at the end") << end.text()
                                << QStringLiteral("lines 6 to 6 (10.08 s to 10.08 s): the "
                                                  "recording ends without a complete frame: "
                                                  "repeated frame");
}

void TestRecording::refusesLongGaps()
{
    QFETCH(QByteArray, content);
    QFETCH(QString, error);
    const QString path = write(content);
    QString message;
    QVERIFY(!loadRecording(path, &message));
    QCOMPARE(message, path + QStringLiteral(", ") + error);
    // One row fewer of the NaN run is 0.24 s: bridged.
    Table nan = dflow(20);
    for (int k = 3; k <= 13; ++k)
        nan.rows[k][nan.column("RAnkle.PosZ")] = "nan";
    QVERIFY2(loadRecording(write(nan.text()), &message), qPrintable(message));
}

void TestRecording::refusesBadRecordings_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("error"); // after "path" (and ", " or ": ")
    const Table ok = dflow(4);
    const QByteArray header = ok.header.join('\t') + '\n';
    const auto rows = [&](const Table &t) {
        QByteArray out;
        for (const QByteArrayList &r : t.rows)
            out += r.join('\t') + '\n';
        return out;
    };
    QTest::newRow("empty") << QByteArray()
                           << QStringLiteral(": the file is empty: a recording has a header "
                                             "line and at least 2 samples");
    QTest::newRow("comments only") << QByteArray("# EVENT A - COUNT 1\n\n# nothing\n")
                                   << QStringLiteral(": no header: every line is a comment or "
                                                     "empty");
    QTest::newRow("header only") << header
                                 << QStringLiteral(": a recording needs at least 2 samples "
                                                   "after its header (line 1), the file has 0");
    QTest::newRow("one sample") << QByteArray("# D-Flow\n") + header + ok.rows[0].join('\t') + '\n'
                                << QStringLiteral(": a recording needs at least 2 samples after "
                                                  "its header (line 2), the file has 1");
    QTest::newRow("no header") << rows(ok)
                               << QStringLiteral(
                                      ", line 1: no header: the first line that is "
                                      "not a comment names the columns (time_s or "
                                      "TimeStamp, LHip.PosX, ..., Trunk.Pitch), got "
                                      "\"10.000000\t1000\t-0.100000\t0.900000\t0.0000\"");
    Table noKnee = ok;
    noKnee.header[noKnee.column("RKnee.PosY")] = "RKnee.PosW";
    QTest::newRow("missing joint column")
        << noKnee.text()
        << QStringLiteral(", line 1: the header has no column \"RKnee.PosY\" (a recording has the "
                          "six joints' PosX, PosY and PosZ, Trunk.Roll and Trunk.Pitch)");
    Table noTime = ok;
    noTime.header[0] = "Time";
    QTest::newRow("missing time column")
        << noTime.text(',')
        << QStringLiteral(", line 1: the header has no time column (time_s or TimeStamp)");
    Table twice = ok;
    twice.header[twice.column("FP1.ForY")] = "lhip.posx";
    QTest::newRow("a column twice") << twice.text()
                                    << QStringLiteral(", line 1: columns 3 (LHip.PosX) and 23 "
                                                      "(lhip.posx) name the same value");
    Table word = ok;
    word.rows[2][word.column("LAnkle.PosY")] = "0,080000";
    QTest::newRow("not a number") << word.text()
                                  << QStringLiteral(", line 4, column 16 (LAnkle.PosY): "
                                                    "\"0,080000\" is not a number");
    Table inf = ok;
    inf.rows[1][inf.column("Trunk.Roll")] = "inf";
    QTest::newRow("infinite") << inf.text()
                              << QStringLiteral(", line 3, column 21 (Trunk.Roll): inf degrees "
                                                "is more than the 90 degrees a trunk may tilt");
    Table far = ok;
    far.rows[3][far.column("RHip.PosZ")] = "-10.500000";
    QTest::newRow("far") << far.text()
                         << QStringLiteral(", line 5, column 8 (RHip.PosZ): -10.500000 m is "
                                           "farther than 10 m from the origin");
    Table farMm = dflow(4, 1000.0);
    farMm.comments = "# units: mm\n";
    farMm.rows[3][farMm.column("RHip.PosX")] = "12000";
    QTest::newRow("far in mm") << farMm.text()
                               << QStringLiteral(", line 6, column 6 (RHip.PosX): 12000 mm is "
                                                 "farther than 10 m from the origin");
    Table tilt = ok;
    tilt.rows[1][tilt.column("Trunk.Pitch")] = "-95.000000";
    QTest::newRow("tilt") << tilt.text()
                          << QStringLiteral(", line 3, column 22 (Trunk.Pitch): -95.000000 "
                                            "degrees is more than the 90 degrees a trunk may "
                                            "tilt");
    Table back = ok;
    back.rows[2][0] = "10.010000";
    QTest::newRow("time going backwards")
        << back.text()
        << QStringLiteral(", line 4, column 1 (TimeStamp): the time 10.010000 s is before the "
                          "previous sample's, 10.02 s (line 3)");
    Table same = ok;
    same.rows[2][0] = same.rows[1][0];
    QTest::newRow("time repeated") << same.text()
                                   << QStringLiteral(", line 4, column 1 (TimeStamp): the time "
                                                     "10.020000 s is that of line 3, with other "
                                                     "values");
    Table noTimeValue = ok;
    noTimeValue.rows[1][0] = "NaN";
    QTest::newRow("time NaN") << noTimeValue.text()
                              << QStringLiteral(", line 3, column 1 (TimeStamp): the time must "
                                                "be a finite number, got \"NaN\"");
    Table longTime = ok;
    longTime.rows[3][0] = "14411.000000";
    QTest::newRow("too long") << longTime.text()
                              << QStringLiteral(", line 5, column 1 (TimeStamp): 14411.000000 s "
                                                "is more than 14400 s after the first sample "
                                                "(line 2)");
    Table shortRow = ok;
    shortRow.rows[2].removeLast();
    QTest::newRow("a cell short") << shortRow.text(',')
                                  << QStringLiteral(", line 4: 22 cells, but the header (line "
                                                    "1) has 23");
    QTest::newRow("a bad event")
        << header + ok.rows[0].join('\t') + "\n# EVENT G - COUNT 1\n" + ok.rows[1].join('\t')
        << QStringLiteral(", line 3: an event reads \"# EVENT A - COUNT 1\" with a letter from A "
                          "to F, got \"EVENT G - COUNT 1\"");
}

void TestRecording::refusesBadRecordings()
{
    QFETCH(QByteArray, content);
    QFETCH(QString, error);
    const QString path = write(content);
    QString message;
    QVERIFY(!loadRecording(path, &message));
    QCOMPARE(message, path + error);
    QVERIFY(!message.contains(QLatin1Char('\n')));
    // A caller that does not want the message gets the refusal all the same.
    QVERIFY(!loadRecording(path, nullptr));
}

void TestRecording::refusesAHugeFileUnread()
{
    // 1 GiB, sparse: refused from its size, before anything is read (it would take seconds).
    const QString path = m_dir.filePath(QStringLiteral("huge.tsv"));
    {
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        QVERIFY(file.resize(1024LL * 1024 * 1024));
    }
    QString error;
    QVERIFY(!loadRecording(path, &error));
    QCOMPARE(error, path + QStringLiteral(": the file is 1024.0 MiB, more than the 512.0 MiB "
                                          "allowed"));
}

void TestRecording::refusesWhatIsNotARegularFile_data()
{
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("error");
    QTest::newRow("folder") << m_dir.path() << QStringLiteral(": is a folder, not a file");
    QTest::newRow("device") << QStringLiteral("/dev/zero")
                            << QStringLiteral(": is not a regular file (a device, a pipe or a "
                                              "socket cannot be read as a file)");
    const QString fifo = m_dir.filePath(QStringLiteral("pipe.tsv"));
    QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QTest::newRow("FIFO") << fifo
                          << QStringLiteral(": is not a regular file (a device, a pipe or a "
                                            "socket cannot be read as a file)");
    QTest::newRow("missing") << m_dir.filePath(QStringLiteral("none.tsv"))
                             << QStringLiteral(": cannot be read (No such file or directory)");
}

void TestRecording::refusesWhatIsNotARegularFile()
{
    QFETCH(QString, path);
    QFETCH(QString, error);
    QString message;
    QVERIFY(!loadRecording(path, &message)); // and returns: a FIFO without a writer is not opened
    QCOMPARE(message, path + error);
}

void TestRecording::refusesAnOverlongLine()
{
    Table t = dflow(3);
    t.rows[1].last() = QByteArray(kRecordingMaxLineLength, '1');
    const QString path = write(t.text());
    QString error;
    QVERIFY(!loadRecording(path, &error));
    QCOMPARE(error, path + QStringLiteral(": line 3 is longer than 1048576 characters"));
}

void TestRecording::bundledWeightShift()
{
    QString error;
    const auto rec =
        loadRecording(QStringLiteral(BS_SOURCE_DIR "/assets/examples/weight-shift.tsv"), &error);
    QVERIFY2(rec, qPrintable(error));
    // 60 s at 50 Hz, every frame there after the gaps are bridged.
    QCOMPARE(rec->time.size(), std::size_t(3001));
    QCOMPARE(rec->time.front(), 0.0);
    QCOMPARE(rec->time.back(), 60.0);
    QVERIFY(std::abs(rec->rateHz - 50.0) < 1e-6);
    QVERIFY(!rec->millimetres);
    // The nudge between events A and B: before, during and after.
    QCOMPARE(rec->events.size(), std::size_t(2));
    QCOMPARE(rec->events[0].name, QStringLiteral("A"));
    QCOMPARE(rec->events[0].time, 28.0);
    QCOMPARE(rec->events[1].name, QStringLiteral("B"));
    QCOMPARE(rec->events[1].time, 34.0);
    // The right knee lost for 6 frames, then 4 frames dropped (held at the last values).
    QCOMPARE(rec->gaps.size(), std::size_t(2));
    QCOMPARE(rec->gaps[0].firstLine, qsizetype(623));
    QCOMPARE(rec->gaps[0].lastLine, qsizetype(628));
    QCOMPARE(rec->gaps[0].frames, 6);
    QCOMPARE(rec->gaps[0].reason, QStringLiteral("NaN in RKnee.PosX (column 12)"));
    QVERIFY(std::abs(rec->gaps[0].from - 12.38) < 1e-9);
    QVERIFY(std::abs(rec->gaps[0].to - 12.52) < 1e-9);
    QCOMPARE(rec->gaps[1].firstLine, qsizetype(2305));
    QCOMPARE(rec->gaps[1].lastLine, qsizetype(2308));
    QCOMPARE(rec->gaps[1].frames, 4);
    QCOMPARE(rec->gaps[1].reason, QStringLiteral("repeated frame"));
    QVERIFY(std::abs(rec->gaps[1].from - 45.98) < 1e-9);
    QVERIFY(std::abs(rec->gaps[1].to - 46.08) < 1e-9);
    // A standing adult in the platform's axes [mm]: hips 0.9 m up and 0.2 m apart, knees 0.5 m
    // up, ankles 80 mm up and still; the left joints on the left (y > 0); the hips moving by a
    // few cm, the trunk by a few degrees.
    using J = planner::Joint;
    Eigen::Vector3d hipMin = Eigen::Vector3d::Constant(1e9), hipMax = -hipMin;
    double tiltMax = 0.0;
    for (const planner::BodyFrame &f : rec->frames) {
        const auto &p = f.joints;
        for (const J hip : {J::LeftHip, J::RightHip})
            QVERIFY(std::abs(p[std::size_t(hip)].z() - 900.0) < 10.0);
        const Eigen::Vector3d pelvis = (p[0] + p[1]) / 2.0;
        hipMin = hipMin.cwiseMin(pelvis);
        hipMax = hipMax.cwiseMax(pelvis);
        QVERIFY(std::abs((p[0] - p[1]).norm() - 200.0) < 1.0);
        QVERIFY(p[std::size_t(J::LeftHip)].y() > p[std::size_t(J::RightHip)].y());
        for (const J knee : {J::LeftKnee, J::RightKnee})
            QVERIFY(std::abs(p[std::size_t(knee)].z() - 500.0) < 10.0);
        QCOMPARE(p[std::size_t(J::LeftAnkle)], Eigen::Vector3d(0.0, 100.0, 80.0));
        QCOMPARE(p[std::size_t(J::RightAnkle)], Eigen::Vector3d(0.0, -100.0, 80.0));
        tiltMax = std::max({tiltMax, std::abs(f.trunkRoll), std::abs(f.trunkPitch)});
    }
    const Eigen::Vector3d hipRange = hipMax - hipMin;
    QVERIFY2(hipRange.x() > 20.0 && hipRange.x() < 80.0, qPrintable(QString::number(hipRange.x())));
    QVERIFY2(hipRange.y() > 20.0 && hipRange.y() < 80.0, qPrintable(QString::number(hipRange.y())));
    QVERIFY2(tiltMax > 2.0 * kDeg && tiltMax < 8.0 * kDeg,
             qPrintable(QString::number(tiltMax / kDeg)));
}

void TestRecording::bundledWeightShiftIsItsScriptsOutput()
{
    const QString python = QStringLiteral(BS_PYTHON3);
    if (python.isEmpty())
        QSKIP("CMake found no python3 (.ci/setup installs it)");
    const QString out = m_dir.filePath(QStringLiteral("weight-shift.tsv"));
    QProcess script;
    script.start(
        python, {QStringLiteral(BS_SOURCE_DIR "/assets/examples/tools/make_weight_shift.py"), out});
    QVERIFY2(script.waitForFinished(60000), qPrintable(script.errorString()));
    QVERIFY2(script.exitStatus() == QProcess::NormalExit && script.exitCode() == 0,
             script.readAllStandardError().constData());
    const QByteArrayList made = readAll(out).split('\n');
    const QByteArrayList committed =
        readAll(QStringLiteral(BS_SOURCE_DIR "/assets/examples/weight-shift.tsv")).split('\n');
    for (qsizetype k = 0; k < std::min(made.size(), committed.size()); ++k)
        QVERIFY2(made[k] == committed[k],
                 qPrintable(QStringLiteral("line %1: the script writes \"%2\", the file has \"%3\"")
                                .arg(k + 1)
                                .arg(QString::fromUtf8(made[k].left(80)),
                                     QString::fromUtf8(committed[k].left(80)))));
    QCOMPARE(made.size(), committed.size());
}

QTEST_APPLESS_MAIN(TestRecording)
#include "tst_recording.moc"
