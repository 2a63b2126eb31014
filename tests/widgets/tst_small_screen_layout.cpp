// The window on a small screen (issue 8, item 21): at 1024x700 the charts' legend shows every
// cylinder, so that each can be clicked to hide it; at the first-start size the via-point table
// needs no horizontal scrollbar and no header is cut, in English and in Chinese.
#include "model/document.h"
#include "model/via_point_model.h"
#include "widgets/main_window.h"
#include "widgets/plan_charts.h"
#include "widgets/via_point_editor.h"

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QFontMetrics>
#include <QGraphicsTextItem>
#include <QHeaderView>
#include <QLegend>
#include <QRegularExpression>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableView>
#include <QTest>
#include <QTranslator>
#include <QUndoStack>

#include <memory>

using namespace bs;
using namespace bs::widgets;

namespace {

const QString kJointExample = QStringLiteral(BS_SOURCE_DIR "/assets/examples/paper-table3.json");
const QString kPoseExample = QStringLiteral(BS_SOURCE_DIR "/assets/examples/paper-table2.json");
constexpr int kPlanTimeoutMs = 30000; // only against hangs

//! Every graphics item below `item`.
void collect(QGraphicsItem *item, QList<QGraphicsItem *> &out)
{
    for (QGraphicsItem *child : item->childItems()) {
        out << child;
        collect(child, out);
    }
}

} // namespace

class TestSmallScreenLayout : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void legendShowsEveryCylinderAt1024x700();
    void viaPointTableFitsAtFirstStart_data();
    void viaPointTableFitsAtFirstStart();

private:
    std::unique_ptr<QTranslator> m_translator;
};

void TestSmallScreenLayout::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true); // QSettings go to a test location
}

void TestSmallScreenLayout::legendShowsEveryCylinderAt1024x700()
{
    MainWindow window;
    window.setAutoReplan(false);
    QString error;
    QVERIFY2(window.openFile(kJointExample, &error), qPrintable(error));
    // Planned at a larger size, then made smaller, the way a user shrinks the window.
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSignalSpy shown(&window, &MainWindow::planShown);
    QVERIFY(window.plan());
    QVERIFY(shown.wait(kPlanTimeoutMs));
    window.resize(1024, 700);
    QCoreApplication::processEvents();
    QCOMPARE(window.size(), QSize(1024, 700));

    QLegend *legend = window.charts()->chart(PlanCharts::Position)->legend();
    QTRY_VERIFY(legend->isVisible());
    QChartView *view = nullptr;
    for (QChartView *v : window.charts()->findChildren<QChartView *>())
        if (v->chart() == legend->parentItem())
            view = v;
    QVERIFY(view);
    // What the user sees of the legend: its rect, cut to the chart view's viewport.
    const QRectF shownRect = view->mapToScene(view->viewport()->rect()).boundingRect();
    const QRectF legendRect =
        legend->sceneBoundingRect().intersected(shownRect).adjusted(-1, -1, 1, 1);
    // The label of each cylinder's entry: shown, and wholly inside the legend.
    QList<QGraphicsItem *> items;
    collect(legend, items);
    const QRegularExpression cylinder(QStringLiteral("^L[1-6]$"));
    QStringList seen;
    for (QGraphicsItem *item : std::as_const(items)) {
        auto *text = dynamic_cast<QGraphicsTextItem *>(item);
        if (!text || !cylinder.match(text->toPlainText()).hasMatch())
            continue;
        const QRectF r = text->sceneBoundingRect();
        QVERIFY2(text->isVisible(), qPrintable(text->toPlainText() + QStringLiteral(" is hidden")));
        QVERIFY2(legendRect.contains(r),
                 qPrintable(QStringLiteral("%1 at %2..%3 outside the legend %4..%5")
                                .arg(text->toPlainText())
                                .arg(r.left())
                                .arg(r.right())
                                .arg(legendRect.left())
                                .arg(legendRect.right())));
        seen << text->toPlainText();
    }
    seen.sort();
    QCOMPARE(seen, QStringList({"L1", "L2", "L3", "L4", "L5", "L6"}));
    window.document()->undoStack()->setClean();
}

void TestSmallScreenLayout::viaPointTableFitsAtFirstStart_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("example");
    QTest::newRow("English, lengths") << QString() << kJointExample;
    QTest::newRow("English, poses") << QString() << kPoseExample;
    QTest::newRow("Chinese, lengths") << QStringLiteral("zh_CN") << kJointExample;
    QTest::newRow("Chinese, poses") << QStringLiteral("zh_CN") << kPoseExample;
}

void TestSmallScreenLayout::viaPointTableFitsAtFirstStart()
{
    QFETCH(QString, language);
    QFETCH(QString, example);
    m_translator.reset();
    if (!language.isEmpty()) {
        m_translator = std::make_unique<QTranslator>();
        QVERIFY(m_translator->load(QStringLiteral(BS_BINARY_DIR "/app/balance-studio_") + language +
                                   QStringLiteral(".qm")));
        QCoreApplication::installTranslator(m_translator.get());
    }
    {
        // No saved geometry (test settings): the window opens at its first-start size.
        MainWindow window;
        window.setAutoReplan(false);
        QString error;
        QVERIFY2(window.openFile(example, &error), qPrintable(error));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTableView *table = window.viaPointEditor()->view();
        QHeaderView *header = table->horizontalHeader();
        QTRY_VERIFY(header->length() > 0);
        QCoreApplication::processEvents();
        // The values and the reach column are in view without scrolling; the timing columns
        // after them (issue 9) may need the horizontal scrollbar on a screen this small.
        const int valuesEnd = header->sectionPosition(ViaPointModel::kReachColumn) +
                              header->sectionSize(ViaPointModel::kReachColumn);
        QVERIFY2(valuesEnd <= table->viewport()->width(),
                 qPrintable(QStringLiteral("values and reach %1 px in %2 at %3x%4")
                                .arg(valuesEnd)
                                .arg(table->viewport()->width())
                                .arg(window.width())
                                .arg(window.height())));
        const QFontMetrics metrics(header->font());
        for (int c = 0; c < header->count(); ++c) {
            const QString text =
                table->model()->headerData(c, Qt::Horizontal, Qt::DisplayRole).toString();
            // The style's header margins, about 4 px on each side.
            const int needed = metrics.horizontalAdvance(text) + 8;
            QVERIFY2(header->sectionSize(c) >= needed,
                     qPrintable(QStringLiteral("\"%1\" needs %2 px, its section is %3 px")
                                    .arg(text)
                                    .arg(needed)
                                    .arg(header->sectionSize(c))));
        }
        window.document()->undoStack()->setClean();
    }
    if (m_translator)
        QCoreApplication::removeTranslator(m_translator.get());
}

QTEST_MAIN(TestSmallScreenLayout)
#include "tst_small_screen_layout.moc"
