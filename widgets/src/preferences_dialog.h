// Preferences, kept in QSettings: automatic replanning and its delay, the CSV export's sample step.
#pragma once

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace bs::widgets {

struct Preferences
{
    bool autoReplan = true;      //!< plan again shortly after every edit
    int autoReplanDelayMs = 400; //!< quiet time after the last edit before replanning [ms]
    double csvStep = 0.01;       //!< sample step of the CSV export [s]
    //! Language of the window: "" follows the system, else a locale name ("en", "zh_CN").
    //! Read once at start-up (app/src/translations.cpp), so a change applies at the next start.
    QString language;

    static Preferences load();
    void save() const;
};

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
};

} // namespace bs::widgets
