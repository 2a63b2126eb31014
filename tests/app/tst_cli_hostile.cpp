// Issue 14 from the command line, as a script meets it: a device, a FIFO without a writer or a
// folder given to --plan, --export, --report or --verify is one clear line and exit 1, never a
// hang; duplicated keys and absurd declared limits are refused; a write that fails names its
// cause and leaves nothing; --total-time outside the project format's bounds is a usage error.
#include "app_run.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>

#include <sys/resource.h>
#include <sys/stat.h>

using namespace Qt::StringLiterals;
using app_test::example;
using app_test::readAll;
using app_test::Run;
using app_test::runApp;
using app_test::writeAll;

class TestCliHostile : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void notARegularFile_data();
    void notARegularFile();
    void duplicatedKeys();
    void absurdDeclaredLimits();
    void fullDiskNamesTheCause();
    void totalTimeBounds_data();
    void totalTimeBounds();

private:
    QTemporaryDir m_dir;
    QString m_fifo;
};

void TestCliHostile::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_fifo = m_dir.filePath(u"fifo"_s);
    QCOMPARE(::mkfifo(QFile::encodeName(m_fifo).constData(), 0600), 0);
}

void TestCliHostile::notARegularFile_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("input");
    QTest::addColumn<QString>("why");
    const QString notRegular = u"is not a regular file"_s;
    const QString out = m_dir.filePath(u"m.json"_s);
    const std::pair<const char *, std::pair<QString, QString>> inputs[] = {
        {"/dev/zero", {u"/dev/zero"_s, notRegular}},
        {"/dev/urandom", {u"/dev/urandom"_s, notRegular}},
        {"FIFO", {m_fifo, notRegular}},
        {"folder", {m_dir.path(), u"is a folder, not a file"_s}},
    };
    for (const auto &[name, input] : inputs) {
        const QString &path = input.first;
        QTest::addRow("--plan %s", name) << QStringList{u"--plan"_s, path} << path << input.second;
        QTest::addRow("--export %s", name)
            << QStringList{u"--export"_s, out, u"--project"_s, path} << path << input.second;
        QTest::addRow("--report %s", name)
            << QStringList{u"--report"_s, m_dir.filePath(u"r.pdf"_s), u"--project"_s, path} << path
            << input.second;
        QTest::addRow("--verify %s", name)
            << QStringList{u"--verify"_s, path} << path << input.second;
    }
}

void TestCliHostile::notARegularFile()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, input);
    QFETCH(QString, why);
    const Run run = runApp(arguments);
    QCOMPARE(run.exitCode, 1); // -2 would be a hang
    QCOMPARE(run.errLines().size(), 1);
    QVERIFY2(run.err.contains((input + u": "_s + why).toUtf8()), qPrintable(run.describe()));
    QVERIFY(!QFile::exists(m_dir.filePath(u"m.json"_s)));
    QVERIFY(!QFile::exists(m_dir.filePath(u"r.pdf"_s)));
}

void TestCliHostile::duplicatedKeys()
{
    // The project: two velocity limits; it planned with the second.
    QByteArray project = readAll(example("paper-table3.json"));
    QVERIFY(project.contains("\"preset\": \"g-balance\""));
    project.replace("\"preset\": \"g-balance\"",
                    "\"preset\": \"g-balance\", \"velocity_limit_mm_s\": [50, 50, 50, 50, 50, 50], "
                    "\"velocity_limit_mm_s\": [100, 100, 100, 100, 100, 100]");
    const QString path = m_dir.filePath(u"twice.json"_s);
    writeAll(path, project);
    const Run plan = runApp({u"--plan"_s, path});
    QCOMPARE(plan.exitCode, 1);
    QVERIFY2(plan.err.contains(": platform.velocity_limit_mm_s: is given more than once"),
             qPrintable(plan.describe()));

    // The motion file: 50 declared first, then the file's own limits.
    const QString motion = m_dir.filePath(u"dup.json"_s);
    const Run exported =
        runApp({u"--export"_s, motion, u"--project"_s, example("paper-table3.json")});
    QCOMPARE(exported.exitCode, 0);
    QByteArray json = readAll(motion);
    json.insert(json.indexOf("\"velocity_limit_mm_s\""),
                "\"velocity_limit_mm_s\": [50, 50, 50, 50, 50, 50], ");
    writeAll(motion, json);
    const Run verify = runApp({u"--verify"_s, motion});
    QCOMPARE(verify.exitCode, 1);
    QVERIFY2(verify.err.contains(": platform.velocity_limit_mm_s: is given more than once"),
             qPrintable(verify.describe()));
}

void TestCliHostile::absurdDeclaredLimits()
{
    const QString motion = m_dir.filePath(u"absurd.json"_s);
    QCOMPARE(runApp({u"--export"_s, motion, u"--project"_s, example("paper-table3.json")}).exitCode,
             0);
    QCOMPARE(runApp({u"--verify"_s, motion}).exitCode, 0);
    QString json = QString::fromUtf8(readAll(motion));
    const QRegularExpression velocity(u"\"velocity_limit_mm_s\": \\[[^\\]]*\\]"_s);
    QVERIFY(json.contains(velocity));
    json.replace(velocity,
                 u"\"velocity_limit_mm_s\": [1e308, 1e308, 1e308, 1e308, 1e308, 1e308]"_s);
    writeAll(motion, json.toUtf8());
    const Run run = runApp({u"--verify"_s, motion});
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.err.contains("platform.velocity_limit_mm_s: 1e+308 mm/s is outside the (0, "
                              "1000000] mm/s a project file allows"),
             qPrintable(run.describe()));
}

void TestCliHostile::fullDiskNamesTheCause()
{
    // The export's write fails for real: its files may not grow past 64 KiB (RLIMIT_FSIZE with
    // SIGXFSZ ignored: write(2) fails with EFBIG, as a full disk fails with ENOSPC).
    const QString out = m_dir.filePath(u"big.json"_s);
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(u"LANG"_s, u"C"_s);
    env.remove(u"DISPLAY"_s);
    process.setProcessEnvironment(env);
    process.setChildProcessModifier([] {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{64 * 1024, 64 * 1024};
        ::setrlimit(RLIMIT_FSIZE, &limit);
    });
    process.start(
        QStringLiteral(BS_APP_BINARY),
        {u"--export"_s, out, u"--project"_s, example("paper-table3.json"), u"--rate"_s, u"1000"_s});
    QVERIFY(process.waitForFinished(app_test::kTimeoutMs));
    const QByteArray err = process.readAllStandardError();
    QCOMPARE(process.exitCode(), 1);
    QVERIFY2(err.contains(": cannot write the file: File too large"), err.constData());
    QVERIFY2(!err.contains("Unknown error"), err.constData());
    QCOMPARE(QDir(m_dir.path()).entryList({u"big.json*"_s}, QDir::Files), QStringList());
}

void TestCliHostile::totalTimeBounds_data()
{
    QTest::addColumn<QString>("seconds");
    QTest::addColumn<int>("exitCode");
    QTest::newRow("1e10") << u"1e10"_s << 2;
    QTest::newRow("1e150") << u"1e150"_s << 2;
    QTest::newRow("just above 100000") << u"100000.001"_s << 2;
    QTest::newRow("0") << u"0"_s << 2;
    QTest::newRow("100000, the bound") << u"100000"_s << 0;
}

void TestCliHostile::totalTimeBounds()
{
    QFETCH(QString, seconds);
    QFETCH(int, exitCode);
    const Run run = runApp({u"--plan"_s, example("paper-table3.json"), u"--total-time"_s, seconds});
    QCOMPARE(run.exitCode, exitCode);
    if (exitCode == 2) {
        QCOMPARE(run.errLines().size(), 1);
        QVERIFY2(run.err.contains("--total-time: expected a number of seconds above 0 and at most "
                                  "100000, got \"" +
                                  seconds.toUtf8() + "\""),
                 qPrintable(run.describe()));
    }
}

QTEST_GUILESS_MAIN(TestCliHostile)
#include "tst_cli_hostile.moc"
