// The result of "Identify from session…": the sessions identified, each with its outcome, and the
// chosen one's figures as `ballcloth-cli identify` prints them (IdentificationText), or why it was
// refused. Its buttons save the identified model and switch the runs between it and the nominal
// model; it only asks IdentificationService and shows what the service says.
#pragma once

#include <QDialog>

class QListWidget;
class QPlainTextEdit;
class QPushButton;

namespace ballcloth::gui {

class IdentificationService;

class IdentificationDialog : public QDialog {
  Q_OBJECT

 public:
  // service must outlive the dialog.
  explicit IdentificationDialog(IdentificationService& service, QWidget* parent = nullptr);

  QString reportText() const;

 signals:
  void saveRequested();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void refresh();
  void showSelected();
  void retranslate();

  IdentificationService& service_;
  QListWidget* sessions_ = nullptr;
  QPlainTextEdit* report_ = nullptr;
  QPushButton* save_ = nullptr;
  QPushButton* use_ = nullptr;
  QPushButton* close_ = nullptr;
};

}  // namespace ballcloth::gui
