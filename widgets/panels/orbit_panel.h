// Orbit mode: picks one of the tracking references of docs/model.md section 7 (line, ellipse,
// Lissajous) or the spin circle of section 6, with its shape parameter, amplitude and frequency.
#pragma once

#include <QWidget>

#include "device/recording/contact_estimate.h"
#include "model/orbit.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace ballcloth::widgets {

class OrbitPanel : public QWidget {
  Q_OBJECT

 public:
  explicit OrbitPanel(QWidget* parent = nullptr);

  model::Orbit orbit() const;
  void setOrbit(const model::Orbit& orbit);
  // Orbit learning for the next run (device/run/orbit_learning_loop.h): off by default.
  bool learn() const;
  void setLearn(bool on);
  // The contact estimate the next orbit run is tracked by and learns from (docs/model.md section
  // 5.7): fused by default.
  device::ContactEstimate estimate() const;
  void setEstimate(device::ContactEstimate e);

 signals:
  void orbitChanged(const ballcloth::model::Orbit& orbit);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void onTypeChanged();
  void retranslate();

  QComboBox* type_ = nullptr;
  QLabel* paramLabel_ = nullptr;
  QDoubleSpinBox* param_ = nullptr;
  QComboBox* presets_ = nullptr;  // the values the paper's experiments use
  QDoubleSpinBox* amplitude_ = nullptr;
  QDoubleSpinBox* frequency_ = nullptr;
  QLabel* periodLabel_ = nullptr;
  QLabel* typeLabel_ = nullptr;
  QLabel* amplitudeLabel_ = nullptr;
  QLabel* frequencyLabel_ = nullptr;
  QLabel* presetsLabel_ = nullptr;
  QCheckBox* learnBox_ = nullptr;
  QLabel* estimateLabel_ = nullptr;
  QComboBox* estimate_ = nullptr;
  bool updating_ = false;
};

}  // namespace ballcloth::widgets
