// The status bar's right-hand side: link health of the hand (servo and IMU link, sample rate, age of
// the last sample, dropped IMU frames), the recording indicator and the 3-D frame time. A lost link
// turns red at once: the hand reports it in its status and this shows every status it gets.
#pragma once

#include <QString>
#include <QWidget>

#include "device/hand/hand.h"

class QLabel;

namespace ballcloth::gui {

class LinkStatus : public QWidget {
  Q_OBJECT

 public:
  explicit LinkStatus(QWidget* parent = nullptr);

  void setStatus(const device::HandStatus& status, bool connected);
  // Empty dir: not recording.
  void setRecording(bool recording, const QString& dir);
  void setFrameMs(double ms);

  QString linkText() const;
  bool recordingShown() const { return recording_; }

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void retranslate();

  QLabel* link_ = nullptr;
  QLabel* health_ = nullptr;
  QLabel* recordingLabel_ = nullptr;
  QLabel* frame_ = nullptr;
  device::HandStatus status_;
  bool connected_ = false;
  bool recording_ = false;
  QString recordingDir_;
  double frameMs_ = 0.0;
};

}  // namespace ballcloth::gui
