#include "widgets/via_point_editor.h"

#include "model/document.h"
#include "model/via_point_model.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>

namespace bs::widgets {

namespace {

//! Edits a value in a spin box with the column's unit and the file format's bounds.
class ValueDelegate : public QStyledItemDelegate
{
public:
    ValueDelegate(Document *document, QObject *parent)
        : QStyledItemDelegate(parent)
        , m_document(document)
    {}

    QWidget *createEditor(QWidget *parent, const QStyleOptionViewItem &,
                          const QModelIndex &index) const override
    {
        auto *box = new QDoubleSpinBox(parent);
        box->setFrame(false);
        box->setDecimals(3);
        box->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        const ViaPointSpace space = m_document->project().space;
        if (space == ViaPointSpace::Joint) {
            box->setRange(0.001, 1e6);
            box->setSingleStep(1.0);
        } else if (index.column() >= 3) {
            box->setRange(-180.0, 180.0);
            box->setSingleStep(0.5);
        } else {
            box->setRange(-1e5, 1e5);
            box->setSingleStep(1.0);
        }
        box->setSuffix(QLatin1Char(' ') + ViaPointModel::unit(space, index.column()));
        return box;
    }

    void setEditorData(QWidget *editor, const QModelIndex &index) const override
    {
        static_cast<QDoubleSpinBox *>(editor)->setValue(index.data(Qt::EditRole).toDouble());
    }

    void setModelData(QWidget *editor, QAbstractItemModel *model,
                      const QModelIndex &index) const override
    {
        auto *box = static_cast<QDoubleSpinBox *>(editor);
        box->interpretText();
        model->setData(index, box->value(), Qt::EditRole);
    }

private:
    Document *m_document;
};

} // namespace

ViaPointEditor::ViaPointEditor(Document *document, ViaPointModel *model, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
    , m_model(model)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);

    auto *bar = new QToolBar(this);
    bar->setIconSize(QSize(16, 16));
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    layout->addWidget(bar);

    m_view = new QTableView(this);
    m_view->setModel(model);
    m_view->setItemDelegate(new ValueDelegate(document, m_view));
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::AnyKeyPressed);
    m_view->setAlternatingRowColors(true);
    m_view->verticalHeader()->setDefaultSectionSize(m_view->fontMetrics().height() + 6);
    m_view->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    // All seven columns share the width: no horizontal scrolling for the reach column.
    m_view->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_view->horizontalHeader()->setMinimumSectionSize(
        m_view->fontMetrics().horizontalAdvance(QStringLiteral("-000.00")) + 8);
    layout->addWidget(m_view, 1);

    auto make = [&](const QString &text, const QString &tip, const QKeySequence &key) {
        auto *action = new QAction(text, this);
        action->setToolTip(tip);
        if (!key.isEmpty()) {
            action->setShortcut(key);
            action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        }
        addAction(action);
        return action;
    };
    m_add = make(tr("Add"), tr("Add a via point at the end (a copy of the last one)"),
                 QKeySequence(Qt::CTRL | Qt::Key_Return));
    m_insert = make(tr("Insert"),
                    tr("Insert a via point above the current one, halfway to the one before"),
                    QKeySequence(Qt::Key_Insert));
    m_duplicate = make(tr("Duplicate"), tr("Duplicate the selected via points"),
                       QKeySequence(Qt::CTRL | Qt::Key_D));
    m_delete = make(tr("Delete"), tr("Delete the selected via points"),
                    QKeySequence(QKeySequence::Delete));
    m_moveUp =
        make(tr("Up"), tr("Move the selected via points up"), QKeySequence(Qt::ALT | Qt::Key_Up));
    m_moveDown = make(tr("Down"), tr("Move the selected via points down"),
                      QKeySequence(Qt::ALT | Qt::Key_Down));
    m_copy = make(tr("Copy"), tr("Copy the selected via points as tab-separated text"),
                  QKeySequence(QKeySequence::Copy));
    m_paste = make(tr("Paste"),
                   tr("Paste rows of six numbers (from a spreadsheet) after the current via point"),
                   QKeySequence(QKeySequence::Paste));
    for (QAction *a : {m_add, m_insert, m_duplicate, m_delete, m_moveUp, m_moveDown})
        bar->addAction(a);
    bar->addSeparator();
    bar->addAction(m_copy);
    bar->addAction(m_paste);

    connect(m_add, &QAction::triggered, this, [this] {
        const auto &rows = m_document->project().viaPoints;
        const Row row = rows.empty() ? Row{} : rows.back();
        m_document->insertRows(static_cast<int>(rows.size()), {row}, tr("Add a via point"));
        selectRow(static_cast<int>(m_document->project().viaPoints.size()) - 1);
    });
    connect(m_insert, &QAction::triggered, this, [this] {
        const auto &rows = m_document->project().viaPoints;
        const int current = std::max(0, m_view->currentIndex().row());
        Row row = rows.empty() ? Row{} : rows[std::min<std::size_t>(current, rows.size() - 1)];
        if (current > 0 && current < static_cast<int>(rows.size()))
            for (int c = 0; c < planner::kCylinders; ++c)
                row[c] = 0.5 * (rows[current - 1][c] + rows[current][c]);
        m_document->insertRows(current, {row}, tr("Insert a via point"));
        selectRow(current);
    });
    connect(m_duplicate, &QAction::triggered, this, [this] {
        const QList<int> rows = selectedRows();
        if (rows.isEmpty())
            return;
        m_document->duplicateRows(rows);
        selectRow(rows.constLast() + 1);
    });
    connect(m_delete, &QAction::triggered, this, [this] {
        const QList<int> rows = selectedRows();
        if (rows.isEmpty())
            return;
        if (!m_document->removeRows(rows))
            emit message(tr("A motion needs at least two via points; they were not deleted."));
        else
            selectRow(std::min(rows.constFirst(), m_model->rowCount() - 1));
    });
    connect(m_moveUp, &QAction::triggered, this, [this] { moveSelection(-1); });
    connect(m_moveDown, &QAction::triggered, this, [this] { moveSelection(+1); });
    connect(m_copy, &QAction::triggered, this, [this] {
        const QList<int> rows = selectedRows();
        if (!rows.isEmpty())
            QApplication::clipboard()->setText(m_model->rowsAsText(rows));
    });
    connect(m_paste, &QAction::triggered, this,
            [this] { paste(QApplication::clipboard()->text()); });

    connect(m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &ViaPointEditor::updateActions);
    connect(m_view->selectionModel(), &QItemSelectionModel::currentChanged, this,
            &ViaPointEditor::updateActions);
    connect(model, &QAbstractItemModel::rowsInserted, this, &ViaPointEditor::updateActions);
    connect(model, &QAbstractItemModel::rowsRemoved, this, &ViaPointEditor::updateActions);
    connect(model, &QAbstractItemModel::modelReset, this, &ViaPointEditor::updateActions);
    updateActions();
}

QList<int> ViaPointEditor::selectedRows() const
{
    QList<int> rows;
    const auto selected = m_view->selectionModel()->selectedRows();
    for (const QModelIndex &index : selected)
        rows << index.row();
    if (rows.isEmpty() && m_view->currentIndex().isValid())
        rows << m_view->currentIndex().row();
    std::sort(rows.begin(), rows.end());
    return rows;
}

void ViaPointEditor::selectRow(int row)
{
    if (row < 0 || row >= m_model->rowCount())
        return;
    m_view->selectRow(row);
    m_view->setCurrentIndex(m_model->index(row, std::max(0, m_view->currentIndex().column())));
    m_view->scrollTo(m_model->index(row, 0));
}

bool ViaPointEditor::paste(const QString &text)
{
    const QList<int> rows = selectedRows();
    const int position = rows.isEmpty() ? m_model->rowCount() : rows.constLast() + 1;
    QString error;
    if (!m_document->pasteRows(position, text, &error)) {
        emit message(tr("Nothing was pasted: %1").arg(error));
        return false;
    }
    selectRow(position);
    return true;
}

void ViaPointEditor::moveSelection(int delta)
{
    const QList<int> rows = selectedRows();
    if (rows.isEmpty())
        return;
    // Only a contiguous block moves; a scattered selection moves as the block it spans.
    const int first = rows.constFirst();
    const int count = rows.constLast() - first + 1;
    if (!m_document->moveRows(first, count, delta))
        return;
    QItemSelection selection(m_model->index(first + delta, 0),
                             m_model->index(first + delta + count - 1, m_model->columnCount() - 1));
    m_view->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
    m_view->selectionModel()->setCurrentIndex(m_model->index(first + delta, 0),
                                              QItemSelectionModel::NoUpdate);
}

void ViaPointEditor::updateActions()
{
    const QList<int> rows = selectedRows();
    const int count = m_model->rowCount();
    const bool any = !rows.isEmpty();
    m_duplicate->setEnabled(any);
    m_delete->setEnabled(any && count - rows.size() >= 2);
    m_moveUp->setEnabled(any && rows.constFirst() > 0);
    m_moveDown->setEnabled(any && rows.constLast() < count - 1);
    m_copy->setEnabled(any);
}

} // namespace bs::widgets
