// Issue 14, "Limits on hostile input": every reader of outside files refuses a folder, a FIFO
// without a writer, a device, an unreadable file and a file over its bound, at once and with a
// message naming the file; duplicated JSON keys are refused with their path; --verify holds the
// declared limits to the project format's bounds; a failed write names its cause.
#include "input_file.h"
#include "json_keys.h"
#include "model/atomic_file.h"
#include "model/cell_value.h"
#include "model/document.h"
#include "model/ground_motion.h"
#include "model/motion_verify.h"
#include "model/project.h"
#include "model/recording.h"
#include "model/scene_link.h"
#include "model/scene_mesh.h"
#include "model/vehicle_recording.h"
#include "plan_example.h"

#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <functional>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace bs;

namespace {

using Reader = std::function<QString(const QString &path)>; //!< the error, empty on success

//! Every reader of an outside file, by name.
QList<std::pair<const char *, Reader>> readers()
{
    return {
        {"project",
         [](const QString &p) {
             QString e;
             loadProject(p, &e);
             return e;
         }},
        {"motion", [](const QString &p) { return verifyMotionFile(p).message; }},
        {"recording",
         [](const QString &p) {
             QString e;
             loadRecording(p, &e);
             return e;
         }},
        {"vehicle recording",
         [](const QString &p) {
             QString e;
             loadVehicleRecording(p, &e);
             return e;
         }},
        {"ground motion",
         [](const QString &p) {
             QString e;
             loadGroundMotion(p, false, &e);
             return e;
         }},
        {"scene",
         [](const QString &p) {
             QString e;
             loadSceneInfo(p, &e);
             return e;
         }},
        {"scene mesh",
         [](const QString &p) {
             QString e;
             loadSceneMesh(p, QStringLiteral("n"), &e);
             return e;
         }},
        {"scene hash",
         [](const QString &p) {
             QString e;
             fileSha256(p, &e);
             return e;
         }},
        {"via-point CSV",
         [](const QString &p) {
             QString e;
             Document d;
             d.importCsv(p, &e);
             return e;
         }},
    };
}

void writeAll(const QString &path, const QByteArray &data)
{
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    QCOMPARE(file.write(data), data.size());
}

} // namespace

class TestHostileInputs : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }
    void notARegularFile_data();
    void notARegularFile();
    void unreadableFile_data();
    void unreadableFile();
    void overTheBound_data();
    void overTheBound();
    void readStopsAtTheBoundWhateverStatSays();
    void duplicateKeyPaths_data();
    void duplicateKeyPaths();
    void projectWithTwoVelocityLimits();
    void motionWithDuplicatedKeys_data();
    void motionWithDuplicatedKeys();
    void motionCsvWithDuplicatedHeader();
    void absurdDeclaredLimits_data();
    void absurdDeclaredLimits();
    void failedWriteNamesItsCause();

private:
    QTemporaryDir m_dir;
};

void TestHostileInputs::notARegularFile_data()
{
    const QString fifo = m_dir.filePath(QStringLiteral("fifo"));
    if (!QFile::exists(fifo))
        QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("why");
    const QString notRegular = QStringLiteral(": is not a regular file (a device, a pipe or a "
                                              "socket cannot be read as a file)");
    const std::pair<const char *, std::pair<QString, QString>> inputs[] = {
        {"folder", {m_dir.path(), QStringLiteral(": is a folder, not a file")}},
        {"FIFO without a writer", {fifo, notRegular}},
        {"/dev/zero", {QStringLiteral("/dev/zero"), notRegular}},
        {"/dev/urandom", {QStringLiteral("/dev/urandom"), notRegular}},
    };
    for (const auto &[reader, read] : readers())
        for (const auto &[name, input] : inputs)
            QTest::addRow("%s, %s", reader, name) << input.first << input.second;
}

void TestHostileInputs::notARegularFile()
{
    QFETCH(QString, path);
    QFETCH(QString, why);
    const QString reader =
        QString::fromLatin1(QTest::currentDataTag()).section(QLatin1Char(','), 0, 0);
    for (const auto &[name, read] : readers()) {
        if (QLatin1String(name) != reader)
            continue;
        // Returns at once: a FIFO never blocks in open(), a device is never read.
        const QString error = read(path);
        QVERIFY2(error.contains(path + why), qPrintable(error));
    }
}

void TestHostileInputs::unreadableFile_data()
{
    QTest::addColumn<QString>("reader");
    for (const auto &[name, read] : readers())
        QTest::newRow(name) << QString::fromLatin1(name);
}

void TestHostileInputs::unreadableFile()
{
    if (::geteuid() == 0)
        QSKIP("root reads files without read permission");
    QFETCH(QString, reader);
    const QString path = m_dir.filePath(QStringLiteral("locked"));
    writeAll(path, "{}\n");
    QVERIFY(QFile::setPermissions(path, QFileDevice::WriteOwner));
    for (const auto &[name, read] : readers()) {
        if (QLatin1String(name) != reader)
            continue;
        const QString error = read(path);
        QVERIFY2(error.contains(path + QStringLiteral(": cannot be read (Permission denied)")),
                 qPrintable(error));
    }
}

void TestHostileInputs::overTheBound_data()
{
    QTest::addColumn<QString>("reader");
    QTest::addColumn<qint64>("bound");
    QTest::addColumn<QString>("allowed");
    QTest::newRow("project") << QStringLiteral("project") << qint64(64) * 1024 * 1024
                             << QStringLiteral("64.0 MiB");
    QTest::newRow("via-point CSV") << QStringLiteral("via-point CSV") << qint64(64) * 1024 * 1024
                                   << QStringLiteral("64.0 MiB");
    QTest::newRow("motion") << QStringLiteral("motion") << qint64(1024) * 1024 * 1024
                            << QStringLiteral("1024.0 MiB");
    QTest::newRow("scene") << QStringLiteral("scene") << kMaxSceneBytes
                           << QStringLiteral("256.0 MiB");
    QTest::newRow("scene mesh") << QStringLiteral("scene mesh") << kMaxSceneBytes
                                << QStringLiteral("256.0 MiB");
    QTest::newRow("ground motion")
        << QStringLiteral("ground motion") << kGroundMotionMaxBytes << QStringLiteral("512.0 MiB");
}

void TestHostileInputs::overTheBound()
{
    QFETCH(QString, reader);
    QFETCH(qint64, bound);
    QFETCH(QString, allowed);
    // Sparse: the test writes nothing, the reader must not read it to find out.
    const QString path = m_dir.filePath(QStringLiteral("big.json"));
    {
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        QVERIFY(file.write("{") == 1);
        QVERIFY(file.resize(bound + 1));
    }
    for (const auto &[name, read] : readers()) {
        if (QLatin1String(name) != reader)
            continue;
        const QString error = read(path);
        QVERIFY2(error.startsWith(path + QStringLiteral(": the file is ")) &&
                     error.contains(QStringLiteral("more than the ") + allowed +
                                    QStringLiteral(" allowed")),
                 qPrintable(error));
    }
    QFile::remove(path);
}

void TestHostileInputs::readStopsAtTheBoundWhateverStatSays()
{
    // A pseudo-file says it has 0 bytes and has more: the read stops at the bound + 1.
    const QString path = QStringLiteral("/proc/self/status");
    QFileInfo info(path);
    if (!info.isFile() || info.size() != 0)
        QSKIP("no /proc pseudo-file of size 0 here");
    QString error;
    QVERIFY(!detail::readInputFile(path, 16, &error));
    QCOMPARE(error, path + QStringLiteral(": the file is larger than the 0.0 MiB allowed"));
    const auto whole = detail::readInputFile(path, 1 << 20, &error);
    QVERIFY2(whole && whole->contains("Name:"), qPrintable(error));

    // The same for a reader that streams: an InputFile never gives more than the bound.
    detail::InputFile file;
    QVERIFY(detail::openInputFile(file, path, 16, &error));
    QByteArray got;
    char c = 0;
    while (file.getChar(&c))
        got += c;
    QVERIFY(file.pastBound());
    QCOMPARE(got.size(), 16);
}

void TestHostileInputs::duplicateKeyPaths_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("path");
    QTest::newRow("top level") << QByteArray(R"({"version": 1, "format": "x", "version": 2})")
                               << QStringLiteral("version");
    QTest::newRow("nested") << QByteArray(R"({"platform": {"a": [1, {"a": 2}], "a": 3}})")
                            << QStringLiteral("platform.a");
    QTest::newRow("in a list") << QByteArray(
                                      R"({"segments": [{"name": "a"}, {"kind": 1, "kind": 2}]})")
                               << QStringLiteral("segments[1].kind");
    QTest::newRow("escaped") << QByteArray(R"({"ab": 1, "\u0061b": 2})") << QStringLiteral("ab");
    QTest::newRow("unique keys, tricky strings")
        << QByteArray(R"({"a": "x\", \"a\": {", "b": {"a": 1}, "c": ["a", "a"], "d": {}})")
        << QString();
    QTest::newRow("same key in sibling objects")
        << QByteArray(R"([{"a": 1}, {"a": 2}, [{"b": 1}, {"b": 1}]])") << QString();
}

void TestHostileInputs::duplicateKeyPaths()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, path);
    QCOMPARE(detail::duplicateJsonKey(json), path);
}

void TestHostileInputs::projectWithTwoVelocityLimits()
{
    QByteArray json = R"({
    "format": "balance-studio-project", "version": 1,
    "platform": {"preset": "g-balance", "velocity_limit_mm_s": [50, 50, 50, 50, 50, 50],
                 "velocity_limit_mm_s": [100, 100, 100, 100, 100, 100]},
    "joint_via_points_mm": [[657, 657, 657, 657, 657, 657], [700, 657, 657, 657, 657, 657]],
    "time_policy": {"kind": "fixed", "total_time_s": 4}
})";
    QString error;
    QVERIFY(!parseProject(json, QStringLiteral("p.json"), &error));
    QCOMPARE(error,
             QStringLiteral("p.json: platform.velocity_limit_mm_s: is given more than once"));
    json.replace(R"("velocity_limit_mm_s": [50, 50, 50, 50, 50, 50],)", "");
    QVERIFY2(parseProject(json, QStringLiteral("p.json"), &error), qPrintable(error));
}

void TestHostileInputs::motionWithDuplicatedKeys_data()
{
    QTest::addColumn<QByteArray>("before");
    QTest::addColumn<QByteArray>("insert");
    QTest::addColumn<QString>("path");
    QTest::newRow("velocity limit 50 then the file's")
        << QByteArray("\"velocity_limit_mm_s\"")
        << QByteArray("\"velocity_limit_mm_s\": [50, 50, 50, 50, 50, 50], ")
        << QStringLiteral("platform.velocity_limit_mm_s");
    QTest::newRow("version") << QByteArray("\"version\"") << QByteArray("\"version\": 1, ")
                             << QStringLiteral("version");
    QTest::newRow("format") << QByteArray("\"format\"")
                            << QByteArray("\"format\": \"balance-studio-motion\", ")
                            << QStringLiteral("format");
    QTest::newRow("samples") << QByteArray("\"samples\"") << QByteArray("\"samples\": {}, ")
                             << QStringLiteral("samples");
}

void TestHostileInputs::motionWithDuplicatedKeys()
{
    QFETCH(QByteArray, before);
    QFETCH(QByteArray, insert);
    QFETCH(QString, path);
    const test::Exported e = test::planExample(QStringLiteral("paper-table3.json"), 10.0);
    const QString file = m_dir.filePath(QStringLiteral("m.json"));
    QByteArray json = serializeMotion(*e.motion, file);
    writeAll(file, json);
    QVERIFY2(verifyMotionFile(file).ok, qPrintable(verifyMotionFile(file).message));
    const qsizetype at = json.indexOf(before);
    QVERIFY(at > 0);
    json.insert(at, insert);
    writeAll(file, json);
    const MotionCheck check = verifyMotionFile(file);
    QVERIFY(!check.ok);
    QCOMPARE(check.message,
             file + QStringLiteral(": ") + path + QStringLiteral(": is given more than once"));
}

void TestHostileInputs::motionCsvWithDuplicatedHeader()
{
    const test::Exported e = test::planExample(QStringLiteral("paper-table3.json"), 10.0);
    const QString file = m_dir.filePath(QStringLiteral("m.csv"));
    QByteArray csv = serializeMotionCsv(*e.motion, file);
    writeAll(file, csv);
    QVERIFY2(verifyMotionFile(file).ok, qPrintable(verifyMotionFile(file).message));
    csv.insert(csv.indexOf("# velocity_limit_mm_s"), "# velocity_limit_mm_s: 50,50,50,50,50,50\n");
    writeAll(file, csv);
    const MotionCheck check = verifyMotionFile(file);
    QCOMPARE(check.message,
             file + QStringLiteral(": velocity_limit_mm_s: is given more than once"));
}

void TestHostileInputs::absurdDeclaredLimits_data()
{
    QTest::addColumn<QString>("format");
    QTest::addColumn<QString>("key");
    QTest::addColumn<QString>("value");
    QTest::addColumn<QString>("message");
    QTest::newRow("JSON velocity 1e308")
        << QStringLiteral("json") << QStringLiteral("velocity_limit_mm_s")
        << QStringLiteral("[1e308, 1e308, 1e308, 1e308, 1e308, 1e308]")
        << QStringLiteral("platform.velocity_limit_mm_s: 1e+308 mm/s is outside the (0, 1000000] "
                          "mm/s a project file allows");
    QTest::newRow("JSON stroke [500, 1e308]")
        << QStringLiteral("json") << QStringLiteral("stroke_mm") << QStringLiteral("[500, 1e308]")
        << QStringLiteral("platform.stroke_mm: 1e+308 mm is outside the (0, 1000000] mm a "
                          "project file allows");
    QTest::newRow("CSV acceleration 1e308")
        << QStringLiteral("csv") << QStringLiteral("acceleration_limit_mm_s2")
        << QStringLiteral("1e308,1e308,1e308,1e308,1e308,1e308")
        << QStringLiteral("acceleration_limit_mm_s2: 1e+308 mm/s^2 is outside the (0, 1000000] "
                          "mm/s^2 a project file allows");
}

void TestHostileInputs::absurdDeclaredLimits()
{
    QFETCH(QString, format);
    QFETCH(QString, key);
    QFETCH(QString, value);
    QFETCH(QString, message);
    const test::Exported e = test::planExample(QStringLiteral("paper-table3.json"), 10.0);
    const QString file = m_dir.filePath(QStringLiteral("m.") + format);
    QString text =
        QString::fromUtf8(format == QLatin1String("json") ? serializeMotion(*e.motion, file)
                                                          : serializeMotionCsv(*e.motion, file));
    const QRegularExpression declared(format == QLatin1String("json")
                                          ? QStringLiteral("\"%1\": \\[[^\\]]*\\]").arg(key)
                                          : QStringLiteral("# %1: [^\\n]*").arg(key));
    QVERIFY(text.contains(declared));
    text.replace(declared, format == QLatin1String("json")
                               ? QStringLiteral("\"%1\": %2").arg(key, value)
                               : QStringLiteral("# %1: %2").arg(key, value));
    writeAll(file, text.toUtf8());
    const MotionCheck check = verifyMotionFile(file);
    QVERIFY(!check.ok);
    QCOMPARE(check.message, file + QStringLiteral(": ") + message);
}

void TestHostileInputs::failedWriteNamesItsCause()
{
    // A disk that fills up, for real: a child process whose files may not grow past 64 KiB
    // (RLIMIT_FSIZE, SIGXFSZ ignored), so that write(2) fails with EFBIG as a full disk fails
    // with ENOSPC. The child reports writeFileAtomically's message through a pipe.
    const QString path = m_dir.filePath(QStringLiteral("out.json"));
    writeAll(path, "the file before\n");
    int fds[2];
    QCOMPARE(::pipe(fds), 0);
    const pid_t child = ::fork();
    QVERIFY(child >= 0);
    if (child == 0) {
        ::close(fds[0]);
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{64 * 1024, 64 * 1024};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        QString error;
        const bool ok = writeFileAtomically(
            path,
            [](QIODevice &file) {
                const QByteArray piece(4096, 'x');
                for (int i = 0; i < 64; ++i)
                    file.write(piece); // unchecked, as a careless writer would
                return true;
            },
            &error);
        const QByteArray text = ok ? QByteArray("written") : error.toUtf8();
        [[maybe_unused]] const ssize_t n = ::write(fds[1], text.constData(), size_t(text.size()));
        ::_exit(0);
    }
    ::close(fds[1]);
    QByteArray got;
    char buffer[4096];
    for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;)
        got.append(buffer, qsizetype(n));
    ::close(fds[0]);
    int status = 0;
    QCOMPARE(::waitpid(child, &status, 0), child);
    QCOMPARE(QString::fromUtf8(got),
             path + QStringLiteral(": cannot write the file: File too large"));
    // Nothing half-written: the old file as it was, no temporary file beside it.
    QFile before(path);
    QVERIFY(before.open(QIODevice::ReadOnly));
    QCOMPARE(before.readAll(), QByteArray("the file before\n"));
    QCOMPARE(QDir(m_dir.path()).entryList({QStringLiteral("out.json*")}, QDir::Files),
             QStringList{QStringLiteral("out.json")});
}

QTEST_GUILESS_MAIN(TestHostileInputs)
#include "tst_hostile_inputs.moc"
