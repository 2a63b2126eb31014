// The Preferences dialog: automatic replanning and its delay, the CSV export's sample step, the
// window's language, the autosave delay.
#pragma once

#include "widgets/preferences.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace bs::widgets {

class PreferencesDialog : public QDialog
{
    Q_OBJECT

public:
    explicit PreferencesDialog(const Preferences &preferences, QWidget *parent = nullptr);
    Preferences preferences() const;

private:
    QCheckBox *m_autoReplan = nullptr;
    QSpinBox *m_delay = nullptr;
    QDoubleSpinBox *m_csvStep = nullptr;
    QComboBox *m_language = nullptr;
    QSpinBox *m_autosave = nullptr; //!< [s]
};

} // namespace bs::widgets
