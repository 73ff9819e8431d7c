#include "app/gui/identification_service.h"

#include "device/recording/session_reader.h"
#include "widgets/common/background_tasks.h"

namespace ballcloth::gui {

IdentificationService::IdentificationService(QObject* parent) : QObject(parent) {
  tasks_ = new widgets::BackgroundTasks(this);
}

bool IdentificationService::identify(const QStringList& dirs) {
  if (busy_ || dirs.isEmpty()) return false;
  busy_ = true;
  emit started(dirs);
  tasks_->run(
      [dirs] {
        std::vector<SessionIdentificationResult> out;
        for (const QString& dir : dirs) {
          SessionIdentificationResult r;
          r.dir = dir;
          r.identification = device::identifySession(device::readSession(dir.toStdString()));
          out.push_back(std::move(r));
        }
        return out;
      },
      [this](std::vector<SessionIdentificationResult> out) {
        busy_ = false;
        const bool wasInUse = inUse();
        results_ = std::move(out);
        chosen_ = -1;
        for (int i = 0; i < static_cast<int>(results_.size()); ++i) {
          if (results_[static_cast<std::size_t>(i)].identification.ok) chosen_ = i;
        }
        // A new identification replaces the model the runs planned with only when the operator
        // says so again: planning must not change under a run without being asked.
        inUse_ = false;
        emit finished();
        if (wasInUse) emit modelInUseChanged();
      });
  return true;
}

void IdentificationService::choose(int index) {
  if (index < 0 || index >= static_cast<int>(results_.size()) ||
      !results_[static_cast<std::size_t>(index)].identification.ok || index == chosen_) {
    return;
  }
  chosen_ = index;
  if (inUse()) emit modelInUseChanged();
}

const device::IdentifiedModel* IdentificationService::model() const {
  if (chosen_ < 0) return nullptr;
  return &results_[static_cast<std::size_t>(chosen_)].identification.model;
}

void IdentificationService::setInUse(bool use) {
  const bool before = inUse();
  inUse_ = use;
  if (inUse() != before) emit modelInUseChanged();
}

std::optional<device::IdentifiedModel> IdentificationService::modelInUse() const {
  if (!inUse()) return std::nullopt;
  return *model();
}

void IdentificationService::save(const QString& path) {
  const device::IdentifiedModel* m = model();
  if (!m) {
    emit saved(path, tr("There is no identified model to save."));
    return;
  }
  tasks_->run([m = *m, file = path.toStdString()] { return device::saveIdentifiedModel(m, file); },
              [this, path](std::string error) { emit saved(path, QString::fromStdString(error)); });
}

}  // namespace ballcloth::gui
