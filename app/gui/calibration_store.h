// Reads and writes servo calibration files (docs/hardware.md, "Slider mapping") for the app, off
// the UI thread: a file on a slow or network disk must not freeze the window. Each load or save
// reports its outcome once, on the owner's thread; a calibration that does not validate is refused
// before anything is written. The ParametersPanel asks for files and shows the outcome
// (connectCalibrationStore()); it touches no file itself.
#pragma once

#include <QObject>
#include <QString>
#include <string>

#include "device/dynamixel/fingertip_calibration.h"

namespace ballcloth::widgets {
class BackgroundTasks;
class ParametersPanel;
}  // namespace ballcloth::widgets

namespace ballcloth::gui {

class CalibrationStore : public QObject {
  Q_OBJECT

 public:
  explicit CalibrationStore(QObject* parent = nullptr);

  // Loads or saves still running (each is reported when it ends).
  int pending() const;

 public slots:
  void load(const QString& path);
  void save(const QString& path, const ballcloth::device::dxl::FingertipCalibration& c);

 signals:
  void loaded(const QString& path, const ballcloth::device::dxl::FingertipCalibration& c);
  void loadFailed(const QString& path, const QString& error);
  void saved(const QString& path);
  void saveFailed(const QString& path, const QString& error);

 private:
  widgets::BackgroundTasks* tasks_ = nullptr;  // a child: dies with this, dropping late results
};

// Wires the panel's file requests to the store and the outcomes back to the panel.
void connectCalibrationStore(CalibrationStore& store, widgets::ParametersPanel& panel);

}  // namespace ballcloth::gui
