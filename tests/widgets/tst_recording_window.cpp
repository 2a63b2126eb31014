// Issue 13 in the window: File > Import recording makes the bundled weight shift a project that is
// unsaved and planned; a bad recording is named in the dialog and Import stays greyed. Tools >
// Assess balance shows the measures of a recording (the same numbers as the model's), per
// phase, side by side with a second recording, and saves the report as a PDF; a bad file is named
// and the dialog goes on. Every wait is for a signal (the workers), never a sleep.
#include "model/assessment.h"
#include "model/document.h"
#include "widgets/assess_dialog.h"
#include "widgets/assessment_report.h"
#include "widgets/main_window.h"
#include "widgets/recording_import_dialog.h"
#include "window_fixture.h"

#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSet>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace bs;
using namespace bs::widgets;
using namespace testing_support;

namespace {

const QString kWeightShift = QStringLiteral(BS_SOURCE_DIR "/assets/examples/weight-shift.tsv");

//! The example with its joints' horizontal positions scaled by `factor`: the same timing and
//! events, a sway `factor` times as wide.
QString scaledCopy(const QTemporaryDir &dir, double factor)
{
    QFile in(kWeightShift);
    if (!in.open(QIODevice::ReadOnly))
        qFatal("cannot read the example");
    QList<QByteArray> header;
    QByteArray out;
    for (QByteArray line : in.readAll().split('\n')) {
        if (line.startsWith('#') || line.trimmed().isEmpty()) {
            out += line + '\n';
            continue;
        }
        QList<QByteArray> cells = line.split('\t');
        if (header.isEmpty()) {
            header = cells;
            out += line + '\n';
            continue;
        }
        for (qsizetype i = 0; i < cells.size(); ++i) {
            const QByteArray name = header.value(i).trimmed();
            bool ok = false;
            const double v = cells[i].trimmed().toDouble(&ok);
            if (ok && (name.endsWith(".PosX") || name.endsWith(".PosZ")))
                cells[i] = QByteArray::number(v * factor, 'f', 6);
        }
        out += cells.join('\t') + '\n';
    }
    const QString path = dir.filePath(QStringLiteral("wider.tsv"));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(out) != out.size())
        qFatal("cannot write the copy");
    return path;
}

} // namespace

class TestRecordingWindow : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void importDialogPreviewsAndRefusesBadFiles();
    void importedProjectIsUnsavedAndPlanned();
    void assessShowsTheModelsMeasuresPerPhase();
    void assessComparesTwoRecordings();
    void assessSavesAReport();
    void assessNamesABadFileAndGoesOn();
    void dialogsHaveDistinctMnemonicsAndEnterNeverBrowses();

private:
    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;
};

void TestRecordingWindow::initTestCase()
{
    isolateSettings();
    QVERIFY(m_dir.isValid());
}

void TestRecordingWindow::init()
{
    openPaperWindow(m_window);
}

void TestRecordingWindow::cleanup()
{
    closeWindow(m_window);
}

void TestRecordingWindow::importDialogPreviewsAndRefusesBadFiles()
{
    RecordingImportDialog dialog;
    QPushButton *ok = dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
    QVERIFY(!ok->isEnabled());
    QSignalSpy imported(&dialog, &RecordingImportDialog::imported);
    dialog.setRecordingPath(kWeightShift);
    QVERIFY(imported.wait(kPlanTimeoutMs));
    QVERIFY2(dialog.result(), qPrintable(dialog.summaryText()));
    QVERIFY(ok->isEnabled());
    // 60 s at one via point a second: 61, and the two gaps the reader bridged are noted.
    QCOMPARE(dialog.result()->project.viaPoints.size(), std::size_t(61));
    QVERIFY2(dialog.summaryText().contains(QStringLiteral("61 via points")),
             qPrintable(dialog.summaryText()));
    QVERIFY2(dialog.summaryText().contains(QStringLiteral("RKnee")),
             qPrintable(dialog.summaryText()));
    // The trunk leans at the start (roll 1.15, pitch 3.175 deg): said, with the way to avoid it.
    QVERIFY2(dialog.summaryText().contains(QStringLiteral("Via point 1 is tilted (roll 1.15 deg, "
                                                          "pitch 3.17 deg")),
             qPrintable(dialog.summaryText()));
    // A shorter interval re-imports on its own.
    RecordingImportSettings s = dialog.settings();
    s.intervalS = 2.0;
    dialog.setSettings(s);
    QVERIFY(imported.wait(kPlanTimeoutMs));
    QCOMPARE(dialog.result()->project.viaPoints.size(), std::size_t(31));

    // Not a recording: named, with its line; Import greyed.
    const QString bad = m_dir.filePath(QStringLiteral("bad.tsv"));
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("time_s\tLHip.PosX\n0\t1\n");
    file.close();
    dialog.setRecordingPath(bad);
    QVERIFY(imported.wait(kPlanTimeoutMs));
    QVERIFY(!dialog.result());
    QVERIFY(!ok->isEnabled());
    QVERIFY2(dialog.summaryText().contains(bad), qPrintable(dialog.summaryText()));
}

void TestRecordingWindow::importedProjectIsUnsavedAndPlanned()
{
    QVERIFY(m_window->importRecordingAction());
    QVERIFY(m_window->importRecordingAction()->isEnabled());
    m_window->importRecordingAction()->trigger();
    auto *dialog = m_window->findChild<RecordingImportDialog *>();
    QVERIFY(dialog);
    QSignalSpy imported(dialog, &RecordingImportDialog::imported);
    dialog->setRecordingPath(kWeightShift);
    QVERIFY(imported.wait(kPlanTimeoutMs));
    QVERIFY(dialog->result());
    QSignalSpy shown(m_window.get(), &MainWindow::planShown);
    dialog->accept();
    QCOMPARE(m_window->document()->project().viaPoints.size(), std::size_t(61));
    QVERIFY(m_window->document()->filePath().isEmpty());
    QVERIFY2(!m_window->document()->isClean(), "an import not yet saved must ask to be saved");
    QVERIFY(m_window->isWindowModified());
    // Planned without asking: the plan of the new document is shown.
    QVERIFY(shown.wait(kPlanTimeoutMs));
}

void TestRecordingWindow::assessShowsTheModelsMeasuresPerPhase()
{
    m_window->assessAction()->trigger();
    auto *dialog = m_window->findChild<AssessDialog *>();
    QVERIFY(dialog);
    QVERIFY(dialog->isVisible());
    QSignalSpy assessed(dialog, &AssessDialog::assessed);
    dialog->setRecordingPath(kWeightShift);
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    QVERIFY2(dialog->assessment(), qPrintable(dialog->errorText()));

    // The table is the model's numbers, row for row (the same words as the report's).
    QString error;
    const auto recording = loadRecording(kWeightShift, &error);
    QVERIFY2(recording, qPrintable(error));
    const auto expected = assessRecording(*recording, {}, &error);
    QVERIFY(expected);
    const auto rows = measureRows(expected->whole.measures);
    QTableWidget *table = dialog->table();
    QCOMPARE(table->rowCount(), int(rows.size()));
    QCOMPARE(table->columnCount(), 2);
    for (int r = 0; r < table->rowCount(); ++r) {
        QVERIFY(table->item(r, 0)->text().startsWith(rows[std::size_t(r)].name));
        QCOMPARE(table->item(r, 1)->text(), measureText(rows[std::size_t(r)]));
    }
    // The phases between events A and B: three, each selectable.
    auto *phase = dialog->findChild<QComboBox *>();
    QCOMPARE(phase->count(), 1 + int(expected->phases.size()));
    QCOMPARE(expected->phases.size(), std::size_t(3));
    dialog->setPhase(2); // "A to B"
    QVERIFY(phase->currentText().startsWith(QStringLiteral("A to B")));
    const auto phaseRows = measureRows(expected->phases[1].measures);
    QCOMPARE(table->item(0, 1)->text(), measureText(phaseRows[0]));

    // A range: the measures of 10 s to 40 s.
    dialog->setRange(10.0, 40.0);
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    QVERIFY(dialog->assessment());
    QVERIFY(std::abs(dialog->assessment()->whole.from - 10.0) < 0.05);
    QVERIFY(std::abs(dialog->assessment()->whole.to - 40.0) < 0.05);
}

void TestRecordingWindow::assessComparesTwoRecordings()
{
    AssessDialog dialog;
    QSignalSpy assessed(&dialog, &AssessDialog::assessed);
    dialog.setRecordingPath(kWeightShift);
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    dialog.setComparedPath(scaledCopy(m_dir, 1.5));
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    QVERIFY2(dialog.compared(), qPrintable(dialog.errorText()));
    QTableWidget *table = dialog.table();
    QCOMPARE(table->columnCount(), 4);
    // A sway 1.5 times as wide, horizontally: the horizontal path 1.5 times as long (+50 %),
    // the ellipse's area 2.25 times as large (+125 %).
    const auto rowOf = [&](const QString &key) {
        const auto rows = measureRows(dialog.assessment()->whole.measures);
        for (std::size_t r = 0; r < rows.size(); ++r)
            if (rows[r].key == key)
                return int(r);
        return -1;
    };
    const int path = rowOf(QStringLiteral("path_length_horizontal_mm"));
    const int area = rowOf(QStringLiteral("ellipse_area_95_mm2"));
    QVERIFY(path >= 0 && area >= 0);
    QCOMPARE(table->item(path, 3)->text(), QStringLiteral("+50.0 %"));
    QCOMPARE(table->item(area, 3)->text(), QStringLiteral("+125.0 %"));
}

void TestRecordingWindow::assessSavesAReport()
{
    AssessDialog dialog;
    QSignalSpy assessed(&dialog, &AssessDialog::assessed);
    dialog.setRecordingPath(kWeightShift);
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    QSignalSpy saved(&dialog, &AssessDialog::reportSaved);
    const QString path = m_dir.filePath(QStringLiteral("report.pdf"));
    dialog.saveReport(path);
    QVERIFY(saved.wait(kPlanTimeoutMs));
    QVERIFY2(saved.at(0).at(0).toBool(), qPrintable(saved.at(0).at(1).toString()));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.read(5) == "%PDF-");
    QVERIFY(file.size() > 10000);
    // A folder that does not exist: named, nothing left behind, the dialog goes on.
    const QString nowhere = m_dir.filePath(QStringLiteral("no/such/folder/r.pdf"));
    dialog.saveReport(nowhere);
    QVERIFY(saved.wait(kPlanTimeoutMs));
    QVERIFY(!saved.at(1).at(0).toBool());
    QVERIFY2(saved.at(1).at(1).toString().contains(nowhere),
             qPrintable(saved.at(1).at(1).toString()));
    QVERIFY(!QFile::exists(nowhere));
}

void TestRecordingWindow::assessNamesABadFileAndGoesOn()
{
    AssessDialog dialog;
    QSignalSpy assessed(&dialog, &AssessDialog::assessed);
    const QString missing = m_dir.filePath(QStringLiteral("missing.tsv"));
    dialog.setRecordingPath(missing);
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    QVERIFY(!dialog.assessment());
    QVERIFY2(dialog.errorText().contains(missing), qPrintable(dialog.errorText()));
    QCOMPARE(dialog.table()->rowCount(), 0);
    // A range beyond the recording: the range is named.
    dialog.setRecordingPath(kWeightShift);
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    QVERIFY(dialog.assessment());
    dialog.setRange(70.0, std::nullopt);
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    QVERIFY(!dialog.assessment());
    QVERIFY2(dialog.errorText().contains(QStringLiteral("70 s")), qPrintable(dialog.errorText()));
    // The mistake does not lock the dialog: the range stays editable, Whole recording resets it.
    auto *whole = dialog.findChild<QPushButton *>(QString(), Qt::FindChildrenRecursively);
    for (QPushButton *b : dialog.findChildren<QPushButton *>())
        if (b->text().contains(QStringLiteral("Whole")))
            whole = b;
    QVERIFY(whole->isEnabled());
    for (QDoubleSpinBox *box : dialog.findChildren<QDoubleSpinBox *>())
        QVERIFY(box->isEnabled());
    // A reversed range is named as such.
    dialog.setRange(50.0, 45.0);
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    QVERIFY2(dialog.errorText().contains(QStringLiteral("not after its start")),
             qPrintable(dialog.errorText()));
    whole->click();
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    QVERIFY(dialog.assessment());
    // Another recording starts with its whole range, whatever range the last one had.
    dialog.setRange(70.0, std::nullopt);
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    QVERIFY(!dialog.assessment());
    dialog.setRecordingPath(scaledCopy(m_dir, 1.0));
    QVERIFY(assessed.wait(kPlanTimeoutMs));
    QVERIFY2(dialog.assessment(), qPrintable(dialog.errorText()));
    QCOMPARE(dialog.assessment()->whole.from, 0.0);
}

namespace {

//! The mnemonic letters of a dialog's labels and buttons, each as often as it is used.
QStringList mnemonics(const QWidget &dialog)
{
    QStringList letters;
    const auto add = [&](const QString &text) {
        const qsizetype at = text.indexOf(u'&');
        if (at >= 0 && at + 1 < text.size() && text[at + 1] != u'&')
            letters << text.mid(at + 1, 1).toLower();
    };
    for (const QLabel *label : dialog.findChildren<QLabel *>())
        if (label->buddy())
            add(label->text());
    for (const QAbstractButton *button : dialog.findChildren<QAbstractButton *>())
        add(button->text());
    return letters;
}

} // namespace

void TestRecordingWindow::dialogsHaveDistinctMnemonicsAndEnterNeverBrowses()
{
    RecordingImportDialog import;
    AssessDialog assess;
    for (const QWidget *dialog :
         {static_cast<QWidget *>(&import), static_cast<QWidget *>(&assess)}) {
        const QStringList letters = mnemonics(*dialog);
        QVERIFY(letters.size() >= 3);
        QCOMPARE(QSet<QString>(letters.begin(), letters.end()).size(), letters.size());
        // Every label of a field has a buddy (its "&" is a mnemonic, not shown as "&").
        for (const QLabel *label : dialog->findChildren<QLabel *>())
            QVERIFY2(!label->text().contains(u'&') || label->buddy(), qPrintable(label->text()));
        for (const QPushButton *button : dialog->findChildren<QPushButton *>())
            if (button->text().startsWith(QStringLiteral("Browse")))
                QVERIFY2(!button->autoDefault(), "Enter would open a file chooser");
    }
}

QTEST_MAIN(TestRecordingWindow)
#include "tst_recording_window.moc"
