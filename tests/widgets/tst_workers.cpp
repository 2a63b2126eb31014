// The widgets' worker threads (widgets/src/gui_handover.h): each result reaches the GUI thread,
// an owner that goes waits for its threads first and gets none of their results.
#include "gui_handover.h"

#include <QCoreApplication>
#include <QTest>
#include <QThread>

#include <algorithm>
#include <atomic>
#include <memory>
#include <semaphore>
#include <vector>

using bs::widgets::detail::Workers;

class TestWorkers : public QObject
{
    Q_OBJECT

private slots:
    void resultsReachTheGuiThread();
    void anOwnerGoneWaitsAndGetsNoResult();
    void waitForDoneDropsResultsAndStaysUsable();
};

void TestWorkers::resultsReachTheGuiThread()
{
    Workers workers;
    std::vector<int> got;
    std::vector<bool> onGui;
    for (int i = 0; i < 8; ++i)
        workers.run([i] { return i * i; },
                    [&](int result) {
                        got.push_back(result);
                        onGui.push_back(QThread::currentThread() ==
                                        QCoreApplication::instance()->thread());
                    });
    QCOMPARE(workers.count(), 8);
    QTRY_COMPARE(got.size(), std::size_t(8));
    QCOMPARE(workers.count(), 0);
    std::sort(got.begin(), got.end()); // in the order the work finished
    QCOMPARE(got, (std::vector<int>{0, 1, 4, 9, 16, 25, 36, 49}));
    QVERIFY(std::all_of(onGui.begin(), onGui.end(), [](bool b) { return b; }));
}

void TestWorkers::anOwnerGoneWaitsAndGetsNoResult()
{
    auto release = std::make_shared<std::binary_semaphore>(0);
    auto finished = std::make_shared<std::atomic<bool>>(false);
    bool called = false;
    {
        Workers workers;
        workers.run(
            [release, finished] {
                release->acquire(); // held until the owner is about to go
                *finished = true;
                return 1;
            },
            [&called](int) { called = true; });
        release->release();
    } // ~Workers: the work may still be running; the destructor waits for it
    QVERIFY(finished->load());
    // Its hand-over was posted before the thread ended; run it: it finds no owner.
    QCoreApplication::processEvents();
    QVERIFY(!called);
}

void TestWorkers::waitForDoneDropsResultsAndStaysUsable()
{
    Workers workers;
    int called = 0;
    workers.run([] { return 1; }, [&called](int) { ++called; });
    workers.waitForDone();
    QCOMPARE(workers.count(), 0);
    QCoreApplication::processEvents();
    QCOMPARE(called, 0);
    workers.run([] { return 2; }, [&called](int v) { called += v; });
    QTRY_COMPARE(called, 2);
}

QTEST_GUILESS_MAIN(TestWorkers)
#include "tst_workers.moc"
