#include "scene_dialog.h"

#include "model/cell_value.h"
#include "model/document.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>

namespace bs::widgets {

namespace {

enum CueColumn
{
    kCueName,
    kCueViaPoint,
    kCueTime, //!< a time instead of the via point (issue 9)
    kCueNode,
    kCueColumns
};

QString samePath(const QString &path)
{
    return QDir::cleanPath(QFileInfo(path).absoluteFilePath());
}

} // namespace

SceneDialog::SceneDialog(Document *document, QWidget *parent)
    : QDialog(parent)
    , m_document(document)
    , m_original(document->project().scene)
{
    setWindowTitle(tr("VR scene"));
    auto *layout = new QVBoxLayout(this);
    auto *note = new QLabel(tr("The VR scene the trainee sees while the platform moves. Choose the "
                               "node that stands for the platform and tie cues (scene events) to "
                               "via points."));
    note->setWordWrap(true);
    layout->addWidget(note);

    auto *form = new QFormLayout;
    auto *fileRow = new QHBoxLayout;
    m_pathEdit = new QLineEdit;
    m_pathEdit->setPlaceholderText(tr("No VR scene linked"));
    m_pathEdit->setClearButtonEnabled(true);
    fileRow->addWidget(m_pathEdit, 1);
    auto *browseButton = new QPushButton(tr("&Browse\u2026"));
    fileRow->addWidget(browseButton);
    // A row with a layout gets no buddy from QFormLayout: without one the label would show its
    // '&' instead of underlining the mnemonic.
    auto *fileLabel = new QLabel(tr("Scene &file:"));
    fileLabel->setBuddy(m_pathEdit);
    form->addRow(fileLabel, fileRow);
    m_hashStatus = new QLabel;
    m_hashStatus->setWordWrap(true);
    m_hashStatus->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(tr("SHA-256:"), m_hashStatus);
    m_platformNode = new QComboBox;
    m_platformNode->setToolTip(tr("The scene node that moves with the platform"));
    form->addRow(tr("&Platform node:"), m_platformNode);
    layout->addLayout(form);

    m_error = new QLabel;
    m_error->setWordWrap(true);
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_error->setVisible(false);
    layout->addWidget(m_error);

    layout->addWidget(new QLabel(tr("Cues:")));
    m_cues = new QTableWidget(0, kCueColumns);
    m_cues->setHorizontalHeaderLabels({tr("Name"), tr("Via point"), tr("Time [s]"), tr("Node")});
    m_cues->horizontalHeader()->setSectionResizeMode(kCueName, QHeaderView::Stretch);
    m_cues->horizontalHeader()->setSectionResizeMode(kCueNode, QHeaderView::Stretch);
    m_cues->setSelectionBehavior(QAbstractItemView::SelectRows);
    layout->addWidget(m_cues, 1);
    auto *cueButtons = new QHBoxLayout;
    auto *addCueButton = new QPushButton(tr("&Add cue"));
    m_removeCueButton = new QPushButton(tr("Re&move cue"));
    m_removeCueButton->setEnabled(false);
    cueButtons->addWidget(addCueButton);
    cueButtons->addWidget(m_removeCueButton);
    cueButtons->addStretch(1);
    layout->addLayout(cueButtons);

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    auto *unlinkButton =
        m_buttons->addButton(tr("&Remove scene link"), QDialogButtonBox::ResetRole);
    unlinkButton->setToolTip(tr("Unlink the scene from the project (when you press OK)"));
    layout->addWidget(m_buttons);

    connect(browseButton, &QPushButton::clicked, this, &SceneDialog::browse);
    connect(m_pathEdit, &QLineEdit::editingFinished, this, [this] {
        const QString text = m_pathEdit->text().trimmed();
        if (text.isEmpty()) {
            if (!m_path.isEmpty())
                removeSceneLink();
        } else if (m_path.isEmpty() || samePath(text) != m_path) {
            setScenePath(text);
        }
    });
    connect(addCueButton, &QPushButton::clicked, this, [this] {
        SceneCue entry;
        entry.name = tr("cue %1").arg(m_cues->rowCount() + 1);
        m_cues->setCurrentCell(addCue(entry), kCueName);
    });
    connect(m_removeCueButton, &QPushButton::clicked, this, [this] {
        const QModelIndexList rows = m_cues->selectionModel()->selectedRows();
        QList<int> sorted;
        for (const QModelIndex &index : rows)
            sorted.append(index.row());
        if (sorted.isEmpty() && m_cues->currentRow() >= 0)
            sorted.append(m_cues->currentRow());
        std::sort(sorted.begin(), sorted.end(), std::greater<int>());
        for (int row : sorted)
            removeCue(row);
    });
    connect(m_cues, &QTableWidget::itemSelectionChanged, this, [this] {
        m_removeCueButton->setEnabled(m_cues->currentRow() >= 0 ||
                                      !m_cues->selectedItems().isEmpty());
    });
    connect(unlinkButton, &QPushButton::clicked, this, &SceneDialog::removeSceneLink);
    connect(m_platformNode, &QComboBox::currentIndexChanged, this, &SceneDialog::updateOkButton);
    connect(m_cues, &QTableWidget::itemChanged, this, &SceneDialog::updateOkButton);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &SceneDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    if (m_original) {
        m_originalPath = resolveScenePath(*m_original, m_document->filePath());
        setScenePath(m_originalPath);
        if (!setPlatformNode(m_original->platformNode)) {
            // Keep the recorded node visible (marked) so that the user sees what is wrong.
            fillNodeCombo(m_platformNode, m_original->platformNode, false);
        }
        for (const SceneCue &c : m_original->cues)
            addCue(c);
    }
    updateHashStatus();
    updateOkButton();
    resize(640, 460);
}

bool SceneDialog::setScenePath(const QString &path)
{
    m_path = path.trimmed().isEmpty() ? QString() : samePath(path.trimmed());
    {
        const QSignalBlocker block(m_pathEdit);
        m_pathEdit->setText(QDir::toNativeSeparators(m_path));
    }
    m_info.reset();
    bool ok = true;
    if (!m_path.isEmpty()) {
        // Assimp reads the file on the GUI thread: the demo scenes (and any scene a motion is
        // authored against) are small, so this takes milliseconds; the wait cursor covers a
        // slower disk. A large scene would need a worker thread like PlanningRunner.
        QGuiApplication::setOverrideCursor(Qt::WaitCursor);
        QString error;
        m_info = loadSceneInfo(m_path, &error);
        QGuiApplication::restoreOverrideCursor();
        ok = m_info.has_value();
        showError(ok ? QString() : error);
    } else {
        showError(QString());
    }
    rebuildNodeCombos();
    updateHashStatus();
    updateOkButton();
    return ok;
}

QString SceneDialog::scenePath() const
{
    return m_path;
}

QStringList SceneDialog::nodeNames() const
{
    return m_info ? m_info->nodeNames : QStringList();
}

bool SceneDialog::setPlatformNode(const QString &node)
{
    if (!m_info || !m_info->nodeNames.contains(node))
        return false;
    fillNodeCombo(m_platformNode, node, false);
    return true;
}

QString SceneDialog::platformNode() const
{
    return m_platformNode->currentData().toString();
}

int SceneDialog::addCue(const SceneCue &entry)
{
    const int row = m_cues->rowCount();
    m_cues->insertRow(row);
    m_cues->setItem(row, kCueName, new QTableWidgetItem(entry.name));
    auto *viaPoint = new QSpinBox;
    const int viaPoints = static_cast<int>(m_document->project().viaPoints.size());
    viaPoint->setRange(1, std::max(1, viaPoints));
    viaPoint->setValue(entry.viaPoint);
    viaPoint->setToolTip(tr("The via point the cue fires at (1 to %1)").arg(viaPoints));
    m_cues->setCellWidget(row, kCueViaPoint, viaPoint);
    // A cue fires on arrival at its via point, or at a time: the lowest value means "on arrival".
    auto *time = new QDoubleSpinBox;
    time->setRange(-1.0, kMaxTimingS);
    time->setDecimals(2);
    time->setSingleStep(0.5);
    time->setSpecialValueText(tr("on arrival"));
    time->setValue(entry.time ? *entry.time : -1.0);
    time->setToolTip(tr("A time after the start the cue fires at (0 to %1 s), instead of on "
                        "arrival at its via point")
                         .arg(kMaxTimingS));
    viaPoint->setEnabled(!entry.time);
    connect(time, &QDoubleSpinBox::valueChanged, viaPoint,
            [viaPoint](double t) { viaPoint->setEnabled(t < 0.0); });
    m_cues->setCellWidget(row, kCueTime, time);
    auto *node = new QComboBox;
    fillNodeCombo(node, entry.node, true);
    connect(node, &QComboBox::currentIndexChanged, this, &SceneDialog::updateOkButton);
    m_cues->setCellWidget(row, kCueNode, node);
    updateOkButton();
    return row;
}

void SceneDialog::removeCue(int row)
{
    if (row >= 0 && row < m_cues->rowCount())
        m_cues->removeRow(row);
    updateOkButton();
}

int SceneDialog::cueCount() const
{
    return m_cues->rowCount();
}

SceneCue SceneDialog::cue(int row) const
{
    SceneCue c;
    if (row < 0 || row >= m_cues->rowCount())
        return c;
    if (const QTableWidgetItem *item = m_cues->item(row, kCueName))
        c.name = item->text().trimmed();
    if (const auto *spin = qobject_cast<const QSpinBox *>(m_cues->cellWidget(row, kCueViaPoint)))
        c.viaPoint = spin->value();
    if (const auto *time = qobject_cast<const QDoubleSpinBox *>(m_cues->cellWidget(row, kCueTime));
        time && time->value() >= 0.0) {
        c.time = time->value();
        c.viaPoint = 0;
    }
    if (const QComboBox *combo = cueNodeCombo(row))
        c.node = combo->currentData().toString();
    return c;
}

void SceneDialog::removeSceneLink()
{
    setScenePath(QString());
    m_cues->setRowCount(0);
    m_removeCueButton->setEnabled(false);
    updateOkButton();
}

QString SceneDialog::errorText() const
{
    return m_error->text(); // showError("") clears it
}

QString SceneDialog::hashStatusText() const
{
    return m_hashStatus->text();
}

std::optional<SceneLink> SceneDialog::sceneLink(QString *error) const
{
    auto fail = [error](const QString &text) -> std::optional<SceneLink> {
        if (error)
            *error = text;
        return std::nullopt;
    };
    if (error)
        error->clear();
    if (m_path.isEmpty())
        return std::nullopt; // no link
    if (!m_info)
        return fail(m_error->text().isEmpty() ? tr("The scene file cannot be read.")
                                              : m_error->text());
    SceneLink link;
    link.file = storedPath(m_path);
    link.platformNode = platformNode();
    link.sha256 = m_info->sha256;
    if (link.platformNode.isEmpty())
        return fail(tr("Choose the node that stands for the platform."));
    if (!m_info->nodeNames.contains(link.platformNode))
        return fail(tr("The scene has no node named \u201c%1\u201d: choose the platform node.")
                        .arg(link.platformNode));
    for (int row = 0; row < m_cues->rowCount(); ++row) {
        SceneCue c = cue(row);
        if (c.name.isEmpty())
            return fail(tr("Cue %1 has no name.").arg(row + 1));
        if (!c.node.isEmpty() && !m_info->nodeNames.contains(c.node))
            return fail(tr("Cue %1 (\u201c%2\u201d): the scene has no node named \u201c%3\u201d.")
                            .arg(row + 1)
                            .arg(c.name, c.node));
        link.cues.push_back(c);
    }
    return link;
}

void SceneDialog::accept()
{
    QString error;
    const std::optional<SceneLink> link = sceneLink(&error);
    if (!error.isEmpty()) {
        showError(error);
        return;
    }
    m_document->setScene(link); // one undo step, nothing when unchanged
    QDialog::accept();
}

void SceneDialog::browse()
{
    QString start = m_path;
    if (start.isEmpty() && !m_document->filePath().isEmpty())
        start = QFileInfo(m_document->filePath()).absolutePath();
    QStringList common;
    for (const char *pattern : {"*.gltf", "*.glb", "*.fbx", "*.obj"})
        common.append(QString::fromLatin1(pattern));
    const QStringList all = sceneFilePatterns();
    const QString filter = tr("glTF, GLB, FBX and OBJ scenes (%1)").arg(common.join(u' ')) +
                           QStringLiteral(";;") +
                           tr("All scenes Assimp reads (%1)").arg(all.join(u' ')) +
                           QStringLiteral(";;") + tr("All files (*)");
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Choose the VR scene"), start, filter);
    if (!path.isEmpty())
        setScenePath(path);
}

void SceneDialog::rebuildNodeCombos()
{
    // Without a file there is nothing to mark as missing; with an unreadable one the link's
    // nodes stay visible (marked) until another file is chosen.
    fillNodeCombo(m_platformNode, m_path.isEmpty() ? QString() : platformNode(), false);
    for (int row = 0; row < m_cues->rowCount(); ++row) {
        if (QComboBox *combo = cueNodeCombo(row))
            fillNodeCombo(combo, combo->currentData().toString(), true);
    }
}

void SceneDialog::fillNodeCombo(QComboBox *combo, const QString &current, bool withNone) const
{
    const QSignalBlocker block(combo);
    combo->clear();
    if (withNone)
        combo->addItem(tr("(none)"), QString());
    const QStringList nodes = nodeNames();
    for (const QString &node : nodes)
        combo->addItem(node, node);
    if (!current.isEmpty() && !nodes.contains(current)) {
        // A node the link names but the scene lacks: shown, marked, and refused by OK.
        combo->addItem(tr("%1 (not in the scene)").arg(current), current);
    }
    int index = combo->findData(current);
    if (index < 0)
        index = 0;
    combo->setCurrentIndex(combo->count() > 0 ? index : -1);
    combo->setEnabled(combo->count() > (withNone ? 1 : 0));
}

QComboBox *SceneDialog::cueNodeCombo(int row) const
{
    return qobject_cast<QComboBox *>(m_cues->cellWidget(row, kCueNode));
}

void SceneDialog::updateOkButton()
{
    // OK only when it would store something valid; else it is disabled and says why (in place
    // and in its tooltip).
    QString error;
    sceneLink(&error);
    QPushButton *ok = m_buttons->button(QDialogButtonBox::Ok);
    ok->setEnabled(error.isEmpty());
    ok->setToolTip(error);
    showError(error);
}

void SceneDialog::showError(const QString &text)
{
    m_error->setText(text);
    m_error->setVisible(!text.isEmpty());
}

void SceneDialog::updateHashStatus()
{
    QString text;
    if (m_path.isEmpty()) {
        text = m_original ? tr("No scene: OK removes the link to %1.").arg(m_original->file)
                          : tr("No VR scene linked.");
    } else if (!m_info) {
        text = tr("Unknown: the file cannot be read.");
    } else if (m_original && m_path == samePath(m_originalPath)) {
        if (m_original->sha256.isEmpty())
            text = tr("Not recorded: OK records %1.").arg(m_info->sha256);
        else if (m_original->sha256 == m_info->sha256)
            text = tr("Matches the linked file (%1).").arg(m_info->sha256);
        else
            text = tr("Changed since linked (now %1, linked %2): OK records the new one.")
                       .arg(m_info->sha256, m_original->sha256);
    } else {
        text = tr("New link: OK records %1.").arg(m_info->sha256);
    }
    m_hashStatus->setText(text);
}

QString SceneDialog::storedPath(const QString &absolutePath) const
{
    if (m_document->filePath().isEmpty())
        return QDir::fromNativeSeparators(absolutePath);
    const QDir folder = QFileInfo(m_document->filePath()).absoluteDir();
    const QString relative = folder.relativeFilePath(absolutePath);
    // relativeFilePath() gives an absolute path back when there is none (another drive).
    return QDir::fromNativeSeparators(relative);
}

} // namespace bs::widgets
