#include "app/gui/calibration_store.h"

#include "widgets/common/background_tasks.h"
#include "widgets/common/device_text.h"
#include "widgets/panels/parameters_panel.h"

namespace ballcloth::gui {

CalibrationStore::CalibrationStore(QObject* parent)
    : QObject(parent), tasks_(new widgets::BackgroundTasks(this)) {}

int CalibrationStore::pending() const { return tasks_->running(); }

void CalibrationStore::load(const QString& path) {
  tasks_->run([file = path.toStdString()] { return device::dxl::loadCalibration(file); },
              [this, path](device::dxl::CalibrationLoad load) {
                if (load.calibration) {
                  emit loaded(path, *load.calibration);
                } else {
                  emit loadFailed(path, widgets::DeviceText::calibrationProblem(load.problem));
                }
              });
}

void CalibrationStore::save(const QString& path, const device::dxl::FingertipCalibration& c) {
  if (const auto problem = device::dxl::checkCalibration(c)) {
    emit saveFailed(path, widgets::DeviceText::calibrationProblem(*problem));
    return;
  }
  tasks_->run([file = path.toStdString(), c] { return device::dxl::writeCalibration(file, c); },
              [this, path](const device::dxl::CalibrationProblem& problem) {
                if (problem.code == device::dxl::CalibrationProblemCode::kNone) {
                  emit saved(path);
                } else {
                  emit saveFailed(path, widgets::DeviceText::calibrationProblem(problem));
                }
              });
}

void connectCalibrationStore(CalibrationStore& store, widgets::ParametersPanel& panel) {
  using widgets::ParametersPanel;
  QObject::connect(&panel, &ParametersPanel::calibrationLoadRequested, &store,
                   &CalibrationStore::load);
  QObject::connect(&panel, &ParametersPanel::calibrationSaveRequested, &store,
                   &CalibrationStore::save);
  QObject::connect(&store, &CalibrationStore::loaded, &panel,
                   &ParametersPanel::showCalibrationLoaded);
  QObject::connect(&store, &CalibrationStore::loadFailed, &panel,
                   &ParametersPanel::showCalibrationLoadFailed);
  QObject::connect(&store, &CalibrationStore::saved, &panel,
                   &ParametersPanel::showCalibrationSaved);
  QObject::connect(&store, &CalibrationStore::saveFailed, &panel,
                   &ParametersPanel::showCalibrationSaveFailed);
}

}  // namespace ballcloth::gui
