// Start and end conditions: velocity and acceleration of every cylinder at both ends (eq. (10)).
#pragma once

#include "planner/types.h"

#include <QDialog>

class QTableWidget;

namespace bs::widgets {

class BoundaryDialog : public QDialog
{
    Q_OBJECT

public:
    explicit BoundaryDialog(const planner::Boundary &boundary, QWidget *parent = nullptr);
    planner::Boundary boundary() const;

private:
    QTableWidget *m_table = nullptr;
};

} // namespace bs::widgets
