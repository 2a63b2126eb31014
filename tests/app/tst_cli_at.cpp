// --at SECONDS (issue 11): the screenshot's time cursor. The parser in-process for what it reads
// (a decimal point, never a decimal comma read as ten times the time), and the program run as a
// script runs it for what a mistake gives: one line naming --at and the value, exit status 2.
#include "app_run.h"
#include "cli_parser.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace Qt::StringLiterals;
using bs::app::CommandLineRequest;
using bs::app::parseCommandLine;
using Action = CommandLineRequest::Action;

namespace {

CommandLineRequest parse(const QStringList &arguments)
{
    return parseCommandLine(QStringList{u"balance-studio"_s} + arguments);
}

} // namespace

class TestCliAt : public QObject
{
    Q_OBJECT

private slots:
    void readsSeconds_data();
    void readsSeconds();
    void noAtNoTime();
    void badValues_data();
    void badValues();
    void onlyWithScreenshot_data();
    void onlyWithScreenshot();
    void mistakesExitTwoWithOneLine_data();
    void mistakesExitTwoWithOneLine();
    void helpTellsOfAt();
};

void TestCliAt::readsSeconds_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<double>("seconds");
    const QString project = app_test::example("paper-table3.json");
    QTest::newRow("after the project")
        << QStringList{u"--screenshot"_s, u"out.png"_s, project, u"--at"_s, u"2.5"_s} << 2.5;
    QTest::newRow("before --screenshot")
        << QStringList{u"--at"_s, u"12"_s, u"--screenshot"_s, u"out.png"_s, project} << 12.0;
    QTest::newRow("--at=value") << QStringList{u"--screenshot=out.png"_s, u"--at=0.125"_s} << 0.125;
    QTest::newRow("zero, the start")
        << QStringList{u"--screenshot"_s, u"out.png"_s, u"--at"_s, u"0"_s} << 0.0;
    QTest::newRow("exponent") << QStringList{u"--screenshot"_s, u"o.png"_s, u"--at"_s, u"1e1"_s}
                              << 10.0;
    // Past the plan's end is not the parser's to judge: the window clamps it with a warning.
    QTest::newRow("large") << QStringList{u"--screenshot"_s, u"o.png"_s, u"--at"_s, u"3600"_s}
                           << 3600.0;
}

void TestCliAt::readsSeconds()
{
    QFETCH(QStringList, arguments);
    QFETCH(double, seconds);
    const CommandLineRequest request = parse(arguments);
    QVERIFY2(request.action == Action::Screenshot, qPrintable(request.error));
    QVERIFY(request.atSeconds.has_value());
    QCOMPARE(*request.atSeconds, seconds);
    QVERIFY(request.outputPath.endsWith(u".png"_s));
}

void TestCliAt::noAtNoTime()
{
    const CommandLineRequest request = parse({u"--screenshot"_s, u"out.png"_s});
    QVERIFY(request.action == Action::Screenshot);
    QVERIFY(!request.atSeconds.has_value());
}

void TestCliAt::badValues_data()
{
    QTest::addColumn<QString>("value");
    QTest::newRow("decimal comma, not 15 s") << u"1,5"_s;
    QTest::newRow("negative") << u"-1"_s;
    QTest::newRow("negative small") << u"-0.001"_s;
    QTest::newRow("not a number") << u"nan"_s;
    QTest::newRow("infinite") << u"inf"_s;
    QTest::newRow("too large for a double") << u"1e400"_s;
    QTest::newRow("empty") << QString();
    QTest::newRow("a unit") << u"5s"_s;
    QTest::newRow("a word") << u"end"_s;
}

void TestCliAt::badValues()
{
    QFETCH(QString, value);
    const CommandLineRequest request =
        parse({u"--screenshot"_s, u"out.png"_s, u"--at"_s, value, u"project.json"_s});
    QVERIFY(request.action == Action::UsageError);
    QVERIFY(!request.atSeconds.has_value());
    QVERIFY2(request.error.startsWith(u"--at"_s), qPrintable(request.error));
    QVERIFY2(request.error.contains(u'"' + value + u'"'), qPrintable(request.error));
}

void TestCliAt::onlyWithScreenshot_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("expected");
    const QString project = app_test::example("paper-table3.json");
    QTest::newRow("the window") << QStringList{u"--at"_s, u"5"_s, project}
                                << u"--at needs --screenshot"_s;
    QTest::newRow("--plan") << QStringList{u"--plan"_s, project, u"--at"_s, u"5"_s}
                            << u"--at needs --screenshot"_s;
    QTest::newRow("--report") << QStringList{u"--report"_s, u"r.png"_s, u"--project"_s,
                                             project,       u"--at"_s,  u"5"_s}
                              << u"--at needs --screenshot"_s;
    QTest::newRow("an option as its value")
        << QStringList{u"--screenshot"_s, u"o.png"_s, u"--at"_s, u"--plan"_s, project}
        << u"--at needs SECONDS right after it, got the option --plan"_s;
    QTest::newRow("no value") << QStringList{u"--screenshot"_s, u"o.png"_s, u"--at"_s}
                              << u"Missing value after '--at'."_s;
    QTest::newRow("another option beside it")
        << QStringList{u"--screenshot"_s, u"o.png"_s, u"--at"_s, u"1"_s, u"--json"_s}
        << u"--screenshot OUT.png takes at most --at SECONDS and a PROJECT, and no other option"_s;
}

void TestCliAt::onlyWithScreenshot()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, expected);
    const CommandLineRequest request = parse(arguments);
    QVERIFY(request.action == Action::UsageError);
    QCOMPARE(request.error, expected);
}

void TestCliAt::mistakesExitTwoWithOneLine_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("named");
    const QString project = app_test::example("paper-table3.json");
    QTest::newRow("decimal comma")
        << QStringList{u"--screenshot"_s, u"never.png"_s, u"--at"_s, u"2,5"_s, project}
        << u"\"2,5\""_s;
    QTest::newRow("negative") << QStringList{u"--screenshot"_s, u"never.png"_s, u"--at=-3"_s,
                                             project}
                              << u"\"-3\""_s;
    QTest::newRow("without --screenshot")
        << QStringList{u"--at"_s, u"5"_s, project} << u"--screenshot"_s;
}

void TestCliAt::mistakesExitTwoWithOneLine()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, named);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // Run where an output would land, to see that nothing is written.
    for (QString &argument : arguments)
        if (argument == u"never.png"_s)
            argument = dir.filePath(argument);
    const app_test::Run run = app_test::runApp(arguments);
    QCOMPARE(run.exitCode, 2);
    const QStringList lines = run.errLines();
    QCOMPARE(lines.size(), 1);
    QVERIFY2(lines.constFirst().contains(u"--at"_s), qPrintable(run.describe()));
    QVERIFY2(lines.constFirst().contains(named), qPrintable(run.describe()));
    QVERIFY(run.out.isEmpty());
    QVERIFY(!QFile::exists(dir.filePath(u"never.png"_s)));
}

void TestCliAt::helpTellsOfAt()
{
    const app_test::Run run = app_test::runApp({u"--help"_s});
    QCOMPARE(run.exitCode, 0);
    const QString help = QString::fromUtf8(run.out);
    QVERIFY2(help.contains(u"--at <SECONDS>"_s), qPrintable(help));
    QVERIFY(help.contains(u"With --screenshot"_s));
}

QTEST_GUILESS_MAIN(TestCliAt)
#include "tst_cli_at.moc"
