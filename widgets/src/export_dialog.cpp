#include "export_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace bs::widgets {

namespace {
QString suffixOf(MotionFormat format)
{
    switch (format) {
    case MotionFormat::Motion:
        return QStringLiteral(".motion.json");
    case MotionFormat::Csv:
        return QStringLiteral(".csv");
    case MotionFormat::Gltf:
        return QStringLiteral(".glb");
    }
    return {};
}
} // namespace

ExportDialog::ExportDialog(const QString &suggestedBaseName, const QString &sceneText,
                           QWidget *parent)
    : QDialog(parent)
    , m_haveScene(!sceneText.isEmpty())
{
    setWindowTitle(tr("Export motion"));
    m_format = new QComboBox(this);
    m_format->addItem(tr("Motion file for the platform controller (.motion.json)"),
                      int(MotionFormat::Motion));
    m_format->addItem(tr("Table of cylinder lengths (.csv)"), int(MotionFormat::Csv));
    m_format->addItem(tr("VR scene with the platform animation (.glb)"), int(MotionFormat::Gltf));
    m_rate = new QSpinBox(this);
    m_rate->setRange(10, 1000);
    m_rate->setValue(100);
    m_rate->setSuffix(tr(" Hz"));
    m_rate->setToolTip(tr("Samples per second in the file: 10 to 1000."));
    m_path = new QLineEdit(this);
    m_path->setText(QDir::home().filePath(suggestedBaseName + suffixOf(MotionFormat::Motion)));
    auto *browse = new QPushButton(tr("Browse\u2026"), this);
    auto *pathRow = new QHBoxLayout;
    pathRow->addWidget(m_path, 1);
    pathRow->addWidget(browse);
    m_scene = new QLabel(this);
    m_scene->setWordWrap(true);
    m_scene->setText(m_haveScene ? sceneText
                                 : tr("No VR scene is linked to this project, so the glTF "
                                      "export is not available."));
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    m_buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);

    auto *form = new QFormLayout(this);
    form->addRow(tr("&Format:"), m_format);
    form->addRow(tr("Sample &rate:"), m_rate);
    // A row holding a layout gets no buddy; "Save &to" keeps clear of "&Format".
    auto *fileLabel = new QLabel(tr("Save &to:"), this);
    fileLabel->setBuddy(m_path);
    form->addRow(fileLabel, pathRow);
    form->addRow(tr("Scene:"), m_scene);
    form->addRow(m_buttons);

    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_path, &QLineEdit::textChanged, this, &ExportDialog::updateState);
    connect(m_format, &QComboBox::currentIndexChanged, this, [this] {
        // Keep the file name's suffix in step with the format.
        QString path = m_path->text();
        for (MotionFormat f : {MotionFormat::Motion, MotionFormat::Csv, MotionFormat::Gltf}) {
            if (path.endsWith(suffixOf(f))) {
                path.chop(suffixOf(f).size());
                break;
            }
        }
        m_path->setText(path + suffixOf(format()));
        updateState();
    });
    updateState();
}

MotionFormat ExportDialog::format() const
{
    return static_cast<MotionFormat>(m_format->currentData().toInt());
}

int ExportDialog::rateHz() const
{
    return m_rate->value();
}

QString ExportDialog::outputPath() const
{
    return m_path->text().trimmed();
}

void ExportDialog::browse()
{
    const QString filter = format() == MotionFormat::Gltf
                               ? tr("glTF binary (*.glb)")
                               : (format() == MotionFormat::Csv ? tr("CSV files (*.csv)")
                                                                : tr("Motion files (*.json)"));
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export motion"), outputPath(), filter);
    if (!path.isEmpty())
        m_path->setText(path);
}

void ExportDialog::updateState()
{
    const bool gltfWithoutScene = format() == MotionFormat::Gltf && !m_haveScene;
    const QFileInfo info(outputPath());
    const bool folderExists = !outputPath().isEmpty() && info.absoluteDir().exists();
    for (QAbstractButton *b : m_buttons->buttons())
        if (m_buttons->buttonRole(b) == QDialogButtonBox::AcceptRole)
            b->setEnabled(!gltfWithoutScene && folderExists);
}

} // namespace bs::widgets
