#include "widgets/preferences.h"

#include <QSettings>

namespace bs::widgets {

namespace {

//! Not in a group "general": Qt writes that group as "[%General]" and reads it back as
//! "General", so a key "general/..." is never found again after a restart.
constexpr QLatin1StringView kLanguageKey("interface/language");
//! Where version 0.1.0 wrote the language, and where Qt reads it back from.
constexpr QLatin1StringView kLegacyLanguageKey("General/language");

} // namespace

Preferences Preferences::load()
{
    QSettings settings;
    Preferences p;
    p.autoReplan = settings.value(QStringLiteral("planning/autoReplan"), p.autoReplan).toBool();
    p.autoReplanDelayMs =
        settings.value(QStringLiteral("planning/autoReplanDelayMs"), p.autoReplanDelayMs).toInt();
    p.csvStep = settings.value(QStringLiteral("export/csvStepS"), p.csvStep).toDouble();
    p.language =
        settings.value(kLanguageKey, settings.value(kLegacyLanguageKey, p.language)).toString();
    p.autosaveDelayMs =
        settings.value(QStringLiteral("recovery/autosaveDelayMs"), p.autosaveDelayMs).toInt();
    if (p.autoReplanDelayMs < 0 || p.autoReplanDelayMs > 10000)
        p.autoReplanDelayMs = 400;
    if (!(p.csvStep >= 0.001 && p.csvStep <= 10.0))
        p.csvStep = 0.01;
    if (p.autosaveDelayMs < Preferences::kMinAutosaveDelayMs ||
        p.autosaveDelayMs > Preferences::kMaxAutosaveDelayMs)
        p.autosaveDelayMs = Preferences().autosaveDelayMs;
    return p;
}

void Preferences::save() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("planning/autoReplan"), autoReplan);
    settings.setValue(QStringLiteral("planning/autoReplanDelayMs"), autoReplanDelayMs);
    settings.setValue(QStringLiteral("export/csvStepS"), csvStep);
    settings.setValue(kLanguageKey, language);
    settings.remove(kLegacyLanguageKey);
    settings.setValue(QStringLiteral("recovery/autosaveDelayMs"), autosaveDelayMs);
}

QLocale Preferences::windowLocale(const QLocale &system) const
{
    if (language.isEmpty())
        return system;
    const QLocale chosen(language);
    // QLocale gives "C" for a name it does not know: a hand-edited or future setting.
    return chosen.language() == QLocale::C ? system : chosen;
}

} // namespace bs::widgets
