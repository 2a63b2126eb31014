// The via-point table: one row per via point, the six values as columns, a reach column that
// says, in words and not only in colour, whether the via point is within every cylinder's stroke,
// and the timing columns (issue 9): the arrival (the plan's, muted, or a pin the user typed, with
// a pin icon), the hold (with a hold icon) and the bounds on the interval to the next via point.
#pragma once

#include "model/cell_value.h"
#include "model/document.h"

#include <QAbstractTableModel>

#include <vector>

namespace bs {

//! Whether a via point is within the stroke, from inverse kinematics on the project's platform.
struct Reach
{
    bool reachable = true;
    planner::CylinderValues lengths{}; //!< cylinder lengths [mm]
    //! Per cylinder: how far outside the stroke [mm]; > 0 too long, < 0 too short, 0 inside.
    planner::CylinderValues excess{};
    int worst = -1; //!< worstCylinder(excess): the cylinder the table and the messages name
};

class ViaPointModel : public QAbstractTableModel
{
    Q_OBJECT

public:
    static constexpr int kReachColumn = planner::kCylinders; //!< after the six value columns
    static constexpr int kArrivalColumn = kReachColumn + 1;
    static constexpr int kHoldColumn = kReachColumn + 2;
    static constexpr int kMinIntervalColumn = kReachColumn + 3;
    static constexpr int kMaxIntervalColumn = kReachColumn + 4;
    static constexpr int kColumnCount = kReachColumn + 5;
    //! Extra roles: the six lengths (QList<double>, mm), whether the row is reachable (bool),
    //! pinned (bool) and held (bool).
    enum Role
    {
        LengthsRole = Qt::UserRole + 1,
        ReachableRole,
        PinnedRole,
        HeldRole,
    };

    //! The timing field of a column, nullopt for the value and reach columns.
    static std::optional<TimingField> timingField(int column);
    //! When each via point is reached in the plan on display [s], one per row; empty while there
    //! is no current plan (the arrival column then shows the pins only).
    void setPlannedArrivals(std::vector<double> arrivals);
    const std::vector<double> &plannedArrivals() const { return m_arrivals; }

    explicit ViaPointModel(Document *document, QObject *parent = nullptr);

    Document *document() const { return m_document; }
    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;

    const Reach &reach(int row) const { return m_reach[row]; }
    int unreachableCount() const;
    //! "Via point 3: cylinder 2 is 12.4 mm too long (812.4 mm, stroke 500-800 mm)." (one or more)
    QString reachMessage(int row) const;
    //! The worst cylinder of an unreachable row and its signed excess, as the Reach column and
    //! the line under the table show it: "L3 +40.0 mm" (or "L3 no length"); "" when reachable.
    QString worstExcess(int row) const;
    //! The column header without unit: x, y, z, roll, pitch, yaw or L1..L6.
    static QString columnName(ViaPointSpace space, int column);
    //! Rows as tab-separated text (a header line first), for the clipboard.
    QString rowsAsText(const QList<int> &rows) const;

signals:
    //! After the reach of any row changed (the window's summary counts unreachable rows).
    void reachChanged();

private:
    Reach computeReach(const Row &row) const;
    void recomputeAll();

    QVariant timingData(int row, TimingField field, int role) const;

    Document *m_document;
    std::vector<Reach> m_reach;
    std::vector<double> m_arrivals; //!< setPlannedArrivals()
};

} // namespace bs
