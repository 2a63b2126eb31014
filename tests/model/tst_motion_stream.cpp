// Issue 12: motion files written and verified in pieces. The samples' numbers are exactly
// printf's "%.6f"; the verifier's reader of samples.data takes a file as valid JSON exactly when
// Qt's parser does (every edit of a list, a fuzz of the samples, every truncation), reads any key
// order and layout, and the heap that writing or verifying uses does not grow with the length.
#include "model/atomic_file.h"
#include "model/document.h"
#include "model/motion_file.h"
#include "model/motion_verify.h"
#include "model/pipeline.h"
#include "model/project.h"
#include "motion_verify_json_reader.h"
#include "motion_verify_samples.h"
#include "plan_example.h"
#include "random_script.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <malloc.h>

#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <random>

using namespace bs;
using namespace bs::test;

namespace {

std::string printfSample(double value)
{
    char text[400];
    std::snprintf(text, sizeof text, "%.6f", value);
    std::string s(text);
    if (s == "-0.000000")
        s.erase(0, 1);
    return s;
}

void writeAll(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    QCOMPARE(file.write(bytes), bytes.size());
}

bool qtReadsJson(const QByteArray &bytes)
{
    QJsonParseError error{};
    QJsonDocument::fromJson(bytes, &error);
    return error.error == QJsonParseError::NoError;
}

//! The heap in use now [bytes] (glibc).
std::size_t heapInUse()
{
    return mallinfo2().uordblks;
}

//! A device that keeps nothing of what is written to it and notes the largest heap in use
//! while it is written: the memory a writer needs, whatever it writes.
class HeapWatchingSink : public QIODevice
{
public:
    HeapWatchingSink() { open(QIODevice::WriteOnly | QIODevice::Unbuffered); }
    std::size_t peak = 0;
    qint64 written = 0;

protected:
    qint64 readData(char *, qint64) override { return -1; }
    qint64 writeData(const char *, qint64 size) override
    {
        peak = std::max(peak, heapInUse());
        written += size;
        return size;
    }
};

//! A file read through a device that notes the largest heap in use while it is read.
class HeapWatchingFile : public QIODevice
{
public:
    explicit HeapWatchingFile(const QString &path)
        : m_file(path)
    {
        m_file.open(QIODevice::ReadOnly);
        open(QIODevice::ReadOnly | QIODevice::Unbuffered);
    }
    std::size_t peak = 0;
    bool seek(qint64 pos) override { return m_file.seek(pos) && QIODevice::seek(pos); }
    qint64 size() const override { return m_file.size(); }

protected:
    qint64 readData(char *data, qint64 size) override
    {
        peak = std::max(peak, heapInUse());
        return m_file.read(data, size);
    }
    qint64 writeData(const char *, qint64) override { return -1; }

private:
    QFile m_file;
};

//! A joint-space script of `viaPoints` seeded random via points 1.6 s apart, planned, as a motion
//! at 1000 Hz (10 minutes for 376).
Motion longMotion(int viaPoints)
{
    QString error;
    Project project = *Document::newProject(QStringLiteral("g-balance"), &error);
    project.space = ViaPointSpace::Joint;
    project.viaPoints.clear();
    for (const auto &lengths : testing_support::randomScript(viaPoints, 42))
        project.viaPoints.push_back(lengths);
    project.policy.kind = planner::PolicyKind::Fixed;
    project.policy.totalTime = 1.6 * (viaPoints - 1);
    const auto input = toPlanInput(project, QStringLiteral("long"), &error);
    if (!input)
        qFatal("%s", qPrintable(error));
    const planner::PlanResult result = planner::plan(*input);
    auto motion =
        buildMotion(project, *input, result, 1000.0, std::nullopt, QStringLiteral("long"), &error);
    if (!motion)
        qFatal("%s", qPrintable(error));
    return *motion;
}

} // namespace

class TestMotionStream : public QObject
{
    Q_OBJECT
private slots:
    void sampleNumbersArePrintfs();
    void readerReadsNumbersExactly();
    void readerAgreesWithQtOnEdits_data();
    void readerAgreesWithQtOnEdits();
    void readerAgreesWithQtOnAFuzz();
    void everyTruncationIsInvalidJson();
    void anyKeyOrderAndLayoutVerifies();
    void samplesDataTwiceIsRefused();
    void heapDoesNotGrowWithLength();
    void cancelOrFailureMidWayLeavesNothing();
};

void TestMotionStream::sampleNumbersArePrintfs()
{
    std::vector<double> values{0.0,
                               -0.0,
                               0.0078125,
                               -0.0078125,
                               0.0234375,
                               2.5e-7,
                               -2.5e-7,
                               4.9999e-7,
                               -5.00001e-7,
                               1.0000005,
                               656.70709522963,
                               999999999.9999995,
                               3999999999.999999,
                               4.0e9,
                               -4.0e9,
                               1.0e12,
                               -3.5e15,
                               1.0e300,
                               0.1,
                               1.0 / 3.0,
                               -2.0 / 3.0,
                               123456.0000005};
    // Ties: a multiple of 2^-n with a 5 in the seventh decimal, where rounding to even matters.
    for (int k = 1; k < 2000; k += 2)
        values.push_back(k / 128.0);
    for (int k = 1; k < 2000; k += 2)
        values.push_back(-k / 1024.0 - 500.0);
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < 200000; ++i)
        values.push_back(unit(rng) * std::pow(10.0, (i % 14) - 4));
    for (double v : values) {
        const QByteArray ours = sampleNumber(v);
        if (ours.toStdString() != printfSample(v))
            QFAIL(qPrintable(
                QStringLiteral("%1: %2, printf gives %3")
                    .arg(v, 0, 'g', 17)
                    .arg(QString::fromLatin1(ours), QString::fromStdString(printfSample(v)))));
    }
}

void TestMotionStream::readerReadsNumbersExactly()
{
    // Rows of numbers as samples have them and in other forms, across the reader's megabyte
    // pieces: each value is the double from_chars gives, each canonical text the line's.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    QByteArray data = "[";
    std::vector<std::string> texts;
    for (int k = 0; k < 150000; ++k) {
        std::string text;
        switch (k % 5) {
        case 0:
            text = printfSample(unit(rng) * 999999999.0);
            break;
        case 1:
            text = printfSample(unit(rng) * 1000.0);
            break;
        case 2:
            text = printfSample(unit(rng) * 1e-5);
            break;
        case 3:
            text = std::to_string(unit(rng)) + "e2";
            break;
        default:
            text = printfSample(unit(rng) * 1e11); // more than 9 digits before the point
            break;
        }
        texts.push_back(text);
        data +=
            (k % 3 == 0 ? "[" : "") + QByteArray::fromStdString(text) + (k % 3 == 2 ? "]" : ",");
        if (k % 3 == 2 && k + 1 < 150000)
            data += ",\n ";
    }
    data += "]";
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("rows.json"));
    writeAll(path, data);
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    std::size_t next = 0;
    bool exact = true;
    QJsonParseError error{};
    const bool read = verify::readJsonRows(
        file, 0, file.size(),
        [&](const verify::JsonRow &row) {
            std::string line;
            for (int i = 0; i < row.size; ++i) {
                const std::string &text = texts[next++];
                double expected = 0.0;
                std::from_chars(text.data(), text.data() + text.size(), expected);
                exact = exact && row.values[std::size_t(i)] == expected;
                line += (i > 0 ? "," : "") + printfSample(expected);
            }
            exact = exact && row.canonical == line + "\n";
        },
        &error);
    QVERIFY2(read, qPrintable(error.errorString()));
    QCOMPARE(next, texts.size());
    QVERIFY(exact);
}

void TestMotionStream::readerAgreesWithQtOnEdits_data()
{
    QTest::addColumn<QByteArray>("from");
    QTest::addColumn<QByteArray>("to");
    QTest::addColumn<bool>("valid");
    // Edits of the first sample's row "[0.000000,656.707095,..." (and around it).
    QTest::newRow("missing comma") << QByteArray("0.000000,6") << QByteArray("0.000000 6") << false;
    QTest::newRow("trailing comma in a row") << QByteArray("],\n") << QByteArray(",],\n") << false;
    QTest::newRow("trailing comma in data")
        << QByteArray("]\n        ]") << QByteArray("],\n        ]") << false;
    QTest::newRow("leading zero") << QByteArray("[0.000000,") << QByteArray("[00.000000,") << false;
    QTest::newRow("lone point") << QByteArray("[0.000000,") << QByteArray("[.,") << false;
    QTest::newRow("lone minus") << QByteArray("[0.000000,") << QByteArray("[-,") << false;
    QTest::newRow("missing value") << QByteArray("[0.000000,") << QByteArray("[,") << false;
    QTest::newRow("plus sign") << QByteArray("[0.000000,") << QByteArray("[+0.0,") << false;
    QTest::newRow("empty exponent") << QByteArray("[0.000000,") << QByteArray("[1e,") << false;
    QTest::newRow("NaN") << QByteArray("[0.000000,") << QByteArray("[NaN,") << false;
    QTest::newRow("Infinity") << QByteArray("[0.000000,") << QByteArray("[Infinity,") << false;
    QTest::newRow("hex") << QByteArray("[0.000000,") << QByteArray("[0x10,") << false;
    QTest::newRow("unclosed row") << QByteArray("],\n") << QByteArray(",\n") << false;
    QTest::newRow("extra bracket") << QByteArray("],\n") << QByteArray("]],\n") << false;
    QTest::newRow("bad literal") << QByteArray("[0.000000,") << QByteArray("[nul,") << false;
    QTest::newRow("bad \\u escape")
        << QByteArray("[0.000000,") << QByteArray("[\"\\u12g4\",") << false;
    QTest::newRow("short \\u escape")
        << QByteArray("[0.000000,") << QByteArray("[\"\\u00\",") << false;
    QTest::newRow("huge") << QByteArray("[0.000000,") << QByteArray("[1e400,") << false;
    QTest::newRow("tiny") << QByteArray("[0.000000,") << QByteArray("[-1e-400,") << false;
    QTest::newRow("unterminated string")
        << QByteArray("[0.000000,") << QByteArray("[\"abc,") << false;
    QTest::newRow("bad UTF-8") << QByteArray("[0.000000,") << QByteArray("[\"\xC0\xAF\",") << false;
    QTest::newRow("object without value")
        << QByteArray("[0.000000,") << QByteArray("[{\"a\"},") << false;
    // Valid JSON: the verifier names the row, not the JSON.
    QTest::newRow("negative exponent")
        << QByteArray("[0.000000,") << QByteArray("[1.0E-5,") << true;
    QTest::newRow("null") << QByteArray("[0.000000,") << QByteArray("[null,") << true;
    QTest::newRow("string") << QByteArray("[0.000000,") << QByteArray("[\"0\\u0030\",") << true;
    QTest::newRow("nested") << QByteArray("[0.000000,") << QByteArray("[[1, {\"a\": [true]}],")
                            << true;
    QTest::newRow("row is a number")
        << QByteArray("[0.000000,") << QByteArray("5, [0.000000,") << true;
    // Qt's parser takes these, and so does the verifier's reader.
    QTest::newRow("any escape") << QByteArray("[0.000000,") << QByteArray("[\"\\x\",") << true;
    QTest::newRow("raw tab in string")
        << QByteArray("[0.000000,") << QByteArray("[\"a\tb\",") << true;
    QTest::newRow("bare point") << QByteArray("[0.000000,") << QByteArray("[1.,") << true;
    QTest::newRow("point first") << QByteArray("[0.000000,") << QByteArray("[.5,") << true;
    // Valid and the same samples: the file verifies.
    QTest::newRow("exponent form") << QByteArray("[0.000000,") << QByteArray("[0e0,") << true;
    QTest::newRow("spaces and CRLF") << QByteArray("],\n") << QByteArray(" ] ,\r\n\t") << true;
    QTest::newRow("UTF-8 in a string")
        << QByteArray("[0.000000,") << QByteArray("[\"\xE6\xB3\xA2\",") << true;
}

void TestMotionStream::readerAgreesWithQtOnEdits()
{
    QFETCH(QByteArray, from);
    QFETCH(QByteArray, to);
    QFETCH(bool, valid);
    const Exported e = planExample(QStringLiteral("paper-table3.json"), 10.0);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.json"));
    QByteArray json = serializeMotion(*e.motion, path);
    const qsizetype data = json.indexOf("\"data\": [");
    const qsizetype at = json.indexOf(from, data);
    QVERIFY(at > data);
    json.replace(at, from.size(), to);
    QCOMPARE(qtReadsJson(json), valid);
    writeAll(path, json);
    const MotionCheck check = verifyMotionFile(path);
    QVERIFY2(check.message.contains(QStringLiteral("not valid JSON")) == !valid,
             qPrintable(check.message));
    // What the samples then hold is judged as it was: the same values pass (the exponent form
    // of 0, white space), anything else is named.
    const bool same = QTest::currentDataTag() == QLatin1String("exponent form") ||
                      QTest::currentDataTag() == QLatin1String("spaces and CRLF");
    QVERIFY2(check.ok == same, qPrintable(check.message));
}

void TestMotionStream::readerAgreesWithQtOnAFuzz()
{
    const Exported e = planExample(QStringLiteral("paper-table3.json"), 10.0);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.json"));
    const QByteArray json = serializeMotion(*e.motion, path);
    const qsizetype data = json.indexOf("\"data\": [") + 8;
    const QByteArray alphabet = "0123456789-+.eE,[]{}\":ntrufals \n\\";
    std::mt19937 rng(2026);
    int valid = 0;
    for (int i = 0; i < 400; ++i) {
        QByteArray edited = json;
        // One to three bytes of samples.data replaced, inserted or removed.
        const int edits = 1 + int(rng() % 3);
        for (int k = 0; k < edits; ++k) {
            const qsizetype at = data + qsizetype(rng() % std::uint32_t(edited.size() - data - 8));
            const char c = alphabet[qsizetype(rng() % std::uint32_t(alphabet.size()))];
            switch (rng() % 3) {
            case 0:
                edited[at] = c;
                break;
            case 1:
                edited.insert(at, c);
                break;
            default:
                edited.remove(at, 1);
                break;
            }
        }
        writeAll(path, edited);
        const MotionCheck check = verifyMotionFile(path);
        const bool qt = qtReadsJson(edited);
        valid += qt ? 1 : 0;
        if (qt == check.message.contains(QStringLiteral("not valid JSON")))
            QFAIL(qPrintable(QStringLiteral("edit %1: Qt reads it: %2; the verifier: %3")
                                 .arg(i)
                                 .arg(qt)
                                 .arg(check.message)));
        QVERIFY(!check.ok || edited == json || qt);
    }
    // The fuzz reaches both sides.
    QVERIFY2(valid > 20 && valid < 380, qPrintable(QString::number(valid)));
}

void TestMotionStream::everyTruncationIsInvalidJson()
{
    const Exported e = planExample(QStringLiteral("paper-table3.json"), 10.0);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.json"));
    const QByteArray json = serializeMotion(*e.motion, path);
    static const QRegularExpression offset(QStringLiteral("not valid JSON at offset (\\d+) "));
    for (qsizetype size = 1; size + 2 < json.size(); size += 7) {
        writeAll(path, json.left(size));
        const MotionCheck check = verifyMotionFile(path);
        const QRegularExpressionMatch match = offset.match(check.message);
        QVERIFY2(match.hasMatch(), qPrintable(QString::number(size) + u' ' + check.message));
        // Where the file ends, as Qt's parser says.
        QJsonParseError qt{};
        QJsonDocument::fromJson(json.left(size), &qt);
        QVERIFY2(
            std::abs(match.captured(1).toLongLong() - qt.offset) <= 2,
            qPrintable(
                QStringLiteral("%1: %2, Qt says %3").arg(size).arg(check.message).arg(qt.offset)));
    }
}

void TestMotionStream::anyKeyOrderAndLayoutVerifies()
{
    const Exported e = planExample(QStringLiteral("paper-table3.json"), 100.0);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.json"));
    const QByteArray json = serializeMotion(*e.motion, path);
    const QJsonObject root = QJsonDocument::fromJson(json).object();
    // Qt writes the keys sorted (samples.data before samples.rate_hz and samples.sha256, the
    // samples before total_time_s and via_points_mm) and the numbers in its own shortest form.
    QByteArray escapedKey = QJsonDocument(root).toJson(QJsonDocument::Compact);
    escapedKey.replace("\"samples\":", "\"s\\u0061mples\":");
    for (const QByteArray &text :
         {QJsonDocument(root).toJson(QJsonDocument::Indented),
          QJsonDocument(root).toJson(QJsonDocument::Compact), escapedKey}) {
        QVERIFY(text.indexOf("\"data\"") < text.indexOf("\"rate_hz\""));
        writeAll(path, text);
        const MotionCheck check = verifyMotionFile(path);
        QVERIFY2(check.ok, qPrintable(check.message));
        QCOMPARE(check.samples, qint64(801));
        QCOMPARE(check.samplesSha256, samplesSha256(*e.motion));
    }
    // ... and a sample changed there is still found.
    QJsonObject samples = root.value(QLatin1String("samples")).toObject();
    QJsonArray data = samples.value(QLatin1String("data")).toArray();
    QJsonArray row = data[400].toArray();
    row[2] = row[2].toDouble() + 0.01;
    data[400] = row;
    samples[QLatin1String("data")] = data;
    QJsonObject edited = root;
    edited[QLatin1String("samples")] = samples;
    writeAll(path, QJsonDocument(edited).toJson(QJsonDocument::Compact));
    const MotionCheck check = verifyMotionFile(path);
    QVERIFY(!check.ok);
    QVERIFY2(check.message.contains(QStringLiteral("samples.sha256")), qPrintable(check.message));
}

void TestMotionStream::samplesDataTwiceIsRefused()
{
    const Exported e = planExample(QStringLiteral("paper-table3.json"), 10.0);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.json"));
    QByteArray json = serializeMotion(*e.motion, path);
    const QByteArray original = json;
    json.replace("\"count\":", "\"data\": [], \"count\":");
    writeAll(path, json);
    const MotionCheck check = verifyMotionFile(path);
    QVERIFY(!check.ok);
    QVERIFY2(check.message.endsWith(QStringLiteral("samples.data: is given more than once")),
             qPrintable(check.message));

    // A second "data" after the rows, of any type, or a second "samples" (found in review):
    // Qt's parser keeps the last, so the rows verified would not be the rows it reads.
    const QByteArray end = "\n        ]\n    }\n}";
    QVERIFY(original.endsWith(end + "\n") || original.endsWith(end));
    const qsizetype close = original.lastIndexOf(end);
    QVERIFY(original.contains("\"rate_hz\": 10"));
    // The samples' own count and checksum (the last of each in the file; the scene's comes first).
    const QByteArray sha = original.mid(original.lastIndexOf("\"sha256\""), 76);
    const qsizetype countAt = original.lastIndexOf("\"count\":");
    const QByteArray count = original.mid(countAt, original.indexOf(',', countAt) - countAt + 1);
    for (const QByteArray &after :
         {QByteArray("\n        ], \"data\": 5\n    }\n}"),
          QByteArray("\n        ], \"data\": {\"x\": [1]}\n    }\n}"),
          QByteArray("\n        ], \"data\": null\n    }\n}"),
          QByteArray("\n        ]\n    }, \"samples\": {\"rate_hz\": 10, ") + count + " " + sha +
              "}\n}"}) {
        QByteArray edited = original.left(close) + after + "\n";
        writeAll(path, edited);
        const MotionCheck twice = verifyMotionFile(path);
        QVERIFY2(!twice.ok, after.constData());
        // A second "samples" is named as the key given twice (issue 14: every duplicated key).
        const QString key = after.contains("\"samples\"") ? QStringLiteral("samples")
                                                          : QStringLiteral("samples.data");
        QVERIFY2(twice.message.endsWith(key + QStringLiteral(": is given more than once")),
                 qPrintable(twice.message));
    }
}

void TestMotionStream::heapDoesNotGrowWithLength()
{
    // 1 and 10 minutes at 1000 Hz: 60 001 and 600 001 samples. Writing held the whole text
    // (126 MB for 10 minutes) and the samples (91 MB); verifying the file, its JSON tree.
    QTemporaryDir dir;
    std::vector<std::size_t> writing, reading;
    for (int viaPoints : {39, 376}) {
        const Motion motion = longMotion(viaPoints);
        const QString path = dir.filePath(QStringLiteral("m.json"));
        HeapWatchingSink sink;
        const std::size_t before = heapInUse();
        QString sha;
        QVERIFY(writeMotion(sink, motion, path, &sha));
        writing.push_back(sink.peak - std::min(sink.peak, before));
        QVERIFY(sink.written > 200 * qint64(motion.samples().size()));

        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        QVERIFY(writeMotion(file, motion, path));
        file.close();
        HeapWatchingFile watched(path);
        const std::size_t start = heapInUse();
        const MotionCheck check = verify::verifyMotionJson(path, watched);
        QVERIFY2(check.ok, qPrintable(check.message));
        QCOMPARE(check.samplesSha256, sha);
        QCOMPARE(check.samples, qint64(motion.samples().size()));
        reading.push_back(watched.peak - std::min(watched.peak, start));
        qInfo("%d via points, %lld samples: heap while writing %.1f MB, while verifying %.1f MB",
              viaPoints, check.samples, double(writing.back()) / 1e6, double(reading.back()) / 1e6);
    }
    for (const auto &peaks : {writing, reading}) {
        QVERIFY2(peaks[1] < 16'000'000, qPrintable(QString::number(peaks[1])));
        // Ten times the samples: the same pieces of a megabyte (and ten times the knots).
        QVERIFY2(peaks[1] < peaks[0] + 4'000'000,
                 qPrintable(QStringLiteral("%1 then %2").arg(peaks[0]).arg(peaks[1])));
    }
}

void TestMotionStream::cancelOrFailureMidWayLeavesNothing()
{
    const Exported e = planExample(QStringLiteral("paper-table3.json"), 1000.0);
    // A cancel that comes while the samples are being written (set by the first piece written:
    // the header) stops the writer.
    std::atomic<bool> cancel{false};
    class CancellingSink : public QIODevice
    {
    public:
        explicit CancellingSink(std::atomic<bool> &flag)
            : m_flag(flag)
        {
            open(QIODevice::WriteOnly | QIODevice::Unbuffered);
        }
        qint64 written = 0;

    protected:
        qint64 readData(char *, qint64) override { return -1; }
        qint64 writeData(const char *, qint64 size) override
        {
            m_flag = true;
            written += size;
            return size;
        }

    private:
        std::atomic<bool> &m_flag;
    } sink(cancel);
    QVERIFY(!writeMotion(sink, *e.motion, QStringLiteral("m.json"), nullptr, &cancel));
    QVERIFY(sink.written > 0);
    QVERIFY(sink.written < serializeMotion(*e.motion, QStringLiteral("m.json")).size());

    // Written through QSaveFile, a writer that fails half-way (a full disk, a cancel) leaves
    // neither the file nor a temporary one, and an existing file as it was.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("m.json"));
    QString error;
    for (bool existing : {false, true}) {
        if (existing)
            writeAll(path, "before");
        const bool written = writeFileAtomically(
            path,
            [&](QIODevice &file) {
                // Something written, then a cancel.
                file.write("{\"format\": ");
                const std::atomic<bool> stop{true};
                return writeMotion(file, *e.motion, path, nullptr, &stop);
            },
            &error);
        QVERIFY(!written);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), existing ? 1 : 0);
        if (existing) {
            QFile file(path);
            QVERIFY(file.open(QIODevice::ReadOnly));
            QCOMPARE(file.readAll(), QByteArray("before"));
        }
    }
}

QTEST_GUILESS_MAIN(TestMotionStream)
#include "tst_motion_stream.moc"
