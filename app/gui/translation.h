// Loads the user-interface translation (translations/ballcloth_<lang>.ts, compiled into the program
// as :/i18n/ballcloth_<lang>.qm) and Qt's own for the same language when the system has it.
#pragma once

#include <QString>

class QCoreApplication;

namespace ballcloth::gui {

// lang: "ja", "en", ...; empty: the system locale. Returns the language now in use ("en" when no
// translation was needed or found); error (when not null) says why a requested one was not loaded.
QString installTranslation(QCoreApplication& app, const QString& lang, QString* error = nullptr);

}  // namespace ballcloth::gui
