// The platform dialog: hinge coordinates and home height, stroke, and the velocity, acceleration
// and minimum-speed limits (the same for all cylinders or one per cylinder), starting from a
// preset, and the limit margin (the share of the limits plans may use; a preset keeps it). OK hands
// back a PlatformSpec; the window turns it into one undo step.
#pragma once

#include "model/project.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTableWidget;

namespace bs::widgets {

class PlatformDialog : public QDialog
{
    Q_OBJECT

public:
    explicit PlatformDialog(const PlatformSpec &platform, QWidget *parent = nullptr);

    PlatformSpec platform() const;

private:
    void load(const PlatformSpec &platform);
    void validate();

    QComboBox *m_preset = nullptr;
    QTableWidget *m_joints = nullptr;
    QDoubleSpinBox *m_home = nullptr, *m_strokeMin = nullptr, *m_strokeMax = nullptr;
    QCheckBox *m_uniform = nullptr;
    QDoubleSpinBox *m_velocity = nullptr, *m_acceleration = nullptr, *m_minSpeed = nullptr,
                   *m_limitUse = nullptr;
    QTableWidget *m_limits = nullptr;
    QLabel *m_problem = nullptr;
    QString m_presetName;
};

} // namespace bs::widgets
