// The open project as the window edits it: the Project, its undo history, its file and a
// generation counter that tells a planning result whether it still belongs to the document.
//
// Ownership and the rules of editing (as in Subsurface's command facade):
// - Views and panels never change the Project directly. They call the edit functions below, each of
//   which pushes exactly one QUndoCommand (commands.h) onto undoStack(), or nothing when the edit
//   would change nothing (a no-op edit never dirties the document).
// - The commands change the Project only through the apply*() primitives, which emit the fine-
//   grained signals the item model needs and bump generation(), so redo, undo and the first "do"
//   take the same path.
// - load(), reset() and newFromPreset() replace the whole document and clear the history.
#pragma once

#include "model/project.h"

#include <QList>
#include <QObject>
#include <QString>

#include <optional>
#include <vector>

class QUndoStack;

namespace bs {

//! Merge keys of the policy and platform commands: successive edits of one control with the
//! same key merge into one undo step (a spin box or slider being moved).
enum class EditKey
{
    None,        //!< never merges (a dialog's OK, a combo box choice)
    TotalTime,   //!< the T spin box
    Weights,     //!< the faster <-> smoother slider
    MinSpeed,    //!< the minimum speed spin box
    VirtualKnots //!< the virtual-knot check box
};

class Document : public QObject
{
    Q_OBJECT

public:
    explicit Document(QObject *parent = nullptr);
    ~Document() override;

    const Project &project() const { return m_project; }
    QUndoStack *undoStack() const { return m_undoStack; }
    //! The file this document was loaded from or last saved to; empty for a new document.
    QString filePath() const { return m_filePath; }
    //! The file name without folder, else the project's name, else "Untitled" (translated).
    QString displayName() const;
    bool isClean() const;
    //! Bumped by every change of the project (edit, undo, redo, load). Plans are tagged with it.
    quint64 generation() const { return m_generation; }

    //! A new document on a preset: two workspace via points (home and 20 mm up), fixed T = 4 s.
    static std::optional<Project> newProject(const QString &preset, QString *error);
    //! Replaces the whole document; clears the history and marks it clean.
    void reset(Project project, const QString &filePath = {});
    //! Loads a project file (reset() on success; on failure the document is left as it was).
    bool load(const QString &path, QString *error);
    //! Saves to `path` (atomically), makes it the document's file and marks the history clean.
    bool save(const QString &path, QString *error);

    //! Parses rows pasted from a spreadsheet or read from a CSV file: one via point per line, six
    //! numbers separated by tabs, semicolons, commas or spaces. A first line that is not numeric
    //! is a header; when it names the columns (x ... yaw or L1 ... L6), `headerSpace` gets the
    //! space it names. Blank lines are skipped. With tabs, semicolons or spaces as separators a
    //! decimal comma is accepted too. On failure returns nullopt and sets `error` to one line
    //! naming the line and column.
    static std::optional<std::vector<Row>>
    parseRows(const QString &text, QString *error,
              std::optional<ViaPointSpace> *headerSpace = nullptr);

    // Edits: each pushes one undo command, or nothing when it would change nothing.
    //! Sets one value (column 0-5) of one via point; returns false for a bad index or value.
    bool setCell(int row, int column, double value);
    //! Inserts rows before `position` (0..rowCount). `description` names the step in the history.
    void insertRows(int position, const std::vector<Row> &rows, const QString &description = {});
    //! Inserts a copy of each of `rows` after the last of them.
    void duplicateRows(const QList<int> &rows);
    //! Deletes the given rows (any order, duplicates ignored); at least two via points remain.
    bool removeRows(const QList<int> &rows);
    //! Moves the block of `count` rows starting at `first` up (delta -1) or down (delta +1).
    bool moveRows(int first, int count, int delta);
    //! Parses `text` (parseRows) and inserts the rows before `position` as one undo step.
    bool pasteRows(int position, const QString &text, QString *error);
    //! Replaces all via points with the rows of a CSV file as one undo step. A header naming
    //! the other space (L1..L6 in a workspace project) switches the project's space.
    bool importCsv(const QString &path, QString *error);
    void setTimePolicy(const planner::TimePolicy &policy, EditKey key = EditKey::None);
    void setVirtualKnots(planner::VirtualKnots knots);
    void setPlatform(const PlatformSpec &platform, EditKey key = EditKey::None);
    void setBoundary(const planner::Boundary &boundary);
    //! Links the VR scene (file, platform node, hash, cues), or unlinks it with nullopt.
    void setScene(const std::optional<SceneLink> &scene);

    // Primitives for the commands in commands.h; nothing else calls them.
    void applyCell(int row, int column, double value);
    void applyInsert(int position, const std::vector<Row> &rows);
    void applyRemove(int position, int count);
    //! Moves rows [first, first + count) by delta (-1 or +1) positions.
    void applyMove(int first, int count, int delta);
    void applyViaPoints(ViaPointSpace space, const std::vector<Row> &rows);
    void applyTimePolicy(const planner::TimePolicy &policy);
    void applyVirtualKnots(planner::VirtualKnots knots);
    void applyPlatform(const PlatformSpec &platform);
    void applyBoundary(const planner::Boundary &boundary);
    void applyScene(const std::optional<SceneLink> &scene);

signals:
    //! After every change of the project, with generation() already bumped.
    void changed();
    void cellChanged(int row, int column);
    void rowsAboutToBeInserted(int first, int last);
    void rowsInserted();
    void rowsAboutToBeRemoved(int first, int last);
    void rowsRemoved();
    //! `destination` as for QAbstractItemModel::beginMoveRows.
    void rowsAboutToBeMoved(int first, int last, int destination);
    void rowsMoved();
    void aboutToBeReset();
    //! The via points (and maybe their space) were replaced as a whole, or the document reset.
    void viaPointsReset();
    void platformChanged();
    void timePolicyChanged();
    void boundaryChanged();
    void sceneChanged();
    void filePathChanged(const QString &path);
    void cleanChanged(bool clean);

private:
    void touch();

    Project m_project;
    QUndoStack *m_undoStack = nullptr;
    QString m_filePath;
    quint64 m_generation = 0;
};

//! Equality of the parts a user edits (used to skip no-op edits).
bool sameTimePolicy(const planner::TimePolicy &a, const planner::TimePolicy &b);
bool sameBoundary(const planner::Boundary &a, const planner::Boundary &b);
bool samePlatform(const PlatformSpec &a, const PlatformSpec &b);

} // namespace bs
