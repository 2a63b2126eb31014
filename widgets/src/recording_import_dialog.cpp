// File > Import recording (widgets/recording_import_dialog.h).
#include "widgets/recording_import_dialog.h"

#include "gui_handover.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace bs::widgets {

namespace {

struct Outcome
{
    std::optional<RecordingImport> result;
    QString error;
};

} // namespace

RecordingImportDialog::RecordingImportDialog(QWidget *parent)
    : QDialog(parent)
    , m_workers(std::make_unique<detail::Workers>())
{
    setWindowTitle(tr("Import recording"));
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(
        tr("The trainee's centre of gravity (eq. (24)-(25)) and trunk tilt become via points, "
           "one every interval, pinned at the recording's times."));
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto *form = new QFormLayout;
    m_file = new QLineEdit;
    m_file->setPlaceholderText(tr("A recording (.tsv or .csv)"));
    auto *browseButton = new QPushButton(tr("Browse…"));
    browseButton->setAutoDefault(false); // Enter imports, never opens a file chooser
    auto *fileRow = new QHBoxLayout;
    fileRow->addWidget(m_file, 1);
    fileRow->addWidget(browseButton);
    form->addRow(tr("&Recording:"), fileRow);
    qobject_cast<QLabel *>(form->labelForField(fileRow))->setBuddy(m_file);
    m_preset = new QComboBox;
    m_preset->addItems(presetNames());
    form->addRow(tr("&Platform:"), m_preset);
    m_interval = new QDoubleSpinBox;
    m_interval->setRange(kImportMinIntervalS, kImportMaxIntervalS);
    m_interval->setDecimals(2);
    m_interval->setSingleStep(0.5);
    m_interval->setSuffix(tr(" s"));
    m_interval->setValue(1.0);
    form->addRow(tr("Via point i&nterval:"), m_interval);
    m_table = new QComboBox;
    m_table->addItem(tr("The paper's (thigh 0.39, calf 0.42)"));
    m_table->addItem(tr("De Leva 1996 (thigh 0.4095, calf 0.4459)"));
    form->addRow(tr("Segment &fractions:"), m_table);
    m_gain = new QDoubleSpinBox;
    m_tiltGain = new QDoubleSpinBox;
    for (QDoubleSpinBox *box : {m_gain, m_tiltGain}) {
        box->setRange(0.0, kImportMaxGain);
        box->setDecimals(2);
        box->setSingleStep(0.1);
        box->setValue(1.0);
    }
    form->addRow(tr("&Translation gain:"), m_gain);
    form->addRow(tr("Ti&lt gain:"), m_tiltGain);
    layout->addLayout(form);
    // Read-only text that scrolls: an import with many clamped via points lists them all.
    m_summary = new QPlainTextEdit(tr("Choose a recording."));
    m_summary->setReadOnly(true);
    m_summary->setMinimumHeight(100);
    layout->addWidget(m_summary, 1);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    m_buttons->button(QDialogButtonBox::Ok)->setText(tr("&Import"));
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(false);
    layout->addWidget(m_buttons);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(browseButton, &QPushButton::clicked, this, &RecordingImportDialog::browse);
    connect(m_file, &QLineEdit::editingFinished, this, &RecordingImportDialog::reimport);
    connect(m_preset, &QComboBox::currentIndexChanged, this, &RecordingImportDialog::reimport);
    connect(m_table, &QComboBox::currentIndexChanged, this, &RecordingImportDialog::reimport);
    for (QDoubleSpinBox *box : {m_interval, m_gain, m_tiltGain}) {
        box->setKeyboardTracking(false);
        connect(box, &QDoubleSpinBox::valueChanged, this, &RecordingImportDialog::reimport);
    }
    resize(620, 460);
}

RecordingImportDialog::~RecordingImportDialog()
{
    // ~QDialog hides the dialog, and the line edit losing the focus then emits editingFinished:
    // it must not reach reimport() on an object that is no longer a RecordingImportDialog.
    m_file->disconnect(this);
}

bool RecordingImportDialog::isBusy() const
{
    return m_workers->count() > 0;
}

void RecordingImportDialog::browse()
{
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import recording"), QFileInfo(m_file->text()).absolutePath(),
        tr("Recordings (*.tsv *.csv *.txt);;All files (*)"));
    if (!path.isEmpty())
        setRecordingPath(path);
}

void RecordingImportDialog::setRecordingPath(const QString &path)
{
    m_file->setText(path);
    reimport();
}

void RecordingImportDialog::setPreset(const QString &preset)
{
    const int index = m_preset->findText(preset);
    if (index >= 0)
        m_preset->setCurrentIndex(index);
}

void RecordingImportDialog::setSettings(const RecordingImportSettings &s)
{
    {
        const QSignalBlocker a(m_interval), b(m_table), c(m_gain), d(m_tiltGain);
        m_interval->setValue(s.intervalS);
        m_table->setCurrentIndex(s.fractions == planner::kDeLevaFractions ? 1 : 0);
        m_gain->setValue(s.translationGain);
        m_tiltGain->setValue(s.tiltGain);
    }
    reimport();
}

RecordingImportSettings RecordingImportDialog::settings() const
{
    RecordingImportSettings s;
    s.intervalS = m_interval->value();
    s.fractions =
        m_table->currentIndex() == 1 ? planner::kDeLevaFractions : planner::kPaperFractions;
    s.translationGain = m_gain->value();
    s.tiltGain = m_tiltGain->value();
    return s;
}

QString RecordingImportDialog::summaryText() const
{
    return m_summary->toPlainText();
}

void RecordingImportDialog::reimport()
{
    const QString path = m_file->text().trimmed();
    // editingFinished also comes when the field merely loses the focus (the dialog closing on
    // Import): the same request again would throw away the import being accepted.
    const Request request{path, settings(), m_preset->currentText()};
    if (m_requested && *m_requested == request && (m_result || isBusy()))
        return; // a failed one may be tried again (the file fixed meanwhile)
    m_requested = request;
    const int generation = ++m_generation;
    m_result.reset();
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(false);
    if (path.isEmpty()) {
        m_summary->setPlainText(tr("Choose a recording."));
        emit imported();
        return;
    }
    m_summary->setPlainText(tr("Reading %1…").arg(QFileInfo(path).fileName()));
    const RecordingImportSettings s = settings();
    const QString preset = m_preset->currentText();
    m_workers->run(
        [path, s, preset] {
            Outcome o;
            const auto recording = loadRecording(path, &o.error);
            if (!recording)
                return o;
            const auto platform = loadPreset(preset, &o.error);
            if (!platform)
                return o;
            o.result = importRecording(*recording, *platform, s, &o.error);
            return o;
        },
        [this, generation](Outcome outcome) {
            if (generation != m_generation)
                return;
            m_result = std::move(outcome.result);
            if (!m_result) {
                m_summary->setPlainText(outcome.error);
            } else {
                const Project &p = m_result->project;
                const double duration = p.timing.empty() || std::isnan(p.timing.back().arrival)
                                            ? p.policy.totalTime
                                            : p.timing.back().arrival;
                QString text = tr("%n via points over %1 s.", nullptr, int(p.viaPoints.size()))
                                   .arg(QLocale().toString(duration, 'f', 1));
                if (m_result->clamped.empty())
                    text += QLatin1Char(' ') + tr("Every pose is within the platform's reach.");
                else
                    text += QLatin1Char(' ') +
                            tr("%n via points are pulled in to stay within the stroke.", nullptr,
                               int(m_result->clamped.size()));
                for (const QString &note : m_result->notes)
                    text += QStringLiteral("\n• ") + note;
                m_summary->setPlainText(text);
            }
            m_buttons->button(QDialogButtonBox::Ok)->setEnabled(m_result.has_value());
            emit imported();
        });
}

} // namespace bs::widgets
