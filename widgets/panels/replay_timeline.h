// The replay timeline: play/pause, single steps, a seek slider, playback speed 0.1x..10x and the
// time label. A pure control: it shows the time it is given and emits what the operator asks for;
// the owner of the replay moves the playback and reports the time back with setTime().
#pragma once

#include <QWidget>
#include <vector>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace ballcloth::widgets {

class ReplayTimeline : public QWidget {
  Q_OBJECT

 public:
  explicit ReplayTimeline(QWidget* parent = nullptr);

  void setDurationS(double durationS);
  void setTimeS(double tS);
  void setPlaying(bool playing);

  double durationS() const { return durationS_; }
  double timeS() const { return timeS_; }
  bool playing() const { return playing_; }
  double speed() const;

  // The speeds offered, from 0.1x to 10x.
  static const std::vector<double>& speeds();

  QSlider* seekSlider() const { return slider_; }

 signals:
  void playRequested(bool play);
  // +1 one step forward, -1 one step back (the owner decides what a step is, e.g. one sample).
  void stepRequested(int direction);
  void seekRequested(double tS);
  void speedChanged(double speed);

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void showTime();
  void retranslate();

  QToolButton* play_ = nullptr;
  QToolButton* back_ = nullptr;
  QToolButton* forward_ = nullptr;
  QSlider* slider_ = nullptr;
  QComboBox* speed_ = nullptr;
  QLabel* time_ = nullptr;
  double durationS_ = 0.0;
  double timeS_ = 0.0;
  bool playing_ = false;
};

}  // namespace ballcloth::widgets
