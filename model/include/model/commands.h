// The undo commands of a Document. Each holds the values it needs to redo and undo itself (never
// a snapshot of the whole document) and changes the project only through Document::apply*().
// The Document's edit functions create them; the QUndoStack owns them once pushed.
#pragma once

#include "model/document.h"

#include <QUndoCommand>

#include <optional>
#include <utility>
#include <vector>

namespace bs {

//! Command ids for QUndoCommand::id(): equal ids may merge.
enum CommandId : int
{
    kEditCellId = 1,
    kTimePolicyId,
    kPlatformId,
};

//! One value of one via point. Successive edits of the same cell merge into one step.
class EditCellCommand : public QUndoCommand
{
public:
    EditCellCommand(Document *document, int row, int column, double before, double after);
    void redo() override;
    void undo() override;
    int id() const override { return kEditCellId; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    Document *m_document;
    int m_row, m_column;
    double m_before, m_after;
};

//! Rows inserted at one position: add, insert, duplicate, paste.
class InsertRowsCommand : public QUndoCommand
{
public:
    InsertRowsCommand(Document *document, int position, std::vector<Row> rows, const QString &text);
    void redo() override;
    void undo() override;

private:
    Document *m_document;
    int m_position;
    std::vector<Row> m_rows;
};

//! Any set of rows deleted, kept as contiguous blocks so that undo puts each back in its place.
class RemoveRowsCommand : public QUndoCommand
{
public:
    //! `blocks`: (first row, rows) in ascending order, not overlapping.
    RemoveRowsCommand(Document *document, std::vector<std::pair<int, std::vector<Row>>> blocks,
                      const QString &text);
    void redo() override;
    void undo() override;

private:
    Document *m_document;
    std::vector<std::pair<int, std::vector<Row>>> m_blocks;
};

//! A block of rows moved up or down by one.
class MoveRowsCommand : public QUndoCommand
{
public:
    MoveRowsCommand(Document *document, int first, int count, int delta, const QString &text);
    void redo() override;
    void undo() override;

private:
    Document *m_document;
    int m_first, m_count, m_delta;
};

//! All via points replaced (CSV import), possibly in the other space.
class ReplaceViaPointsCommand : public QUndoCommand
{
public:
    ReplaceViaPointsCommand(Document *document, ViaPointSpace space, std::vector<Row> rows,
                            const QString &text);
    void redo() override;
    void undo() override;

private:
    Document *m_document;
    ViaPointSpace m_beforeSpace, m_afterSpace;
    std::vector<Row> m_before, m_after;
};

//! The time policy; edits with the same EditKey (not None) in a row merge.
class SetTimePolicyCommand : public QUndoCommand
{
public:
    SetTimePolicyCommand(Document *document, planner::TimePolicy before, planner::TimePolicy after,
                         EditKey key, const QString &text);
    void redo() override;
    void undo() override;
    int id() const override { return kTimePolicyId; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    Document *m_document;
    planner::TimePolicy m_before, m_after;
    EditKey m_key;
};

class SetVirtualKnotsCommand : public QUndoCommand
{
public:
    SetVirtualKnotsCommand(Document *document, planner::VirtualKnots before,
                           planner::VirtualKnots after, const QString &text);
    void redo() override;
    void undo() override;

private:
    Document *m_document;
    planner::VirtualKnots m_before, m_after;
};

//! The platform (geometry, stroke, limits); edits with the same EditKey (not None) merge.
class SetPlatformCommand : public QUndoCommand
{
public:
    SetPlatformCommand(Document *document, PlatformSpec before, PlatformSpec after, EditKey key,
                       const QString &text);
    void redo() override;
    void undo() override;
    int id() const override { return kPlatformId; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    Document *m_document;
    PlatformSpec m_before, m_after;
    EditKey m_key;
};

class SetBoundaryCommand : public QUndoCommand
{
public:
    SetBoundaryCommand(Document *document, planner::Boundary before, planner::Boundary after,
                       const QString &text);
    void redo() override;
    void undo() override;

private:
    Document *m_document;
    planner::Boundary m_before, m_after;
};

//! The VR scene link as a whole: linked, changed (file, platform node, cues) or removed.
class SetSceneCommand : public QUndoCommand
{
public:
    SetSceneCommand(Document *document, std::optional<SceneLink> before,
                    std::optional<SceneLink> after, const QString &text);
    void redo() override;
    void undo() override;

private:
    Document *m_document;
    std::optional<SceneLink> m_before, m_after;
};

} // namespace bs
