// The user's preferences, kept in QSettings: automatic replanning and its delay, the CSV export's
// sample step, the window's language, the autosave delay. Edited in PreferencesDialog.
#pragma once

#include <QLocale>
#include <QString>

namespace bs::widgets {

struct Preferences
{
    bool autoReplan = true;      //!< plan again shortly after every edit
    int autoReplanDelayMs = 400; //!< quiet time after the last edit before replanning [ms]
    double csvStep = 0.01;       //!< sample step of the CSV export [s]
    //! Language of the window: "" follows the system, else a locale name ("en", "zh_CN").
    //! Read once at start-up (app/src/translations.cpp), so a change applies at the next start.
    QString language;
    //! How long after a change the document is copied to its recovery file [ms] (issue 14).
    int autosaveDelayMs = 30000;
    //! The delays a setting may hold: 0.1 s (tests) to an hour; the dialog offers whole seconds.
    static constexpr int kMinAutosaveDelayMs = 100;
    static constexpr int kMaxAutosaveDelayMs = 3600 * 1000;

    static Preferences load();
    void save() const;

    //! The window's locale: `language` when it names a language, else `system`. (The command
    //! line ignores the preference and follows the system locale, LANG.)
    QLocale windowLocale(const QLocale &system) const;
};

} // namespace bs::widgets
