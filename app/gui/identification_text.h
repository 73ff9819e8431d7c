// The words of an identification for the GUI: the figures `ballcloth-cli identify` prints
// (app/cli/identify_command.cpp), each estimate with its standard error and the fit's residual,
// and why a session was refused, in the current language (the refusals through ModelText).
#pragma once

#include <QCoreApplication>
#include <QString>

#include "app/gui/identification_service.h"

namespace ballcloth::gui {

class IdentificationText {
  Q_DECLARE_TR_FUNCTIONS(ballcloth::gui::IdentificationText)

 public:
  // The identified parameters, one per line, as the CLI prints them; or why the session gave none.
  static QString report(const SessionIdentificationResult& r);
  // One line for a list of sessions: the folder's name and "identified" or the reason it was not.
  static QString summary(const SessionIdentificationResult& r);
  // Why the session gave no model, translated where the reason is the model's.
  static QString failure(const SessionIdentificationResult& r);
  // What the next runs plan with, for the status bar.
  static QString planningModel(const device::IdentifiedModel* inUse);
  // Where that model comes from, for the label's tooltip.
  static QString planningModelSource(const device::IdentifiedModel* inUse);
};

}  // namespace ballcloth::gui
