// The via-point table with its row actions: add, insert, duplicate, delete, move up and down,
// copy and paste (tab- or comma-separated rows, as a spreadsheet copies them), and clear the
// pins of the selected via points (also in the table's context menu).
#pragma once

#include <QWidget>

class QAction;
class QTableView;

namespace bs {
class Document;
class ViaPointModel;
} // namespace bs

namespace bs::widgets {

class ViaPointEditor : public QWidget
{
    Q_OBJECT

public:
    ViaPointEditor(Document *document, ViaPointModel *model, QWidget *parent = nullptr);

    QTableView *view() const { return m_view; }
    //! Selected rows in ascending order; the current row when nothing is selected.
    QList<int> selectedRows() const;
    //! Pastes text as new rows after the current row (at the end when there is none).
    bool paste(const QString &text);
    void selectRow(int row);
    //! The width that shows every column, the timing columns too, without scrolling [px].
    int preferredWidth() const;
    //! Selects rows first..last (an interval: the two via points around it), makes `first`
    //! current and scrolls the table to it.
    void selectRows(int first, int last);

    QAction *appendAction() const { return m_add; }
    QAction *insertAction() const { return m_insert; }
    QAction *duplicateAction() const { return m_duplicate; }
    QAction *deleteAction() const { return m_delete; }
    QAction *moveUpAction() const { return m_moveUp; }
    QAction *moveDownAction() const { return m_moveDown; }
    QAction *copyAction() const { return m_copy; }
    QAction *pasteAction() const { return m_paste; }
    QAction *clearPinAction() const { return m_clearPin; }

signals:
    //! The selected rows changed (ascending; the current row when nothing is selected).
    void selectedRowsChanged(const QList<int> &rows);
    //! A message for the user (a paste that could not be read, a deletion refused).
    void message(const QString &text);

private:
    //! The columns' minimum widths and the table's, from the headers (no scrollbar, none cut).
    void fitColumns();
    void updateActions();
    //! A timing column's width: its header or a time with its icon [px].
    int timingColumnWidth(int column) const;
    void moveSelection(int delta);

    Document *m_document;
    ViaPointModel *m_model;
    QTableView *m_view = nullptr;
    QAction *m_add = nullptr, *m_insert = nullptr, *m_duplicate = nullptr, *m_delete = nullptr,
            *m_moveUp = nullptr, *m_moveDown = nullptr, *m_copy = nullptr, *m_paste = nullptr,
            *m_clearPin = nullptr;
};

} // namespace bs::widgets
