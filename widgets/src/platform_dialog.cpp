#include "widgets/platform_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace bs::widgets {

namespace {

QDoubleSpinBox *spinBox(double min, double max, int decimals, const QString &suffix)
{
    auto *box = new QDoubleSpinBox;
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    return box;
}

double cell(const QTableWidget *table, int row, int column)
{
    const QTableWidgetItem *item = table->item(row, column);
    return item ? item->data(Qt::EditRole).toDouble() : 0.0;
}

void setCell(QTableWidget *table, int row, int column, double value)
{
    auto *item = new QTableWidgetItem;
    item->setData(Qt::EditRole, value);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    table->setItem(row, column, item);
}

} // namespace

PlatformDialog::PlatformDialog(const PlatformSpec &platform, QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Platform"));
    auto *layout = new QVBoxLayout(this);

    auto *presetRow = new QHBoxLayout;
    m_preset = new QComboBox;
    m_preset->addItems(presetNames());
    auto *loadPresetButton = new QPushButton(tr("&Load preset"));
    loadPresetButton->setToolTip(tr("Replace every value below with the preset's"));
    presetRow->addWidget(new QLabel(tr("Preset:")));
    presetRow->addWidget(m_preset, 1);
    presetRow->addWidget(loadPresetButton);
    layout->addLayout(presetRow);

    auto *geometry = new QGroupBox(tr("Geometry"));
    auto *geometryLayout = new QVBoxLayout(geometry);
    m_joints = new QTableWidget(planner::kCylinders, 6);
    m_joints->setHorizontalHeaderLabels({tr("Base x [mm]"), tr("Base y [mm]"), tr("Base z [mm]"),
                                         tr("Platform x [mm]"), tr("Platform y [mm]"),
                                         tr("Platform z [mm]")});
    QStringList rows;
    for (int j = 0; j < planner::kCylinders; ++j)
        rows << tr("Cylinder %1").arg(j + 1);
    m_joints->setVerticalHeaderLabels(rows);
    m_joints->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_joints->setToolTip(tr("Base hinges B_i in the base frame, platform hinges P'_i in the "
                            "platform frame"));
    geometryLayout->addWidget(m_joints);
    auto *geometryForm = new QFormLayout;
    m_home = spinBox(0.001, 1e5, 1, tr(" mm"));
    m_home->setToolTip(tr("Height of the platform origin above the base origin at home"));
    geometryForm->addRow(tr("&Home height:"), m_home);
    geometryLayout->addLayout(geometryForm);
    layout->addWidget(geometry);

    auto *limits = new QGroupBox(tr("Cylinders"));
    auto *limitsLayout = new QVBoxLayout(limits);
    auto *strokeRow = new QFormLayout;
    auto *stroke = new QHBoxLayout;
    m_strokeMin = spinBox(0.001, 1e6, 1, tr(" mm"));
    m_strokeMax = spinBox(0.001, 1e6, 1, tr(" mm"));
    stroke->addWidget(m_strokeMin);
    stroke->addWidget(new QLabel(tr("to")));
    stroke->addWidget(m_strokeMax);
    strokeRow->addRow(tr("Stroke:"), stroke);
    limitsLayout->addLayout(strokeRow);
    m_uniform = new QCheckBox(tr("The &same limits for all six cylinders"));
    limitsLayout->addWidget(m_uniform);
    auto *uniformForm = new QFormLayout;
    m_velocity = spinBox(0.001, 1e6, 1, tr(" mm/s"));
    m_acceleration = spinBox(0.001, 1e6, 1, tr(" mm/s\u00b2"));
    m_minSpeed = spinBox(0.001, 1e6, 1, tr(" mm/s"));
    m_velocity->setObjectName(QStringLiteral("velocityLimit"));
    m_acceleration->setObjectName(QStringLiteral("accelerationLimit"));
    uniformForm->addRow(tr("&Velocity limit:"), m_velocity);
    uniformForm->addRow(tr("&Acceleration limit:"), m_acceleration);
    uniformForm->addRow(tr("&Minimum speed:"), m_minSpeed);
    // Headroom for the controller: plans use at most this share of every |v| and |a| limit.
    m_limitUse = spinBox(1, 100, 1, tr(" %"));
    m_limitUse->setObjectName(QStringLiteral("limitUsePercent"));
    m_limitUse->setToolTip(tr("Plans use at most this share of every velocity and acceleration "
                              "limit, 1 to 100 %, to keep headroom for the controller"));
    auto *limitUseForm = new QFormLayout;
    limitUseForm->addRow(tr("&Limit margin:"), m_limitUse);
    auto *uniformBox = new QWidget;
    uniformBox->setLayout(uniformForm);
    limitsLayout->addWidget(uniformBox);
    m_limits = new QTableWidget(planner::kCylinders, 3);
    m_limits->setHorizontalHeaderLabels(
        {tr("Velocity [mm/s]"), tr("Acceleration [mm/s\u00b2]"), tr("Minimum speed [mm/s]")});
    m_limits->setVerticalHeaderLabels(rows);
    m_limits->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    limitsLayout->addWidget(m_limits);
    limitsLayout->addLayout(limitUseForm);
    layout->addWidget(limits);

    m_problem = new QLabel;
    m_problem->setStyleSheet(QStringLiteral("color: #a00000;"));
    m_problem->setWordWrap(true);
    layout->addWidget(m_problem);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    connect(loadPresetButton, &QPushButton::clicked, this, [this] {
        QString error;
        const auto spec = loadPreset(m_preset->currentText(), &error);
        if (!spec) {
            QMessageBox::warning(this, tr("Platform"), error);
            return;
        }
        load(*spec);
    });
    connect(m_uniform, &QCheckBox::toggled, this, [this, uniformBox](bool on) {
        uniformBox->setVisible(on);
        m_limits->setVisible(!on);
        if (on) {
            m_velocity->setValue(cell(m_limits, 0, 0));
            m_acceleration->setValue(cell(m_limits, 0, 1));
            m_minSpeed->setValue(cell(m_limits, 0, 2));
        } else {
            for (int j = 0; j < planner::kCylinders; ++j) {
                setCell(m_limits, j, 0, m_velocity->value());
                setCell(m_limits, j, 1, m_acceleration->value());
                setCell(m_limits, j, 2, m_minSpeed->value());
            }
        }
    });
    for (QDoubleSpinBox *box : {m_strokeMin, m_strokeMax})
        connect(box, &QDoubleSpinBox::valueChanged, this, &PlatformDialog::validate);
    connect(m_joints, &QTableWidget::itemChanged, this, &PlatformDialog::validate);
    connect(m_home, &QDoubleSpinBox::valueChanged, this, &PlatformDialog::validate);

    m_limitUse->setValue(platform.limitUsePercent);
    load(platform);
    resize(760, 640);
}

void PlatformDialog::load(const PlatformSpec &platform)
{
    m_presetName = platform.preset;
    if (!platform.preset.isEmpty())
        m_preset->setCurrentText(platform.preset);
    for (int j = 0; j < planner::kCylinders; ++j) {
        for (int c = 0; c < 3; ++c) {
            setCell(m_joints, j, c, platform.geometry.baseJoints[j][c]);
            setCell(m_joints, j, 3 + c, platform.geometry.platformJoints[j][c]);
        }
    }
    m_home->setValue(platform.geometry.homeHeight);
    m_strokeMin->setValue(platform.limits.strokeMin);
    m_strokeMax->setValue(platform.limits.strokeMax);
    const planner::Limits &l = platform.limits;
    auto same = [](const planner::CylinderValues &v) {
        return std::all_of(v.begin(), v.end(), [&](double x) { return x == v[0]; });
    };
    for (int j = 0; j < planner::kCylinders; ++j) {
        setCell(m_limits, j, 0, l.velocity[j]);
        setCell(m_limits, j, 1, l.acceleration[j]);
        setCell(m_limits, j, 2, l.minSpeed[j]);
    }
    m_velocity->setValue(l.velocity[0]);
    m_acceleration->setValue(l.acceleration[0]);
    m_minSpeed->setValue(l.minSpeed[0]);
    const bool uniform = same(l.velocity) && same(l.acceleration) && same(l.minSpeed);
    m_uniform->setChecked(!uniform); // make sure toggled() fires once
    m_uniform->setChecked(uniform);
    validate();
}

PlatformSpec PlatformDialog::platform() const
{
    PlatformSpec spec;
    spec.preset = m_presetName.isEmpty() ? QString() : m_preset->currentText();
    for (int j = 0; j < planner::kCylinders; ++j) {
        for (int c = 0; c < 3; ++c) {
            spec.geometry.baseJoints[j][c] = cell(m_joints, j, c);
            spec.geometry.platformJoints[j][c] = cell(m_joints, j, 3 + c);
        }
    }
    spec.geometry.homeHeight = m_home->value();
    spec.limitUsePercent = m_limitUse->value();
    spec.limits.strokeMin = m_strokeMin->value();
    spec.limits.strokeMax = m_strokeMax->value();
    for (int j = 0; j < planner::kCylinders; ++j) {
        const bool uniform = m_uniform->isChecked();
        spec.limits.velocity[j] = uniform ? m_velocity->value() : cell(m_limits, j, 0);
        spec.limits.acceleration[j] = uniform ? m_acceleration->value() : cell(m_limits, j, 1);
        spec.limits.minSpeed[j] = uniform ? m_minSpeed->value() : cell(m_limits, j, 2);
    }
    return spec;
}

void PlatformDialog::validate()
{
    QString problem;
    const PlatformSpec spec = platform();
    if (spec.limits.strokeMin >= spec.limits.strokeMax)
        problem = tr("The shortest cylinder length must be below the longest.");
    else if (const std::string p = spec.geometry.validate(); !p.empty())
        problem = QString::fromStdString(p);
    m_problem->setText(problem);
    if (auto *buttons = findChild<QDialogButtonBox *>())
        buttons->button(QDialogButtonBox::Ok)->setEnabled(problem.isEmpty());
}

} // namespace bs::widgets
