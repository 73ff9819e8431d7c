#include "app/gui/identification_binding.h"

#include <QAbstractItemView>
#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QLabel>
#include <QListView>
#include <QSignalBlocker>
#include <QTreeView>

#include "app/gui/identification_dialog.h"
#include "app/gui/identification_text.h"
#include "app/gui/run_launcher.h"

namespace ballcloth::gui {

IdentificationBinding::IdentificationBinding(QWidget& window, RunLauncher& launcher,
                                             const MainMenus::Actions& actions, QLabel& planning,
                                             QLabel& message, std::function<QString()> recordDir,
                                             QObject* parent)
    : QObject(parent),
      window_(window),
      launcher_(launcher),
      actions_(actions),
      planning_(planning),
      message_(message),
      recordDir_(std::move(recordDir)) {
  planning_.setObjectName(QStringLiteral("planningModel"));
  connect(actions_.identify, &QAction::triggered, this, [this] {
    const QStringList dirs = pickSessions();
    if (!dirs.isEmpty()) identifySessions(dirs);
  });
  connect(actions_.saveIdentified, &QAction::triggered, this, &IdentificationBinding::save);
  connect(actions_.useIdentified, &QAction::toggled, &service_, &IdentificationService::setInUse);
  connect(&service_, &IdentificationService::finished, this, &IdentificationBinding::onFinished);
  connect(&service_, &IdentificationService::modelInUseChanged, this,
          &IdentificationBinding::onModelInUseChanged);
  connect(&service_, &IdentificationService::saved, this,
          [this](const QString& path, const QString& error) {
            message_.setText(error.isEmpty() ? tr("Saved the identified model to %1").arg(path)
                                             : tr("Could not save the identified model: %1").arg(error));
          });
  retranslate();
}

QStringList IdentificationBinding::pickSessions() {
  // Qt's own dialog, as the platform's cannot select more than one folder.
  QFileDialog picker(&window_, tr("Identify from session"), recordDir_());
  picker.setFileMode(QFileDialog::Directory);
  picker.setOption(QFileDialog::ShowDirsOnly, true);
  picker.setOption(QFileDialog::DontUseNativeDialog, true);
  for (auto* view : picker.findChildren<QAbstractItemView*>()) {
    if (qobject_cast<QListView*>(view) || qobject_cast<QTreeView*>(view)) {
      view->setSelectionMode(QAbstractItemView::ExtendedSelection);
    }
  }
  if (picker.exec() != QDialog::Accepted) return {};
  return picker.selectedFiles();
}

void IdentificationBinding::identifySessions(const QStringList& dirs) {
  if (!service_.identify(dirs)) {
    message_.setText(tr("An identification is still running."));
    return;
  }
  actions_.saveIdentified->setEnabled(false);
  actions_.useIdentified->setEnabled(false);
  message_.setText(dirs.size() == 1 ? tr("Identifying %1…").arg(dirs.front())
                                    : tr("Identifying %1 sessions…").arg(dirs.size()));
  showDialog();
}

void IdentificationBinding::showDialog() {
  if (!dialog_) {
    dialog_ = new IdentificationDialog(service_, &window_);
    connect(dialog_, &IdentificationDialog::saveRequested, this, &IdentificationBinding::save);
  }
  dialog_->show();
  dialog_->raise();
}

void IdentificationBinding::onFinished() {
  const bool any = service_.model() != nullptr;
  actions_.saveIdentified->setEnabled(any);
  actions_.useIdentified->setEnabled(any);
  int refused = 0;
  for (const SessionIdentificationResult& r : service_.results()) refused += r.identification.ok ? 0 : 1;
  if (!any && service_.results().size() == 1) {
    message_.setText(IdentificationText::report(service_.results().front()));
  } else if (!any) {
    message_.setText(tr("None of the sessions could be identified."));
  } else if (refused > 0) {
    message_.setText(tr("Identified; %1 of the sessions could not be identified.").arg(refused));
  } else {
    message_.setText(tr("Identified the model of %1.")
                         .arg(QDir(QString::fromStdString(service_.model()->session)).dirName()));
  }
  onModelInUseChanged();
}

void IdentificationBinding::onModelInUseChanged() {
  launcher_.setIdentifiedModel(service_.modelInUse());
  {
    const QSignalBlocker block(actions_.useIdentified);
    actions_.useIdentified->setChecked(service_.inUse());
  }
  retranslate();
}

void IdentificationBinding::save() {
  if (!service_.model()) return;
  const QString path = QFileDialog::getSaveFileName(
      &window_, tr("Save identified model"), QDir(recordDir_()).filePath(QStringLiteral("identified.json")),
      tr("Identified model (*.json)"));
  if (!path.isEmpty()) service_.save(path);
}

void IdentificationBinding::retranslate() {
  const std::optional<device::IdentifiedModel>& inUse = launcher_.identifiedModel();
  planning_.setText(IdentificationText::planningModel(inUse ? &*inUse : nullptr));
  planning_.setToolTip(IdentificationText::planningModelSource(inUse ? &*inUse : nullptr));
}

}  // namespace ballcloth::gui
