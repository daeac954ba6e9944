#pragma once

#include <QString>

class QCoreApplication;

namespace geocover::gui {

/// Installs GeoCover's and Qt's own translations for `language` ("de", "fr"; "en" or empty
/// with an English system locale: none). Empty follows the system locale. Returns the language
/// in use ("en" when nothing was installed).
QString installTranslations(QCoreApplication& app, const QString& language);

} // namespace geocover::gui
