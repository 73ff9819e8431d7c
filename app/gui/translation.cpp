#include "app/gui/translation.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace ballcloth::gui {

QString installTranslation(QCoreApplication& app, const QString& lang, QString* error) {
  const QLocale locale = lang.isEmpty() ? QLocale::system() : QLocale(lang);
  if (locale.language() == QLocale::English || locale.language() == QLocale::C) {
    return QStringLiteral("en");  // the source strings are English
  }
  auto* ours = new QTranslator(&app);
  if (!ours->load(locale, QStringLiteral("ballcloth"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
    delete ours;
    if (error) *error = QStringLiteral("no translation for '%1'; using English").arg(locale.name());
    return QStringLiteral("en");
  }
  QCoreApplication::installTranslator(ours);
  // Qt's own strings (standard dialogs' buttons), when the qttranslations package is installed.
  auto* qt = new QTranslator(&app);
  if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
               QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(qt);
  } else {
    delete qt;
  }
  return QLocale::languageToCode(locale.language());
}

}  // namespace ballcloth::gui
