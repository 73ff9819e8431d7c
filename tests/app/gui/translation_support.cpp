#include "tests/app/gui/translation_support.h"

#include <QApplication>
#include <QTranslator>

namespace ballcloth::gui {

void removeTranslations() {
  for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
}

}  // namespace ballcloth::gui
