// --find-shortest-time checked against a bisection over whole `--plan --total-time T --json`
// runs done here, as a user with a shell loop would (issue 9): on the paper's example and on the
// scene-synchronised surf example with its pins and hold.
#include "app_run.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

using namespace Qt::StringLiterals;
using app_test::example;
using app_test::Run;
using app_test::runApp;

namespace {

QJsonObject jsonOf(const Run &run)
{
    return QJsonDocument::fromJson(run.out).object();
}

} // namespace

class TestShortestTimeCli : public QObject
{
    Q_OBJECT
private slots:
    void agreesWithABisectionOverPlanRuns_data()
    {
        QTest::addColumn<QString>("project");
        QTest::newRow("paper example") << example("paper-table3.json");
        QTest::newRow("surf with pins and a hold") << example("surf-sync.json");
    }
    void agreesWithABisectionOverPlanRuns()
    {
        QFETCH(QString, project);
        const Run search = runApp({u"--plan"_s, project, u"--json"_s, u"--find-shortest-time"_s});
        const QJsonObject found = jsonOf(search);
        QVERIFY2(found[u"shortest_feasible_time_s"_s].isDouble(), qPrintable(search.describe()));
        const double shortest = found[u"shortest_feasible_time_s"_s].toDouble();
        auto feasible = [&](double total) {
            const Run run = runApp({u"--plan"_s, project, u"--json"_s, u"--total-time"_s,
                                    QString::number(total, 'f', 6)});
            const QString status = jsonOf(run)[u"status"_s].toString();
            // Below what the pins allow the total time is an input error: not feasible either.
            return run.exitCode == 0 && status == u"ok"_s;
        };
        // A bracket: the search's answer must itself plan, and half of it must not.
        QVERIFY2(feasible(shortest), qPrintable(QString::number(shortest, 'f', 6)));
        double lo = 0.5 * shortest, hi = shortest;
        QVERIFY(!feasible(lo));
        while (hi - lo > 5e-4 * hi)
            (feasible(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
        // The search brackets to 0.1 %; the full planner's restarts may plan a little below the
        // search's single-SQP probes, never far.
        QVERIFY2(std::abs(shortest - hi) <= 2e-3 * hi,
                 qPrintable(u"--find-shortest-time %1 s, bisection over --plan %2 s"_s
                                .arg(shortest, 0, 'f', 4)
                                .arg(hi, 0, 'f', 4)));
        qInfo("%s: --find-shortest-time %.4f s, bisection over --plan runs %.4f s",
              QTest::currentDataTag(), shortest, hi);
    }
    // An infeasible plan offers its smallest feasible time; --find-shortest-time gives the same
    // one, as the window does (it searched from T_min before, bracketing differently: 4.9131 s
    // and 4.9108 s in one summary).
    void oneAnswerForAnInfeasiblePlan()
    {
        const Run run = runApp({u"--plan"_s, example("paper-table3.json"), u"--json"_s,
                                u"--find-shortest-time"_s, u"--total-time"_s, u"4.5"_s});
        QCOMPARE(run.exitCode, 3);
        const QJsonObject found = jsonOf(run);
        QVERIFY2(found[u"min_feasible_time_s"_s].isDouble(), qPrintable(run.describe()));
        QCOMPARE(found[u"shortest_feasible_time_s"_s].toDouble(),
                 found[u"min_feasible_time_s"_s].toDouble());
    }
};

QTEST_GUILESS_MAIN(TestShortestTimeCli)
#include "tst_shortest_time_cli.moc"
