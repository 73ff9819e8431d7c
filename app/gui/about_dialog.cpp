#include "app/gui/about_dialog.h"

#include <QCoreApplication>
#include <QMessageBox>

#include "ballcloth_version.h"

namespace ballcloth::gui {

QString aboutText() {
  return QStringLiteral("<h3>ballcloth %1</h3><p>%2</p><h4>%3</h4><p>%4</p><p>%5</p>")
      .arg(QString::fromLatin1(kVersion), QCoreApplication::translate("AboutDialog", "In-hand rolling manipulation of a ball on a cloth: "
                                            "model, planning, the bench hand, recording and replay."),
           QCoreApplication::translate("AboutDialog", "Known limits of the model"),
           QCoreApplication::translate("AboutDialog", "The model is quasi-static: it ignores the cloth's bending viscosity and micro-slip "
              "at the contact. A real ball therefore spins markedly slower than the model "
              "predicts, while the orbit radius comes out only slightly smaller."),
           QCoreApplication::translate("AboutDialog", "The linear map Xc = k B u is a good approximation only for |Xc| up to about "
              "10 mm. Compare measured against model in the live plots: that comparison is "
              "their point."));
}

void showAboutDialog(QWidget* parent) {
  QMessageBox::about(parent, QCoreApplication::translate("AboutDialog", "About ballcloth"),
                     aboutText());
}

}  // namespace ballcloth::gui
