// Identification in the main window: "Identify from session…" picks one or more session folders
// and has IdentificationService identify them in the background; the IdentificationDialog shows
// the result; "Save identified model…" writes the file `ballcloth-cli identify --out` writes; "Use
// identified model" hands the model to the RunLauncher, so the next runs plan with it as `run
// --identified` does, and the status bar says which model plans.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>

#include "app/gui/identification_service.h"
#include "app/gui/main_menus.h"

class QLabel;
class QWidget;

namespace ballcloth::gui {

class IdentificationDialog;
class RunLauncher;

class IdentificationBinding : public QObject {
  Q_OBJECT

 public:
  // window: the parent of the dialogs; planning: the status bar's label for the model that plans;
  // message: the status bar's message line; recordDir: where the session picker starts. All must
  // outlive this object.
  IdentificationBinding(QWidget& window, RunLauncher& launcher, const MainMenus::Actions& actions,
                        QLabel& planning, QLabel& message, std::function<QString()> recordDir,
                        QObject* parent = nullptr);

  IdentificationService& service() { return service_; }
  // Null until the first identification.
  IdentificationDialog* dialog() const { return dialog_; }

  // Identifies these session folders in the background and shows the result.
  void identifySessions(const QStringList& dirs);
  void retranslate();

 private:
  QStringList pickSessions();
  void showDialog();
  void save();
  void onFinished();
  void onModelInUseChanged();

  QWidget& window_;
  RunLauncher& launcher_;
  MainMenus::Actions actions_;
  QLabel& planning_;
  QLabel& message_;
  std::function<QString()> recordDir_;
  IdentificationService service_;
  IdentificationDialog* dialog_ = nullptr;  // a child of window_
};

}  // namespace ballcloth::gui
