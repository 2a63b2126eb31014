#include "boundary_dialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace bs::widgets {

BoundaryDialog::BoundaryDialog(const planner::Boundary &boundary, QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Start and end conditions"));
    auto *layout = new QVBoxLayout(this);
    auto *note = new QLabel(tr("Velocity and acceleration of each cylinder when the motion starts "
                               "and ends. Zero means the platform starts and ends at rest."));
    note->setWordWrap(true);
    layout->addWidget(note);
    m_table = new QTableWidget(4, planner::kCylinders);
    m_table->setVerticalHeaderLabels({tr("Start velocity [mm/s]"), tr("End velocity [mm/s]"),
                                      tr("Start acceleration [mm/s\u00b2]"),
                                      tr("End acceleration [mm/s\u00b2]")});
    QStringList columns;
    for (int j = 0; j < planner::kCylinders; ++j)
        columns << tr("L%1").arg(j + 1);
    m_table->setHorizontalHeaderLabels(columns);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    const planner::CylinderValues *rows[4] = {&boundary.startVelocity, &boundary.endVelocity,
                                              &boundary.startAcceleration,
                                              &boundary.endAcceleration};
    for (int r = 0; r < 4; ++r) {
        for (int j = 0; j < planner::kCylinders; ++j) {
            auto *item = new QTableWidgetItem;
            item->setData(Qt::EditRole, (*rows[r])[j]);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(r, j, item);
        }
    }
    layout->addWidget(m_table);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel |
                                         QDialogButtonBox::Reset);
    buttons->button(QDialogButtonBox::Reset)->setText(tr("&At rest"));
    connect(buttons->button(QDialogButtonBox::Reset), &QPushButton::clicked, this, [this] {
        for (int r = 0; r < 4; ++r)
            for (int j = 0; j < planner::kCylinders; ++j)
                m_table->item(r, j)->setData(Qt::EditRole, 0.0);
    });
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(720, 260);
}

planner::Boundary BoundaryDialog::boundary() const
{
    planner::Boundary b;
    planner::CylinderValues *rows[4] = {&b.startVelocity, &b.endVelocity, &b.startAcceleration,
                                        &b.endAcceleration};
    for (int r = 0; r < 4; ++r)
        for (int j = 0; j < planner::kCylinders; ++j)
            (*rows[r])[j] = m_table->item(r, j)->data(Qt::EditRole).toDouble();
    return b;
}

} // namespace bs::widgets
