// The language of the program: chosen once at start-up, from Preferences or the system locale.
#pragma once

#include <QLocale>

namespace bs::app {

//! The locale to show: Preferences > Language when `readSettings` and set, else the system's.
QLocale uiLocale(bool readSettings);

//! Installs Balance Studio's translation (compiled in, ":/i18n") and Qt's own (standard dialogs
//! and buttons, from the system's Qt translations) for `locale`. English is the source language.
void installTranslations(const QLocale &locale);

} // namespace bs::app
