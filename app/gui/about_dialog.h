// Help > About: what the program is, its version, and the known limits of the model
// (docs/model.md section 9) stated plainly, so nobody reads the model's spin rate as a promise.
#pragma once

#include <QString>

class QWidget;

namespace ballcloth::gui {

// The About text as rich text (also shown in tests).
QString aboutText();
void showAboutDialog(QWidget* parent);

}  // namespace ballcloth::gui
