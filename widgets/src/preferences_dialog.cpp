#include "preferences_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

#include <algorithm>

namespace bs::widgets {

PreferencesDialog::PreferencesDialog(const Preferences &preferences, QWidget *parent)
    : QDialog(parent)
{
    setWindowTitle(tr("Preferences"));
    auto *form = new QFormLayout(this);
    m_autoReplan = new QCheckBox(tr("&Plan again automatically after each change"));
    m_autoReplan->setChecked(preferences.autoReplan);
    form->addRow(m_autoReplan);
    m_delay = new QSpinBox;
    m_delay->setRange(0, 10000);
    m_delay->setSingleStep(100);
    m_delay->setSuffix(tr(" ms"));
    m_delay->setValue(preferences.autoReplanDelayMs);
    m_delay->setToolTip(tr("How long after the last change the plan starts"));
    form->addRow(tr("&Wait before planning:"), m_delay);
    m_csvStep = new QDoubleSpinBox;
    m_csvStep->setRange(0.001, 10.0);
    m_csvStep->setDecimals(3);
    m_csvStep->setSuffix(tr(" s"));
    m_csvStep->setValue(preferences.csvStep);
    form->addRow(tr("CSV export &sample step:"), m_csvStep);
    m_autosave = new QSpinBox;
    m_autosave->setRange(1, Preferences::kMaxAutosaveDelayMs / 1000);
    m_autosave->setSuffix(tr(" s"));
    m_autosave->setValue(std::max(1, (preferences.autosaveDelayMs + 500) / 1000));
    m_autosave->setToolTip(tr("How long after a change a copy of the document goes to its "
                              "recovery file; your own file is written only when you save"));
    form->addRow(tr("&Autosave after a change:"), m_autosave);
    m_language = new QComboBox;
    m_language->addItem(tr("Same as the system"), QString());
    // Each language is named in itself, so that it can be found whatever is shown now.
    m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    m_language->addItem(QStringLiteral("\u7b80\u4f53\u4e2d\u6587"), QStringLiteral("zh_CN"));
    m_language->setCurrentIndex(std::max(0, m_language->findData(preferences.language)));
    form->addRow(tr("&Language:"), m_language);
    auto *languageNote = new QLabel(tr("A new language takes effect the next time Balance Studio "
                                       "starts."));
    languageNote->setWordWrap(true);
    form->addRow(languageNote);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
    connect(m_autoReplan, &QCheckBox::toggled, m_delay, &QWidget::setEnabled);
    m_delay->setEnabled(preferences.autoReplan);
}

Preferences PreferencesDialog::preferences() const
{
    return {m_autoReplan->isChecked(), m_delay->value(), m_csvStep->value(),
            m_language->currentData().toString(), m_autosave->value() * 1000};
}

} // namespace bs::widgets
