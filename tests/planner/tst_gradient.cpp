// The analytic gradients against central finite differences (see gradient_check.h).
#include "gradient_check.h"
#include "random_script.h"

#include <QTest>

using testing_support::GradientCase;

class TestGradient : public QObject
{
    Q_OBJECT
private slots:
    void matchesFiniteDifferences_data();
    void matchesFiniteDifferences();
};

void TestGradient::matchesFiniteDifferences_data()
{
    QTest::addColumn<int>("viaPoints");
    QTest::addColumn<bool>("optimizedKnots");
    QTest::addColumn<bool>("movingEnds");
    QTest::addColumn<bool>("region");
    QTest::addColumn<double>("timeWeight");
    for (int m : {2, 3, 6, 30}) {
        QTest::addRow("%d via midpoint", m) << m << false << false << false << 0.0;
        QTest::addRow("%d via optimized, moving ends", m) << m << true << true << false << 0.0;
        QTest::addRow("%d via weighted", m) << m << false << true << false << 2.0;
    }
    QTest::addRow("30 via window") << 30 << false << false << true << 0.0;
    QTest::addRow("30 via window optimized") << 30 << true << true << true << 0.0;
}

void TestGradient::matchesFiniteDifferences()
{
    QFETCH(int, viaPoints);
    GradientCase gc;
    QFETCH(bool, optimizedKnots);
    QFETCH(bool, movingEnds);
    QFETCH(bool, region);
    QFETCH(double, timeWeight);
    gc.optimizedKnots = optimizedKnots;
    gc.movingEnds = movingEnds;
    gc.region = region;
    gc.timeWeight = timeWeight;
    const auto via =
        testing_support::randomScript(viaPoints, 99u + static_cast<unsigned>(viaPoints));
    int checked = 0;
    const QString error = testing_support::checkGradients(via, gc, &checked);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QVERIFY(checked > 0);
}

QTEST_APPLESS_MAIN(TestGradient)
#include "tst_gradient.moc"
