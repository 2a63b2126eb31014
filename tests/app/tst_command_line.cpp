// balance-studio's command line, run as a separate process the way a script would: exit codes,
// the JSON object, the option overrides and one clear stderr line for every kind of bad input.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace Qt::StringLiterals;

namespace {

constexpr int kTimeoutMs = 60000; // only against hangs

//! The paper's Table 3: one row per via point, one column per cylinder [mm].
const double kTable3[6][6] = {
    {657, 657, 657, 657, 657, 657}, {712, 634, 725, 657, 715, 585}, {702, 685, 729, 716, 701, 601},
    {724, 682, 760, 727, 711, 527}, {722, 660, 779, 711, 754, 541}, {733, 665, 755, 722, 699, 524},
};
//! T_min of Table 3 at 100 mm/s, eq. (23): cylinder 6 travels 193 mm.
constexpr double kTable3TMin = 1.93;

struct Run
{
    bool finished = false;
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
    QStringList errLines() const
    {
        return QString::fromUtf8(err).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    }
};

Run runApp(const QStringList &arguments)
{
    QProcess process;
    process.start(QStringLiteral(BS_APP_BINARY), arguments);
    Run run;
    run.finished =
        process.waitForFinished(kTimeoutMs) && process.exitStatus() == QProcess::NormalExit;
    if (!run.finished)
        process.kill();
    run.exitCode = process.exitCode();
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

QString describe(const Run &run)
{
    return u"exit %1\nstdout: %2\nstderr: %3"_s.arg(run.exitCode)
        .arg(QString::fromUtf8(run.out), QString::fromUtf8(run.err));
}

QJsonArray table3Rows()
{
    QJsonArray rows;
    for (const auto &row : kTable3) {
        QJsonArray r;
        for (double v : row)
            r.append(v);
        rows.append(r);
    }
    return rows;
}

//! The paper's example in joint space: Table 3, T = 8 s, zero boundary, g-balance limits.
QJsonObject paperProject()
{
    return QJsonObject{
        {u"format"_s, u"balance-studio-project"_s},
        {u"version"_s, 1},
        {u"name"_s, u"Paper table 3"_s},
        {u"platform"_s, QJsonObject{{u"preset"_s, u"g-balance"_s}}},
        {u"joint_via_points_mm"_s, table3Rows()},
        {u"boundary"_s, QJsonObject{{u"start_velocity_mm_s"_s, 0},
                                    {u"end_velocity_mm_s"_s, 0},
                                    {u"start_acceleration_mm_s2"_s, 0},
                                    {u"end_acceleration_mm_s2"_s, 0}}},
        {u"time_policy"_s, QJsonObject{{u"kind"_s, u"fixed"_s}, {u"total_time_s"_s, 8}}},
        {u"virtual_knots"_s, u"midpoint"_s},
    };
}

//! A workspace project (Table 2's first two poses) on the g-balance preset.
QJsonObject workspaceProject()
{
    QJsonObject project = paperProject();
    project.remove(u"joint_via_points_mm"_s);
    project[u"via_points"_s] =
        QJsonArray{QJsonArray{0, 0, 0, 0, 0, 0}, QJsonArray{15, 20, 15, 4, 5, 12}};
    return project;
}

QJsonObject with(QJsonObject object, const QString &key, const QJsonValue &value)
{
    object[key] = value;
    return object;
}

QJsonObject withPlatform(const QJsonObject &project, const QString &key, const QJsonValue &value)
{
    return with(project, u"platform"_s, with(project[u"platform"_s].toObject(), key, value));
}

QJsonObject withPolicy(const QJsonObject &project, const QString &key, const QJsonValue &value)
{
    return with(project, u"time_policy"_s, with(project[u"time_policy"_s].toObject(), key, value));
}

QJsonObject withoutKey(QJsonObject object, const QString &key)
{
    object.remove(key);
    return object;
}

QByteArray toBytes(const QJsonObject &object)
{
    return QJsonDocument(object).toJson();
}

const QStringList kPlanKeys = {
    u"status"_s,
    u"policy"_s,
    u"total_time_s"_s,
    u"t_min_s"_s,
    u"intervals_s"_s,
    u"knot_times_s"_s,
    u"jerk"_s,
    u"baseline_jerk"_s,
    u"max_velocity_mm_s"_s,
    u"max_acceleration_mm_s2"_s,
    u"velocity_limit_mm_s"_s,
    u"acceleration_limit_mm_s2"_s,
    u"iterations"_s,
    u"solve_ms"_s,
    u"violations"_s,
    u"algorithm"_s,
    u"message"_s,
    u"name"_s,
    u"virtual_knots"_s,
    u"windowed"_s,
    u"baseline_feasible"_s,
};

double sum(const QJsonArray &values)
{
    double total = 0.0;
    for (const QJsonValue &v : values)
        total += v.toDouble();
    return total;
}

} // namespace

class TestCommandLine : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();

    void helpAndVersion();
    void screenshotRendersThePlannedWindow();
    void badUsage_data();
    void badUsage();

    void plansBundledExample();
    void jsonHasEveryKey();
    void policyOverride();
    void totalTimeOverride();
    void totalTimeBelowTMin();
    void infeasible();

    void badInput_data();
    void badInput();
    void badInputWithJson();

private:
    QString writeProject(const QString &fileName, const QByteArray &contents);
    Run planJson(const QString &path, const QStringList &extra = {});

    QTemporaryDir m_dir;
    QString m_paper;    //!< paperProject() on disk
    QString m_weighted; //!< the same under the weighted policy, without a total time
};

void TestCommandLine::initTestCase()
{
    QVERIFY2(QFileInfo::exists(QStringLiteral(BS_APP_BINARY)), BS_APP_BINARY);
    QVERIFY(m_dir.isValid());
    m_paper = writeProject(u"paper.json"_s, toBytes(paperProject()));
    m_weighted =
        writeProject(u"weighted.json"_s, toBytes(with(paperProject(), u"time_policy"_s,
                                                      QJsonObject{{u"kind"_s, u"weighted"_s},
                                                                  {u"time_weight"_s, 1},
                                                                  {u"jerk_weight"_s, 1e-5}})));
}

QString TestCommandLine::writeProject(const QString &fileName, const QByteArray &contents)
{
    const QString path = m_dir.filePath(fileName);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(contents) < 0)
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

Run TestCommandLine::planJson(const QString &path, const QStringList &extra)
{
    return runApp(QStringList{u"--plan"_s, path, u"--json"_s} + extra);
}

void TestCommandLine::helpAndVersion()
{
    const Run help = runApp({u"--help"_s});
    QVERIFY2(help.finished, qPrintable(describe(help)));
    QCOMPARE(help.exitCode, 0);
    for (const char *option : {"--plan", "--json", "--policy", "--total-time", "--version"})
        QVERIFY2(help.out.contains(option), option);

    const Run helpAll = runApp({u"--help-all"_s});
    QCOMPARE(helpAll.exitCode, 0);
    QVERIFY(helpAll.out.contains("--plan"));

    const Run version = runApp({u"--version"_s});
    QCOMPARE(version.exitCode, 0);
    QVERIFY2(version.out.contains(BS_VERSION), version.out.constData());
}

void TestCommandLine::screenshotRendersThePlannedWindow()
{
    // Without --plan the program opens the window; --screenshot renders it, planned, to a PNG
    // and exits, with no display (the offscreen platform).
    QTemporaryDir dir;
    const QString png = dir.filePath(u"window.png"_s);
    const QString paper = QStringLiteral(BS_SOURCE_DIR "/assets/examples/paper-table3.json");
    const Run run = runApp({u"--screenshot"_s, png, paper});
    QVERIFY2(run.finished, qPrintable(describe(run)));
    QCOMPARE(run.exitCode, 0);
    QFile file(png);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.read(8) == QByteArray("\x89PNG\r\n\x1a\n", 8));
    QVERIFY(file.size() > 20000);
    // The window was captured once its plan had finished, feasible (the summary's verdict).
    QVERIFY2(run.out.contains("\u2714 Feasible") && run.out.contains("window.png"),
             run.out.constData());
    const Run missing = runApp({u"--screenshot"_s, png, dir.filePath(u"missing.json"_s)});
    QCOMPARE(missing.exitCode, 1);
    QVERIFY2(missing.err.contains("missing.json"), missing.err.constData());
}

void TestCommandLine::badUsage_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("mentions");
    const QString p = u"PAPER"_s; // replaced by the paper project's path
    QTest::newRow("unknown option") << QStringList{u"--frobnicate"_s} << "frobnicate";
    QTest::newRow("unknown policy")
        << QStringList{u"--plan"_s, p, u"--policy"_s, u"fastest"_s} << "fastest";
    QTest::newRow("policy without value") << QStringList{u"--plan"_s, p, u"--policy"_s} << "policy";
    QTest::newRow("total time not a number")
        << QStringList{u"--plan"_s, p, u"--total-time"_s, u"eight"_s} << "eight";
    QTest::newRow("total time negative")
        << QStringList{u"--plan"_s, p, u"--total-time=-3"_s} << "-3";
    QTest::newRow("total time zero")
        << QStringList{u"--plan"_s, p, u"--total-time"_s, u"0"_s} << "total-time";
    QTest::newRow("total time inf")
        << QStringList{u"--plan"_s, p, u"--total-time"_s, u"inf"_s} << "inf";
    QTest::newRow("total time nan")
        << QStringList{u"--plan"_s, p, u"--total-time"_s, u"nan"_s} << "nan";
    QTest::newRow("plan without project") << QStringList{u"--plan"_s} << "PROJECT";
    QTest::newRow("two projects") << QStringList{u"--plan"_s, p, u"other.json"_s} << "other.json";
    QTest::newRow("json without plan") << QStringList{u"--json"_s, p} << "--plan";
    QTest::newRow("total time under weighted")
        << QStringList{u"--plan"_s, p, u"--policy"_s, u"weighted"_s, u"--total-time"_s, u"5"_s}
        << "weighted";
    QTest::newRow("fixed without a total time")
        << QStringList{u"--plan"_s, u"WEIGHTED"_s, u"--policy"_s, u"fixed"_s} << "--total-time";
}

void TestCommandLine::badUsage()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, mentions);
    arguments.replaceInStrings(u"PAPER"_s, m_paper);
    arguments.replaceInStrings(u"WEIGHTED"_s, m_weighted);
    const Run run = runApp(arguments);
    QVERIFY2(run.finished, qPrintable(describe(run)));
    QCOMPARE(run.exitCode, 2);
    QVERIFY2(run.out.isEmpty(), qPrintable(describe(run)));
    QCOMPARE(run.errLines().size(), 1);
    QVERIFY2(QString::fromUtf8(run.err).contains(mentions), qPrintable(describe(run)));
}

void TestCommandLine::plansBundledExample()
{
    // The README's first quick-start command.
    const Run run =
        runApp({u"--plan"_s, QStringLiteral(BS_SOURCE_DIR "/assets/examples/paper-table3.json")});
    QVERIFY2(run.finished, qPrintable(describe(run)));
    QCOMPARE(run.exitCode, 0);
    QVERIFY2(run.err.isEmpty(), run.err.constData());
    for (const char *text : {"Policy", "fixed", "T_min", "Jerk", "Baseline jerk", "feasible",
                             "Algorithm", "Evaluations", "Solve time", "max |v|", "max |a|"})
        QVERIFY2(run.out.contains(text), qPrintable(u"%1 missing in\n%2"_s.arg(
                                             QLatin1String(text), QString::fromUtf8(run.out))));
}

void TestCommandLine::jsonHasEveryKey()
{
    const Run run = planJson(m_paper);
    QVERIFY2(run.finished, qPrintable(describe(run)));
    QCOMPARE(run.exitCode, 0);
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(run.out, &error);
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
    QVERIFY(document.isObject());
    const QJsonObject o = document.object();
    for (const QString &key : kPlanKeys)
        QVERIFY2(o.contains(key), qPrintable(key));

    QCOMPARE(o[u"status"_s].toString(), u"ok"_s);
    QCOMPARE(o[u"policy"_s].toString(), u"fixed"_s);
    QCOMPARE(o[u"name"_s].toString(), u"Paper table 3"_s);
    QCOMPARE(o[u"virtual_knots"_s].toString(), u"midpoint"_s);
    QCOMPARE(o[u"total_time_s"_s].toDouble(), 8.0);
    QVERIFY(std::abs(o[u"t_min_s"_s].toDouble() - kTable3TMin) < 1e-9);
    const QJsonArray intervals = o[u"intervals_s"_s].toArray();
    QCOMPARE(intervals.size(), 5);
    QVERIFY(std::abs(sum(intervals) - 8.0) < 1e-6);
    const QJsonArray knots = o[u"knot_times_s"_s].toArray();
    QCOMPARE(knots.size(), 8); // six via points and two virtual knots
    QVERIFY(std::abs(knots.last().toDouble() - knots.first().toDouble() - 8.0) < 1e-6);
    for (const char *key : {"max_velocity_mm_s", "max_acceleration_mm_s2", "velocity_limit_mm_s",
                            "acceleration_limit_mm_s2"})
        QCOMPARE(o[QLatin1String(key)].toArray().size(), 6);
    for (int j = 0; j < 6; ++j) {
        QVERIFY(o[u"max_velocity_mm_s"_s][j].toDouble() <=
                o[u"velocity_limit_mm_s"_s][j].toDouble() * (1 + 1e-9));
        QVERIFY(o[u"max_acceleration_mm_s2"_s][j].toDouble() <=
                o[u"acceleration_limit_mm_s2"_s][j].toDouble() * (1 + 1e-9));
    }
    QCOMPARE(o[u"velocity_limit_mm_s"_s][0].toDouble(), 100.0);
    QCOMPARE(o[u"acceleration_limit_mm_s2"_s][0].toDouble(), 400.0);
    QVERIFY(o[u"jerk"_s].toDouble() > 0.0);
    QVERIFY(o[u"jerk"_s].toDouble() <= o[u"baseline_jerk"_s].toDouble());
    QVERIFY(o[u"iterations"_s].toInt() > 0);
    QVERIFY(o[u"solve_ms"_s].toDouble() >= 0.0);
    QVERIFY(o[u"violations"_s].toArray().isEmpty());
    QVERIFY(!o[u"algorithm"_s].toString().isEmpty());
    QVERIFY(o[u"windowed"_s].isBool());
    QVERIFY(o[u"baseline_feasible"_s].isBool());
}

void TestCommandLine::policyOverride()
{
    // equal: the paper's ordinary spline, 1.6 s intervals, and itself the baseline.
    const Run equal = planJson(m_paper, {u"--policy"_s, u"equal"_s});
    QVERIFY2(equal.finished, qPrintable(describe(equal)));
    QVERIFY2(equal.exitCode == 0 || equal.exitCode == 3, qPrintable(describe(equal)));
    const QJsonObject e = QJsonDocument::fromJson(equal.out).object();
    QCOMPARE(e[u"policy"_s].toString(), u"equal"_s);
    const QJsonArray intervals = e[u"intervals_s"_s].toArray();
    QCOMPARE(intervals.size(), 5);
    for (const QJsonValue &h : intervals)
        QVERIFY(std::abs(h.toDouble() - 1.6) < 1e-9);
    const double baseline = e[u"baseline_jerk"_s].toDouble();
    QVERIFY(std::abs(e[u"jerk"_s].toDouble() - baseline) <= 1e-9 * baseline);

    // weighted chooses its own total time; the project gives fixed.
    const Run weighted = planJson(m_paper, {u"--policy"_s, u"weighted"_s});
    QVERIFY2(weighted.finished, qPrintable(describe(weighted)));
    QCOMPARE(weighted.exitCode, 0);
    const QJsonObject w = QJsonDocument::fromJson(weighted.out).object();
    QCOMPARE(w[u"policy"_s].toString(), u"weighted"_s);
    QVERIFY(w[u"total_time_s"_s].toDouble() >= kTable3TMin - 1e-9);
}

void TestCommandLine::totalTimeOverride()
{
    const Run run = planJson(m_paper, {u"--total-time"_s, u"10"_s});
    QVERIFY2(run.finished, qPrintable(describe(run)));
    QCOMPARE(run.exitCode, 0);
    const QJsonObject o = QJsonDocument::fromJson(run.out).object();
    QCOMPARE(o[u"total_time_s"_s].toDouble(), 10.0);
    QVERIFY(std::abs(sum(o[u"intervals_s"_s].toArray()) - 10.0) < 1e-6);

    // Both overrides at once: a fixed project planned as equal with its own time.
    const Run both = planJson(m_paper, {u"--policy"_s, u"equal"_s, u"--total-time"_s, u"12.5"_s});
    QVERIFY2(both.finished, qPrintable(describe(both)));
    const QJsonObject b = QJsonDocument::fromJson(both.out).object();
    QCOMPARE(b[u"policy"_s].toString(), u"equal"_s);
    QCOMPARE(b[u"total_time_s"_s].toDouble(), 12.5);

    // A weighted project has no total time of its own; --policy equal takes it from the option.
    const Run equal = planJson(m_weighted, {u"--policy"_s, u"equal"_s, u"--total-time"_s, u"8"_s});
    QVERIFY2(equal.finished, qPrintable(describe(equal)));
    QCOMPARE(equal.exitCode, 0);
    QCOMPARE(QJsonDocument::fromJson(equal.out)[u"total_time_s"_s].toDouble(), 8.0);
}

void TestCommandLine::totalTimeBelowTMin()
{
    // From the project file this is a row of badInput; here T comes from the option.
    const Run run = runApp({u"--plan"_s, m_paper, u"--total-time"_s, u"1.5"_s});
    QVERIFY2(run.finished, qPrintable(describe(run)));
    QCOMPARE(run.exitCode, 1);
    QCOMPARE(run.errLines().size(), 1);
    const QString line = run.errLines().constFirst();
    QVERIFY2(line.contains(u"paper.json"_s) && line.contains(u"1.5"_s) && line.contains(u"1.93"_s),
             qPrintable(line));
}

void TestCommandLine::infeasible()
{
    // Table 3 at T just above T_min with a tiny acceleration limit: velocity allows it, the
    // accelerations cannot.
    const QJsonObject project = withPolicy(
        withPlatform(paperProject(), u"acceleration_limit_mm_s2"_s, 20), u"total_time_s"_s, 2.0);
    const QString path = writeProject(u"infeasible.json"_s, toBytes(project));

    const Run run = planJson(path);
    QVERIFY2(run.finished, qPrintable(describe(run)));
    QCOMPARE(run.exitCode, 3);
    QCOMPARE(run.errLines().size(), 1);
    const QJsonObject o = QJsonDocument::fromJson(run.out).object();
    for (const QString &key : kPlanKeys)
        QVERIFY2(o.contains(key), qPrintable(key));
    QCOMPARE(o[u"status"_s].toString(), u"infeasible"_s);
    QVERIFY(o.contains(u"min_feasible_time_s"_s));
    const QJsonValue minTime = o[u"min_feasible_time_s"_s];
    QVERIFY(minTime.isNull() || minTime.toDouble() > 2.0);
    const QJsonArray violations = o[u"violations"_s].toArray();
    QVERIFY(!violations.isEmpty());
    for (const QJsonValue &v : violations) {
        const QJsonObject violation = v.toObject();
        const int cylinder = violation[u"cylinder"_s].toInt();
        QVERIFY(cylinder >= 1 && cylinder <= 6);
        for (const char *key : {"time_s", "quantity", "value", "limit"})
            QVERIFY2(violation.contains(QLatin1String(key)), key);
    }

    const Run human = runApp({u"--plan"_s, path});
    QCOMPARE(human.exitCode, 3);
    QVERIFY2(human.out.contains("infeasible") && human.out.contains("Violations"),
             human.out.constData());
}

void TestCommandLine::badInput_data()
{
    QTest::addColumn<QString>("fileName");
    QTest::addColumn<QByteArray>("contents");
    QTest::addColumn<QStringList>("mentions"); // besides the file name

    const QJsonObject paper = paperProject();
    const auto row = [](const char *name, const QString &file, const QByteArray &contents,
                        const QStringList &mentions) {
        QTest::newRow(name) << file << contents << mentions;
    };
    const auto s = [](const char *text) { return QString::fromUtf8(text); };

    row("not json", s("not-json.json"), "{ \"format\": ", {});
    row("nan", s("nan.json"),
        toBytes(paper).replace("\"total_time_s\": 8", "\"total_time_s\": NaN"), {});
    row("inf", s("inf.json"),
        toBytes(paper).replace("\"total_time_s\": 8", "\"total_time_s\": 1e999"), {});
    row("not an object", s("array.json"), "[1, 2, 3]", {});
    row("wrong format", s("format.json"), toBytes(with(paper, s("format"), s("motion-file"))),
        {s("format"), s("motion-file")});
    row("newer version", s("version.json"), toBytes(with(paper, s("version"), 99)),
        {s("version"), s("99")});
    row("missing via points", s("no-via.json"),
        toBytes(withoutKey(paper, s("joint_via_points_mm"))), {s("via_points")});
    row("mistyped via points", s("via-string.json"),
        toBytes(with(paper, s("joint_via_points_mm"), s("many"))), {s("joint_via_points_mm")});
    row("missing time policy", s("no-policy.json"), toBytes(withoutKey(paper, s("time_policy"))),
        {s("time_policy")});
    row("mistyped total time", s("time-string.json"),
        toBytes(withPolicy(paper, s("total_time_s"), s("eight"))), {s("total_time_s"), s("eight")});
    row("unknown policy kind", s("kind.json"), toBytes(withPolicy(paper, s("kind"), s("fastest"))),
        {s("kind"), s("fastest")});
    row("absurd total time", s("absurd-time.json"),
        toBytes(withPolicy(paper, s("total_time_s"), 1e300)), {s("total_time_s")});
    row("absurd via point", s("absurd-via.json"),
        toBytes(with(workspaceProject(), s("via_points"),
                     QJsonArray{QJsonArray{0, 0, 0, 0, 0, 0}, QJsonArray{1e300, 0, 0, 0, 0, 0}})),
        {s("via")});
    // Not QJsonArray{QJsonArray{...}}: with one element of its own type, GCC reads that as a list
    // of one and Clang as a copy (found by the Clang build).
    QJsonArray oneRow;
    oneRow.append(QJsonArray{657, 657, 657, 657, 657, 657});
    row("one via point", s("one-via.json"), toBytes(with(paper, s("joint_via_points_mm"), oneRow)),
        {s("joint_via_points_mm")});
    row("short row", s("short-row.json"),
        toBytes(with(workspaceProject(), s("via_points"),
                     QJsonArray{QJsonArray{0, 0, 0, 0, 0, 0}, QJsonArray{15, 20, 15, 4, 5}})),
        {s("via point 2")});
    row("unknown preset", s("preset.json"),
        toBytes(withPlatform(paper, s("preset"), s("hexapod-9000"))),
        {s("preset"), s("hexapod-9000")});
    row("stroke min above max", s("stroke.json"),
        toBytes(withPlatform(paper, s("stroke_mm"), QJsonArray{800, 500})), {s("stroke_mm")});
    row("zero velocity limit", s("zero-vc.json"),
        toBytes(withPlatform(paper, s("velocity_limit_mm_s"), 0)), {s("velocity_limit_mm_s")});
    row("negative acceleration limit", s("negative-ac.json"),
        toBytes(withPlatform(paper, s("acceleration_limit_mm_s2"), -400)),
        {s("acceleration_limit_mm_s2"), s("-400")});
    row("zero total time", s("zero-time.json"), toBytes(withPolicy(paper, s("total_time_s"), 0)),
        {s("total_time_s")});
    row("negative total time", s("negative-time.json"),
        toBytes(withPolicy(paper, s("total_time_s"), -8)), {s("total_time_s"), s("-8")});
    row("total time below T_min", s("below-tmin.json"),
        toBytes(withPolicy(paper, s("total_time_s"), 1.5)), {s("1.5"), s("1.93")});
    row("both weights zero", s("weights.json"),
        toBytes(with(
            paper, s("time_policy"),
            QJsonObject{{s("kind"), s("weighted")}, {s("time_weight"), 0}, {s("jerk_weight"), 0}})),
        {s("weight")});
    QJsonArray unreachableJoints = table3Rows();
    unreachableJoints[2] = QJsonArray{702, 685, 729, 716, 701, 850};
    row("unreachable joint via point", s("unreachable-joint.json"),
        toBytes(with(paper, s("joint_via_points_mm"), unreachableJoints)),
        {s("via point 3"), s("cylinder 6"), s("850")});
    row("unreachable pose", s("unreachable-pose.json"),
        toBytes(with(workspaceProject(), s("via_points"),
                     QJsonArray{QJsonArray{0, 0, 0, 0, 0, 0}, QJsonArray{0, 0, 300, 0, 0, 0}})),
        {s("via point 2"), s("cylinder")});
    QJsonArray dwell = table3Rows();
    dwell[3] = dwell[2];
    row("dwell under min_speed", s("dwell.json"),
        toBytes(with(with(paper, s("joint_via_points_mm"), dwell), s("time_policy"),
                     QJsonObject{{s("kind"), s("min_speed")}})),
        {s("via point")});
}

void TestCommandLine::badInput()
{
    QFETCH(QString, fileName);
    QFETCH(QByteArray, contents);
    QFETCH(QStringList, mentions);
    const QString path = writeProject(fileName, contents);
    const Run run = runApp({u"--plan"_s, path});
    QVERIFY2(run.finished, qPrintable(describe(run)));
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.errLines().size() == 1, qPrintable(describe(run)));
    const QString line = run.errLines().constFirst();
    QVERIFY2(line.contains(fileName), qPrintable(line));
    for (const QString &text : mentions)
        QVERIFY2(line.contains(text), qPrintable(u"'%1' missing in: %2"_s.arg(text, line)));
}

void TestCommandLine::badInputWithJson()
{
    const QString missing = m_dir.filePath(u"does-not-exist.json"_s);
    const QString directory = m_dir.filePath(u"a-directory.json"_s);
    QVERIFY(QDir().mkpath(directory));
    for (const QString &path : {missing, directory}) {
        const Run run = planJson(path);
        QVERIFY2(run.finished, qPrintable(describe(run)));
        QCOMPARE(run.exitCode, 1);
        QCOMPARE(run.errLines().size(), 1);
        QVERIFY2(run.errLines().constFirst().contains(QFileInfo(path).fileName()),
                 run.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(run.out).object();
        QCOMPARE(o[u"status"_s].toString(), u"error"_s);
        QVERIFY(o[u"message"_s].toString().contains(QFileInfo(path).fileName()));
    }

    // An input error found by the planner (T < T_min) comes as JSON too.
    const Run run = planJson(m_paper, {u"--total-time"_s, u"1"_s});
    QCOMPARE(run.exitCode, 1);
    const QJsonObject o = QJsonDocument::fromJson(run.out).object();
    QCOMPARE(o[u"status"_s].toString(), u"error"_s);
    QVERIFY(!o[u"message"_s].toString().isEmpty());
}

QTEST_GUILESS_MAIN(TestCommandLine)
#include "tst_command_line.moc"
