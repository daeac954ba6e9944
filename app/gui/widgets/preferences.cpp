#include "preferences.h"

#include <QSettings>
#include <cmath>

namespace geocover::gui {

namespace {

const QString kLanguageKey = QStringLiteral("preferences/language");
const QString kAutosaveKey = QStringLiteral("preferences/autosaveMinutes");
const QString kAutoPreviewKey = QStringLiteral("preferences/autoPreview");
const QString kLineLengthKey = QStringLiteral("preferences/previewLineLengthMm");
const QString kPaperYellowKey = QStringLiteral("preferences/paperYellowSets");
const QString kRobotsFolderKey = QStringLiteral("preferences/robotsFolder");

/// "true" or "false" as written by QSettings; anything else keeps `fallback`.
bool flag(QSettings& settings, const QString& key, bool fallback) {
    const QString text = settings.value(key, fallback).toString().trimmed().toLower();
    if (text == QLatin1String("true") || text == QLatin1String("false"))
        return text == QLatin1String("true");
    return fallback;
}

bool knownLanguage(const QString& language) {
    if (language.isEmpty())
        return true;
    for (const char* known : kPreferenceLanguages)
        if (language == QLatin1String(known))
            return true;
    return false;
}

} // namespace

Preferences Preferences::load(QSettings& settings) {
    Preferences p;
    // Settings files are edited by hand and outlive versions: a bad entry falls back to the
    // default instead of reaching the program.
    const QString language = settings.value(kLanguageKey, p.language).toString().trimmed();
    if (knownLanguage(language))
        p.language = language;
    bool ok = false;
    const int minutes = settings.value(kAutosaveKey, p.autosaveMinutes).toInt(&ok);
    if (ok && minutes >= 0 && minutes <= kMaxAutosaveMinutes)
        p.autosaveMinutes = minutes;
    const QVariant preview = settings.value(kAutoPreviewKey, p.autoPreview);
    const QString previewText = preview.toString().trimmed().toLower();
    if (previewText == QLatin1String("true") || previewText == QLatin1String("false"))
        p.autoPreview = previewText == QLatin1String("true");
    const double length = settings.value(kLineLengthKey, p.previewLineLengthMm).toDouble(&ok);
    if (ok && std::isfinite(length) && length >= kMinPreviewLineLengthMm &&
        length <= kMaxPreviewLineLengthMm)
        p.previewLineLengthMm = length;
    p.paperYellowSets = flag(settings, kPaperYellowKey, p.paperYellowSets);
    p.robotsFolder = settings.value(kRobotsFolderKey, p.robotsFolder).toString().trimmed();
    return p;
}

void Preferences::save(QSettings& settings) const {
    settings.setValue(kLanguageKey, language);
    settings.setValue(kAutosaveKey, autosaveMinutes);
    settings.setValue(kAutoPreviewKey, autoPreview);
    settings.setValue(kLineLengthKey, previewLineLengthMm);
    settings.setValue(kPaperYellowKey, paperYellowSets);
    settings.setValue(kRobotsFolderKey, robotsFolder);
}

} // namespace geocover::gui
