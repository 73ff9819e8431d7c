#include "app/gui/link_status.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>

#include "widgets/common/device_text.h"

namespace ballcloth::gui {
namespace {

void setStyleIfChanged(QLabel* label, const QString& style) {
  if (label->styleSheet() != style) label->setStyleSheet(style);
}

// A stream older than this is shown as stale even before the hand declares the link lost.
constexpr double kStaleAfterS = 0.5;

QString linkName(device::LinkState s) {
  switch (s) {
    case device::LinkState::kDisconnected:
      return LinkStatus::tr("off");
    case device::LinkState::kConnecting:
      return LinkStatus::tr("connecting");
    case device::LinkState::kUp:
      return LinkStatus::tr("up");
    case device::LinkState::kLost:
      return LinkStatus::tr("LOST");
  }
  return {};
}

}  // namespace

LinkStatus::LinkStatus(QWidget* parent) : QWidget(parent) {
  link_ = new QLabel(this);
  link_->setObjectName(QStringLiteral("linkState"));
  health_ = new QLabel(this);
  health_->setObjectName(QStringLiteral("linkHealth"));
  recordingLabel_ = new QLabel(this);
  recordingLabel_->setObjectName(QStringLiteral("recordingIndicator"));
  frame_ = new QLabel(this);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(recordingLabel_);
  layout->addWidget(link_);
  layout->addWidget(health_);
  layout->addWidget(frame_);
  retranslate();
}

void LinkStatus::setStatus(const device::HandStatus& status, bool connected) {
  status_ = status;
  connected_ = connected;
  retranslate();
}

void LinkStatus::setRecording(bool recording, const QString& dir) {
  recording_ = recording;
  recordingDir_ = dir;
  retranslate();
}

void LinkStatus::setFrameMs(double ms) {
  frameMs_ = ms;
  frame_->setText(tr("3-D %1 ms").arg(frameMs_, 0, 'f', 1));
}

QString LinkStatus::linkText() const { return link_->text(); }

void LinkStatus::retranslate() {
  if (!connected_) {
    link_->setText(tr("No hand"));
    setStyleIfChanged(link_, QString());
    health_->clear();
  } else {
    link_->setText(tr("Servo %1 · IMU %2")
                       .arg(linkName(status_.servoLink), linkName(status_.imuLink)));
    const bool lost = status_.servoLink == device::LinkState::kLost ||
                      status_.imuLink == device::LinkState::kLost;
    const bool stale = status_.lastSampleAgeS > kStaleAfterS;
    setStyleIfChanged(link_, lost || stale ? QStringLiteral("color: white; background: #c62828; padding: 0 4px;")
                                           : QString());
    health_->setText(tr("%1 Hz · last %2 ms ago · %3 dropped")
                         .arg(status_.sampleRateHz, 0, 'f', 0)
                         .arg(status_.lastSampleAgeS * 1000.0, 0, 'f', 0)
                         .arg(status_.droppedFrames));
    health_->setToolTip(widgets::DeviceText::handMessage(status_.message));
  }
  if (recording_) {
    recordingLabel_->setText(tr("● REC"));
    setStyleIfChanged(recordingLabel_, QStringLiteral("color: #e53935; font-weight: bold;"));
    recordingLabel_->setToolTip(tr("Recording to %1").arg(recordingDir_));
  } else {
    recordingLabel_->setText(recordingDir_.isEmpty() ? QString() : tr("Saved"));
    setStyleIfChanged(recordingLabel_, QString());
    recordingLabel_->setToolTip(recordingDir_.isEmpty() ? QString()
                                                         : tr("Last run recorded in %1").arg(recordingDir_));
  }
  setFrameMs(frameMs_);
}

void LinkStatus::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace ballcloth::gui
