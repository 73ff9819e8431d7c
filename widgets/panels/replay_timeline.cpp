#include "widgets/panels/replay_timeline.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <algorithm>
#include <cmath>
#include <vector>

namespace ballcloth::widgets {
namespace {

// The seek slider counts milliseconds: fine enough to land on any 200 Hz sample.
constexpr double kSliderTicksPerS = 1000.0;

QString formatTime(double s) {
  const int minutes = static_cast<int>(s / 60.0);
  return QStringLiteral("%1:%2").arg(minutes).arg(s - 60.0 * minutes, 6, 'f', 3, QLatin1Char('0'));
}

}  // namespace

const std::vector<double>& ReplayTimeline::speeds() {
  static const std::vector<double> kSpeeds{0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0};
  return kSpeeds;
}

ReplayTimeline::ReplayTimeline(QWidget* parent) : QWidget(parent) {
  play_ = new QToolButton(this);
  play_->setObjectName(QStringLiteral("replayPlay"));
  back_ = new QToolButton(this);
  back_->setIcon(style()->standardIcon(QStyle::SP_MediaSeekBackward));
  forward_ = new QToolButton(this);
  forward_->setIcon(style()->standardIcon(QStyle::SP_MediaSeekForward));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("replaySeek"));
  slider_->setRange(0, 0);
  speed_ = new QComboBox(this);
  speed_->setObjectName(QStringLiteral("replaySpeed"));
  for (double s : speeds()) speed_->addItem(QStringLiteral("%1×").arg(s), s);
  speed_->setCurrentIndex(speed_->findData(1.0));
  time_ = new QLabel(this);
  time_->setObjectName(QStringLiteral("replayTime"));
  time_->setMinimumWidth(time_->fontMetrics().horizontalAdvance(QStringLiteral("00:00.000 / 00:00.000")));

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(back_);
  layout->addWidget(play_);
  layout->addWidget(forward_);
  layout->addWidget(slider_, 1);
  layout->addWidget(time_);
  layout->addWidget(speed_);

  connect(play_, &QToolButton::clicked, this, [this] { emit playRequested(!playing_); });
  connect(back_, &QToolButton::clicked, this, [this] { emit stepRequested(-1); });
  connect(forward_, &QToolButton::clicked, this, [this] { emit stepRequested(+1); });
  // valueChanged covers dragging, clicks on the groove and the keyboard; setTimeS() blocks it.
  connect(slider_, &QSlider::valueChanged, this,
          [this](int ticks) { emit seekRequested(ticks / kSliderTicksPerS); });
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] { emit speedChanged(speed()); });

  retranslate();
  setPlaying(false);
}

double ReplayTimeline::speed() const { return speed_->currentData().toDouble(); }

void ReplayTimeline::setDurationS(double durationS) {
  durationS_ = std::max(0.0, durationS);
  const QSignalBlocker block(slider_);
  slider_->setRange(0, static_cast<int>(std::lround(durationS_ * kSliderTicksPerS)));
  slider_->setPageStep(static_cast<int>(kSliderTicksPerS));  // 1 s
  slider_->setSingleStep(20);                                 // 20 ms
  showTime();
}

void ReplayTimeline::setTimeS(double tS) {
  timeS_ = std::clamp(tS, 0.0, durationS_);
  if (!slider_->isSliderDown()) {  // do not fight the operator's drag
    const QSignalBlocker block(slider_);
    slider_->setValue(static_cast<int>(std::lround(timeS_ * kSliderTicksPerS)));
  }
  showTime();
}

void ReplayTimeline::setPlaying(bool playing) {
  playing_ = playing;
  play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  retranslate();
}

void ReplayTimeline::showTime() {
  time_->setText(QStringLiteral("%1 / %2").arg(formatTime(timeS_), formatTime(durationS_)));
}

void ReplayTimeline::retranslate() {
  play_->setToolTip(playing_ ? tr("Pause (Space)") : tr("Play (Space)"));
  back_->setToolTip(tr("Step back one sample"));
  forward_->setToolTip(tr("Step forward one sample"));
  slider_->setToolTip(tr("Seek"));
  speed_->setToolTip(tr("Playback speed"));
  showTime();
}

void ReplayTimeline::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace ballcloth::widgets
