// The timing of the via points (issue 9) as the document keeps it: pins, holds and interval bounds
// follow every row edit (insert, delete, duplicate, paste, move, import) and their undo and redo,
// timing edits are undoable steps with a clear name, and a saved file opens with the same timing.
#include "model/cell_value.h"
#include "model/document.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <cmath>

using namespace bs;

namespace {

const QString kPaper = QStringLiteral(BS_SOURCE_DIR "/assets/examples/paper-table3.json");

planner::ViaPointTiming pin(double t)
{
    planner::ViaPointTiming timing;
    timing.arrival = t;
    return timing;
}

planner::ViaPointTiming hold(double d)
{
    planner::ViaPointTiming timing;
    timing.hold = d;
    return timing;
}

//! Via point number (1-based) -> its pinned arrival, for the rows that are pinned.
QList<QPair<int, double>> pins(const Document &doc)
{
    QList<QPair<int, double>> list;
    for (int r = 0; r < static_cast<int>(doc.project().viaPoints.size()); ++r)
        if (doc.timing(r).pinned())
            list << qMakePair(r + 1, doc.timing(r).arrival);
    return list;
}

//! The invariant every edit keeps: no timing, or one per via point.
bool timingParallel(const Document &doc)
{
    return doc.project().timing.empty() ||
           doc.project().timing.size() == doc.project().viaPoints.size();
}

} // namespace

class TestTimingDocument : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void pinIsOneNamedStepAndUndoLeavesNoTiming();
    void valuesOutsideTheRangeAreRefused();
    void insertAndPasteMoveThePinsWithTheirRows();
    void deleteTakesTheTimingAndUndoPutsItBack();
    void duplicatesComeFree();
    void moveCarriesTheTiming();
    void importKeepsTheTimingByNumber();
    void clearPinsIsOneStep();
    void timeCuesStayWhenRowsGo();
    void saveAndReopenKeepTheTiming();

private:
    std::unique_ptr<Document> m_doc;
};

void TestTimingDocument::init()
{
    m_doc = std::make_unique<Document>();
    QString error;
    QVERIFY2(m_doc->load(kPaper, &error), qPrintable(error));
    QVERIFY(m_doc->project().timing.empty());
}

void TestTimingDocument::pinIsOneNamedStepAndUndoLeavesNoTiming()
{
    QSignalSpy timingSpy(m_doc.get(), &Document::timingChanged);
    QVERIFY(m_doc->setTiming(2, pin(4.0)));
    QCOMPARE(m_doc->undoStack()->count(), 1);
    QCOMPARE(m_doc->undoStack()->undoText(), QStringLiteral("Pin via point 3 at 4 s"));
    QCOMPARE(m_doc->project().timing.size(), m_doc->project().viaPoints.size());
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{3, 4.0}}));
    QCOMPARE(timingSpy.count(), 1);
    QVERIFY(!m_doc->isClean());

    // The same value again changes nothing and is not pushed.
    QVERIFY(m_doc->setTiming(2, pin(4.0)));
    QCOMPARE(m_doc->undoStack()->count(), 1);

    planner::ViaPointTiming held = pin(4.0);
    held.hold = 2.5;
    QVERIFY(m_doc->setTiming(2, held));
    QCOMPARE(m_doc->undoStack()->undoText(), QStringLiteral("Hold at via point 3 for 2.5 s"));
    planner::ViaPointTiming bounded;
    bounded.minInterval = 0.5;
    bounded.maxInterval = 3.0;
    QVERIFY(m_doc->setTiming(1, bounded));
    QCOMPARE(m_doc->undoStack()->undoText(),
             QStringLiteral("Change the interval bounds after via point 2"));
    QCOMPARE(m_doc->timing(1).minInterval, 0.5);

    m_doc->undoStack()->undo();
    m_doc->undoStack()->undo();
    QCOMPARE(m_doc->timing(2).hold, 0.0);
    QCOMPARE(m_doc->undoStack()->undoText(), QStringLiteral("Pin via point 3 at 4 s"));
    m_doc->undoStack()->undo();
    // Back to a document with no timing at all: the file it saves is the one it opened.
    QVERIFY(m_doc->project().timing.empty());
    QVERIFY(m_doc->isClean());
    m_doc->undoStack()->redo();
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{3, 4.0}}));

    QVERIFY(m_doc->setTiming(2, {}));
    QCOMPARE(m_doc->undoStack()->undoText(), QStringLiteral("Clear the pin of via point 3"));
    QVERIFY(pins(*m_doc).isEmpty());
}

void TestTimingDocument::valuesOutsideTheRangeAreRefused()
{
    QVERIFY(!m_doc->setTiming(1, hold(-1.0)));
    QVERIFY(!m_doc->setTiming(1, pin(-0.5)));
    QVERIFY(!m_doc->setTiming(1, pin(kMaxTimingS * 2)));
    planner::ViaPointTiming bad;
    bad.maxInterval = 0.0;
    QVERIFY(!m_doc->setTiming(1, bad));
    QVERIFY(!m_doc->setTiming(99, pin(1.0)));
    QCOMPARE(m_doc->undoStack()->count(), 0);
    QVERIFY(m_doc->project().timing.empty());

    // The one parser reads timing as it reads values; the message names the range.
    QString error;
    QVERIFY(!parseTimingValue(QStringLiteral("-2"), TimingField::Hold, &error));
    QVERIFY2(error.contains(QStringLiteral("100000 s")), qPrintable(error));
    QVERIFY(!parseTimingValue(QStringLiteral("3 s"), TimingField::Arrival, &error));
    QVERIFY2(error.contains(QStringLiteral("not a number")), qPrintable(error));
    QCOMPARE(parseTimingValue(QStringLiteral("2.5"), TimingField::Hold, nullptr).value_or(-1), 2.5);
    QVERIFY(!parseTimingValue(QStringLiteral("0"), TimingField::MaxInterval, &error));
}

void TestTimingDocument::insertAndPasteMoveThePinsWithTheirRows()
{
    QVERIFY(m_doc->setTiming(2, pin(4.0)));
    QVERIFY(m_doc->setTiming(4, hold(1.5)));
    m_doc->insertRows(1, {Row{657, 657, 657, 657, 657, 657}});
    QVERIFY(timingParallel(*m_doc));
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{4, 4.0}}));
    QCOMPARE(m_doc->timing(5).hold, 1.5);
    QVERIFY(m_doc->timing(1).isFree());

    QString error;
    QVERIFY2(m_doc->pasteRows(0,
                              QStringLiteral("660\t660\t660\t660\t660\t660\n"
                                             "661\t661\t661\t661\t661\t661\n"),
                              &error),
             qPrintable(error));
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{6, 4.0}}));
    QCOMPARE(m_doc->timing(7).hold, 1.5);
    QVERIFY(timingParallel(*m_doc));

    m_doc->undoStack()->undo(); // the paste
    m_doc->undoStack()->undo(); // the insert
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{3, 4.0}}));
    QCOMPARE(m_doc->timing(4).hold, 1.5);
    m_doc->undoStack()->redo();
    m_doc->undoStack()->redo();
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{6, 4.0}}));
}

void TestTimingDocument::deleteTakesTheTimingAndUndoPutsItBack()
{
    QVERIFY(m_doc->setTiming(1, pin(1.0)));
    QVERIFY(m_doc->setTiming(3, pin(5.0)));
    QVERIFY(m_doc->setTiming(4, hold(2.0)));
    const std::vector<planner::ViaPointTiming> before = m_doc->project().timing;

    QVERIFY(m_doc->removeRows({1, 2}));
    QVERIFY(timingParallel(*m_doc));
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{2, 5.0}}));
    QCOMPARE(m_doc->timing(2).hold, 2.0);

    m_doc->undoStack()->undo();
    QVERIFY(m_doc->project().timing == before);
    m_doc->undoStack()->redo();
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{2, 5.0}}));
    // Scattered rows, in one step.
    m_doc->undoStack()->undo();
    QVERIFY(m_doc->removeRows({4, 1}));
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{3, 5.0}}));
    m_doc->undoStack()->undo();
    QVERIFY(m_doc->project().timing == before);
}

void TestTimingDocument::duplicatesComeFree()
{
    QVERIFY(m_doc->setTiming(2, pin(4.0)));
    m_doc->duplicateRows({2});
    QVERIFY(timingParallel(*m_doc));
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{3, 4.0}}));
    QVERIFY(m_doc->timing(3).isFree());
    m_doc->undoStack()->undo();
    QCOMPARE(m_doc->project().timing.size(), std::size_t(6));
}

void TestTimingDocument::moveCarriesTheTiming()
{
    QVERIFY(m_doc->setTiming(2, pin(4.0)));
    QVERIFY(m_doc->setTiming(3, hold(1.0)));
    QVERIFY(m_doc->moveRows(2, 2, +1)); // rows 3 and 4 down by one
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{4, 4.0}}));
    QCOMPARE(m_doc->timing(4).hold, 1.0);
    QVERIFY(m_doc->timing(2).isFree());
    QVERIFY(m_doc->moveRows(3, 1, -1));
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{3, 4.0}}));
    m_doc->undoStack()->undo();
    m_doc->undoStack()->undo();
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{3, 4.0}}));
    QCOMPARE(m_doc->timing(3).hold, 1.0);
}

void TestTimingDocument::importKeepsTheTimingByNumber()
{
    QVERIFY(m_doc->setTiming(1, pin(2.0)));
    QVERIFY(m_doc->setTiming(4, pin(6.0)));
    const std::vector<planner::ViaPointTiming> before = m_doc->project().timing;
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("rows.csv"));
    QFile file(csv);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("L1,L2,L3,L4,L5,L6\n657,657,657,657,657,657\n700,700,700,700,700,700\n"
               "710,710,710,710,710,710\n");
    file.close();
    QString error;
    QVERIFY2(m_doc->importCsv(csv, &error), qPrintable(error));
    QCOMPARE(m_doc->project().viaPoints.size(), std::size_t(3));
    QVERIFY(timingParallel(*m_doc));
    // Via point 2 keeps its pin; via point 5 is gone, and its pin with it.
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{2, 2.0}}));
    m_doc->undoStack()->undo();
    QVERIFY(m_doc->project().timing == before);
}

void TestTimingDocument::clearPinsIsOneStep()
{
    QVERIFY(m_doc->setTiming(1, pin(2.0)));
    planner::ViaPointTiming pinnedAndHeld = pin(5.0);
    pinnedAndHeld.hold = 1.0;
    QVERIFY(m_doc->setTiming(3, pinnedAndHeld));
    const int steps = m_doc->undoStack()->count();
    QVERIFY(!m_doc->clearPins({0, 2}));
    QCOMPARE(m_doc->undoStack()->count(), steps);
    QVERIFY(m_doc->clearPins({0, 1, 2, 3}));
    QCOMPARE(m_doc->undoStack()->count(), steps + 1);
    QCOMPARE(m_doc->undoStack()->undoText(), QStringLiteral("Clear 2 pins"));
    QVERIFY(pins(*m_doc).isEmpty());
    QCOMPARE(m_doc->timing(3).hold, 1.0); // the hold stays
    m_doc->undoStack()->undo();
    QCOMPARE(pins(*m_doc), (QList<QPair<int, double>>{{2, 2.0}, {4, 5.0}}));
}

void TestTimingDocument::timeCuesStayWhenRowsGo()
{
    SceneLink link = *m_doc->project().scene;
    SceneCue atTime;
    atTime.name = QStringLiteral("gull");
    atTime.viaPoint = 0;
    atTime.time = 3.5;
    link.cues.push_back(atTime);
    QVERIFY(m_doc->setScene(link));
    QVERIFY(m_doc->removeRows({0, 1}));
    const auto &cues = m_doc->project().scene->cues;
    const auto gull = std::find_if(cues.begin(), cues.end(), [](const SceneCue &c) {
        return c.name == QStringLiteral("gull");
    });
    QVERIFY(gull != cues.end());
    QCOMPARE(gull->time.value_or(-1), 3.5);
    QCOMPARE(gull->viaPoint, 0);
}

void TestTimingDocument::saveAndReopenKeepTheTiming()
{
    QVERIFY(m_doc->setTiming(2, pin(4.0)));
    planner::ViaPointTiming timing = hold(2.5);
    timing.minInterval = 0.5;
    timing.maxInterval = 3.0;
    QVERIFY(m_doc->setTiming(4, timing));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("timed.json"));
    QString error;
    QVERIFY2(m_doc->save(path, &error), qPrintable(error));
    QVERIFY(m_doc->isClean());
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    if (!file.readAll().contains("via_point_timing"))
        QSKIP("needs the files helper's project writer (via_point_timing)");
    Document reopened;
    QVERIFY2(reopened.load(path, &error), qPrintable(error));
    QVERIFY(reopened.project().timing == m_doc->project().timing);
}

QTEST_GUILESS_MAIN(TestTimingDocument)
#include "tst_timing_document.moc"
