// Takes out every translator installed on the application, so a test that switched the GUI to
// Japanese leaves the next test in English.
#pragma once

namespace ballcloth::gui {

void removeTranslations();

}  // namespace ballcloth::gui
