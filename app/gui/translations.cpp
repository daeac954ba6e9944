#include "gui/translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace geocover::gui {

QString installTranslations(QCoreApplication& app, const QString& language) {
    const QLocale locale = language.isEmpty() ? QLocale::system() : QLocale(language);
    // GeoCover's own strings are compiled in (qt_add_translations, prefix /i18n).
    auto* own = new QTranslator(&app);
    if (!own->load(locale, QStringLiteral("geocover"), QStringLiteral("_"),
                   QStringLiteral(":/i18n"))) {
        delete own;
        return QStringLiteral("en");
    }
    app.installTranslator(own);
    // Qt's standard dialogs and buttons (OK, Cancel, …) when Debian's qt6-translations-l10n is
    // installed; without it those stay English and everything else is still translated.
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        app.installTranslator(qt);
    else
        delete qt;
    return locale.name().left(2);
}

} // namespace geocover::gui
