// The Assess balance dialog (widgets/assess_dialog.h).
#include "widgets/assess_dialog.h"

#include "widgets/assessment_report.h"

#include "gui_handover.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPainter>
#include <QPushButton>
#include <QScrollBar>
#include <QTableWidget>
#include <QVBoxLayout>

namespace bs::widgets {

//! The two drawings of the report, side by side, for the phase shown.
class SwayPlot : public QWidget
{
public:
    SwayPlot()
    {
        setMinimumSize(520, 260);
        setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    }
    void setTraces(std::vector<SwayTrace> traces)
    {
        m_traces = std::move(traces);
        update();
    }

protected:
    void paintEvent(QPaintEvent *) override
    {
        QPainter p(this);
        p.fillRect(rect(), Qt::white);
        if (m_traces.empty())
            return;
        const QRectF r = rect();
        paintHorizontalPath(p, QRectF(r.left(), r.top(), r.width() / 2, r.height()), m_traces);
        paint3dPath(p, QRectF(r.left() + r.width() / 2, r.top(), r.width() / 2, r.height()),
                    m_traces);
    }

private:
    std::vector<SwayTrace> m_traces;
};

namespace {

struct Result
{
    std::optional<Assessment> first, second;
    QString error;
};

//! Reads and assesses one recording (on the worker).
std::optional<Assessment> assessFile(const QString &path, const AssessmentSettings &settings,
                                     QString *error)
{
    const auto recording = loadRecording(path, error);
    if (!recording)
        return std::nullopt;
    return assessRecording(*recording, settings, error);
}

} // namespace

AssessDialog::AssessDialog(QWidget *parent)
    : QDialog(parent)
    , m_workers(std::make_unique<detail::Workers>())
{
    setWindowTitle(tr("Assess balance"));
    auto *layout = new QVBoxLayout(this);
    auto *form = new QFormLayout;
    const auto fileRow = [&](QLineEdit *&edit, const QString &title, const QString &placeholder) {
        edit = new QLineEdit;
        edit->setPlaceholderText(placeholder);
        auto *browseButton = new QPushButton(tr("Browse…"));
        browseButton->setAutoDefault(false); // Enter in the dialog never opens a file chooser
        auto *row = new QHBoxLayout;
        row->addWidget(edit, 1);
        row->addWidget(browseButton);
        connect(browseButton, &QPushButton::clicked, this,
                [this, &edit, title] { browse(edit, title); });
        connect(edit, &QLineEdit::editingFinished, this, &AssessDialog::reassess);
        return row;
    };
    // A row of a layout gets no buddy from QFormLayout: the labels are made here, so that their
    // mnemonics work (and show as mnemonics, not as "&").
    const auto labelFor = [](const QString &text, QWidget *buddy) {
        auto *label = new QLabel(text);
        label->setBuddy(buddy);
        return label;
    };
    QHBoxLayout *recordingRow = fileRow(m_recording, tr("Choose the recording to assess"),
                                        tr("A recording (.tsv or .csv)"));
    form->addRow(labelFor(tr("&Recording:"), m_recording), recordingRow);
    QHBoxLayout *comparedRow = fileRow(m_comparedEdit, tr("Choose the recording to compare with"),
                                       tr("Optional: a second recording, e.g. after training"));
    form->addRow(labelFor(tr("&Compare with:"), m_comparedEdit), comparedRow);
    m_from = new QDoubleSpinBox;
    m_to = new QDoubleSpinBox;
    for (QDoubleSpinBox *box : {m_from, m_to}) {
        box->setDecimals(2);
        box->setSuffix(tr(" s"));
        box->setRange(0.0, 0.0);
        box->setEnabled(false);
        box->setKeyboardTracking(false);
    }
    m_wholeButton = new QPushButton(tr("&Whole recording"));
    m_wholeButton->setEnabled(false);
    auto *rangeRow = new QHBoxLayout;
    rangeRow->addWidget(m_from);
    rangeRow->addWidget(new QLabel(tr("to")));
    rangeRow->addWidget(m_to);
    rangeRow->addWidget(m_wholeButton);
    rangeRow->addStretch(1);
    form->addRow(tr("&From:"), rangeRow);
    qobject_cast<QLabel *>(form->labelForField(rangeRow))->setBuddy(m_from);
    m_phase = new QComboBox;
    m_phase->setEnabled(false);
    form->addRow(tr("&Phase:"), m_phase);
    layout->addLayout(form);

    m_status = new QLabel;
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_status);

    auto *results = new QHBoxLayout;
    m_table = new QTableWidget;
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setMinimumWidth(420);
    // All fourteen measures without scrolling at the dialog's size.
    m_table->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
    results->addWidget(m_table, 0);
    m_plot = new SwayPlot;
    results->addWidget(m_plot, 1);
    layout->addLayout(results, 1);
    m_notes = new QLabel;
    m_notes->setWordWrap(true);
    m_notes->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_notes);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    m_saveButton = buttons->addButton(tr("&Save report…"), QDialogButtonBox::ActionRole);
    m_saveButton->setEnabled(false);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_saveButton, &QPushButton::clicked, this, &AssessDialog::askReportPath);
    connect(m_from, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { setRange(v, m_rangeTo); });
    connect(m_to, &QDoubleSpinBox::valueChanged, this,
            [this](double v) { setRange(m_rangeFrom, v); });
    connect(m_wholeButton, &QPushButton::clicked, this,
            [this] { setRange(std::nullopt, std::nullopt); });
    connect(m_phase, &QComboBox::currentIndexChanged, this, &AssessDialog::showPhase);
    resize(1100, 700);
}

AssessDialog::~AssessDialog()
{
    // ~QDialog hides the dialog, and a line edit losing the focus then emits editingFinished:
    // it must not reach reassess() on an object that is no longer an AssessDialog.
    for (QLineEdit *edit : {m_recording, m_comparedEdit})
        edit->disconnect(this);
}

bool AssessDialog::isBusy() const
{
    return m_workers->count() > 0;
}

void AssessDialog::browse(QLineEdit *edit, const QString &title)
{
    const QString path =
        QFileDialog::getOpenFileName(this, title, QFileInfo(edit->text()).absolutePath(),
                                     tr("Recordings (*.tsv *.csv *.txt);;All files (*)"));
    if (path.isEmpty())
        return;
    edit->setText(path);
    reassess();
}

void AssessDialog::setRecordingPath(const QString &path)
{
    m_recording->setText(path);
    m_rangeFrom.reset();
    m_rangeTo.reset();
    reassess();
}

void AssessDialog::setComparedPath(const QString &path)
{
    m_comparedEdit->setText(path);
    reassess();
}

void AssessDialog::setRange(std::optional<double> from, std::optional<double> to)
{
    m_rangeFrom = from;
    m_rangeTo = to;
    reassess();
}

QString AssessDialog::errorText() const
{
    return m_assessment ? QString() : m_status->text();
}

void AssessDialog::reassess()
{
    const QString first = m_recording->text().trimmed();
    const QString second = m_comparedEdit->text().trimmed();
    // Another recording starts with its whole range.
    if (m_requested && m_requested->first != first) {
        m_rangeFrom.reset();
        m_rangeTo.reset();
    }
    // editingFinished also comes when a field merely loses the focus: nothing new to assess.
    const Request request{first, second, m_rangeFrom, m_rangeTo};
    if (m_requested && *m_requested == request && (m_assessment || isBusy()))
        return; // a failed one may be tried again (the file fixed meanwhile)
    m_requested = request;
    const int generation = ++m_generation;
    if (first.isEmpty()) {
        m_assessment.reset();
        m_compared.reset();
        m_status->setText(tr("Choose a recording to assess."));
        showResult();
        emit assessed();
        return;
    }
    AssessmentSettings settings;
    settings.from = m_rangeFrom;
    settings.to = m_rangeTo;
    m_status->setText(tr("Reading %1…").arg(QFileInfo(first).fileName()));
    m_workers->run(
        [first, second, settings] {
            Result r;
            r.first = assessFile(first, settings, &r.error);
            if (r.first && !second.isEmpty()) {
                // The second recording over the same stretch of its own time when a range is set,
                // else its whole length.
                r.second = assessFile(second, settings, &r.error);
                if (!r.second)
                    r.first.reset();
            }
            return r;
        },
        [this, generation](const Result &result) {
            if (generation != m_generation)
                return; // a newer request is on its way
            m_assessment = result.first;
            m_compared = result.second;
            m_status->setText(result.error);
            showResult();
            emit assessed();
        });
}

void AssessDialog::showResult()
{
    const bool ok = m_assessment.has_value();
    m_saveButton->setEnabled(ok);
    // After a range the recording does not allow, the range stays editable (and Whole recording
    // resets it): a mistake in it must never lock the dialog.
    const bool rangeSet = m_rangeFrom.has_value() || m_rangeTo.has_value();
    m_wholeButton->setEnabled(ok || rangeSet);
    for (QDoubleSpinBox *box : {m_from, m_to})
        box->setEnabled(ok || rangeSet);
    if (ok) {
        const QSignalBlocker blockFrom(m_from), blockTo(m_to);
        // The range the spin boxes may take is the recording's; the values are the range used.
        m_from->setRange(m_assessment->recordingStart, m_assessment->recordingEnd);
        m_to->setRange(m_assessment->recordingStart, m_assessment->recordingEnd);
        m_from->setValue(m_assessment->whole.from);
        m_to->setValue(m_assessment->whole.to);
        m_status->setText(
            m_compared ? tr("%1 compared with %2.")
                             .arg(QFileInfo(m_assessment->recordingPath).fileName(),
                                  QFileInfo(m_compared->recordingPath).fileName())
                       : tr("%1: %2 samples over %3 s after preparation.")
                             .arg(QFileInfo(m_assessment->recordingPath).fileName())
                             .arg(m_assessment->whole.measures.samples)
                             .arg(QLocale().toString(
                                 m_assessment->whole.to - m_assessment->whole.from, 'f', 2)));
    }
    {
        const QSignalBlocker block(m_phase);
        const int previous = m_phase->currentIndex();
        m_phase->clear();
        if (ok) {
            m_phase->addItem(m_assessment->whole.name);
            for (const AssessmentPhase &phase : m_assessment->phases)
                m_phase->addItem(tr("%1 (%2 s to %3 s)")
                                     .arg(phase.name, QLocale().toString(phase.from, 'f', 2),
                                          QLocale().toString(phase.to, 'f', 2)));
            m_phase->setCurrentIndex(std::clamp(previous, 0, m_phase->count() - 1));
        }
        m_phase->setEnabled(ok && m_phase->count() > 1);
    }
    QStringList notes;
    if (ok) {
        for (const QString &n : m_assessment->notes)
            notes.push_back(m_compared ? QStringLiteral("%1: %2").arg(
                                             QFileInfo(m_assessment->recordingPath).fileName(), n)
                                       : n);
        if (m_compared)
            for (const QString &n : m_compared->notes)
                notes.push_back(QStringLiteral("%1: %2").arg(
                    QFileInfo(m_compared->recordingPath).fileName(), n));
    }
    m_notes->setText(notes.join(QLatin1Char('\n')));
    m_notes->setVisible(!notes.isEmpty());
    showPhase();
}

void AssessDialog::setPhase(int index)
{
    m_phase->setCurrentIndex(index);
}

void AssessDialog::showPhase()
{
    m_table->clear();
    m_table->setRowCount(0);
    if (!m_assessment) {
        m_table->setColumnCount(0);
        m_plot->setTraces({});
        return;
    }
    const int index = std::max(0, m_phase->currentIndex());
    const AssessmentPhase *first =
        index == 0 ? &m_assessment->whole : &m_assessment->phases[std::size_t(index - 1)];
    const AssessmentPhase *second = nullptr;
    if (m_compared) {
        if (index == 0)
            second = &m_compared->whole;
        else
            for (const AssessmentPhase &c : m_compared->phases)
                if (c.fromEvent == first->fromEvent && c.toEvent == first->toEvent)
                    second = &c;
    }
    const QString firstName = QFileInfo(m_assessment->recordingPath).fileName();
    const QString secondName =
        m_compared ? QFileInfo(m_compared->recordingPath).fileName() : QString();
    QStringList headers{tr("Measure"), firstName};
    if (second)
        headers << secondName << tr("Change");
    m_table->setColumnCount(int(headers.size()));
    m_table->setHorizontalHeaderLabels(headers);
    const auto rows = measureRows(first->measures);
    const auto other = second ? measureRows(second->measures) : std::vector<MeasureRow>{};
    m_table->setRowCount(int(rows.size()));
    const auto item = [](const QString &text, bool number) {
        auto *i = new QTableWidgetItem(text);
        if (number)
            i->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        return i;
    };
    for (int r = 0; r < int(rows.size()); ++r) {
        const MeasureRow &row = rows[std::size_t(r)];
        m_table->setItem(r, 0, item(QStringLiteral("%1 [%2]").arg(row.name, row.unit), false));
        m_table->setItem(r, 1, item(measureText(row), true));
        if (second) {
            m_table->setItem(r, 2, item(measureText(other[std::size_t(r)]), true));
            m_table->setItem(r, 3, item(changeText(row.value, other[std::size_t(r)].value), true));
        }
    }
    m_table->resizeColumnsToContents();
    // Wide enough for every column (a comparison has four): the drawings take what is left.
    int width = 2 * m_table->frameWidth() + 4;
    for (int c = 0; c < m_table->columnCount(); ++c)
        width += m_table->columnWidth(c);
    if (m_table->verticalScrollBar()->isVisible())
        width += m_table->verticalScrollBar()->width();
    m_table->setMinimumWidth(std::max(420, width));
    std::vector<SwayTrace> traces{{first, traceColour(0), firstName}};
    if (second)
        traces.push_back({second, traceColour(1), secondName});
    m_plot->setTraces(std::move(traces));
}

void AssessDialog::askReportPath()
{
    if (!m_assessment)
        return;
    const QFileInfo info(m_assessment->recordingPath);
    QString path = QFileDialog::getSaveFileName(
        this, tr("Save assessment report"),
        info.absoluteDir().filePath(info.completeBaseName() + QStringLiteral("-assessment.pdf")),
        tr("PDF documents (*.pdf)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".pdf");
    saveReport(path);
}

void AssessDialog::saveReport(const QString &path)
{
    if (!m_assessment) {
        emit reportSaved(false, tr("There is no assessment to save."));
        return;
    }
    m_saveButton->setEnabled(false);
    // Copies: the dialog may show a newer result while the report is drawn.
    m_workers->run(
        [a = *m_assessment, b = m_compared, path] {
            QString error;
            if (!renderAssessmentReport(a, b ? &*b : nullptr, path, &error))
                return error.isEmpty() ? tr("%1: the report could not be written").arg(path)
                                       : error;
            return QString();
        },
        [this, path](const QString &error) {
            m_saveButton->setEnabled(m_assessment.has_value());
            if (error.isEmpty()) {
                m_status->setText(tr("Saved the report to %1.").arg(path));
                emit reportSaved(true, path);
            } else {
                m_status->setText(error);
                emit reportSaved(false, error);
            }
        });
}

} // namespace bs::widgets
