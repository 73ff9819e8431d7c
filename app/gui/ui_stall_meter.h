// Figures for the --bench mode: how late a 5 ms UI-thread timer fires (any work that blocks the UI
// thread shows up as lateness: a stall), and the 3-D view's frame rate and frame times (the render
// thread's time per frame: changes, Render and read-back). Reported at exit; the limits are 50 ms
// stalls and 30 fps (docs/architecture.md section 4).
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <array>
#include <utility>
#include <vector>


namespace ballcloth::widgets {
class VtkThreadHost;
}

namespace ballcloth::gui {

class UiStallMeter : public QObject {
  Q_OBJECT

 public:
  static constexpr int kTickMs = 5;

  // What the program is doing, for the largest lateness of each: starting up (until the first
  // hand is connected), connected with no run, running (a run starting or going), stopping (a run
  // or the emergency stop ending, a disconnect, the window closing).
  enum class Phase { kStartUp, kConnected, kRunning, kStopping };
  static constexpr int kPhases = 4;
  void setPhase(Phase phase) { phase_ = phase; }
  // The operator's action under way (BenchActions), empty for none: its largest lateness is
  // reported too.
  void setAction(const QString& name) { action_ = name; }
  // The largest lateness seen in phase (0 when it was never entered).
  double maxStallMs(Phase phase) const { return phaseMaxMs_[static_cast<int>(phase)]; }

  explicit UiStallMeter(QObject* parent = nullptr);

  // Counts the frames the view swaps and records their render times.
  void attach(widgets::VtkThreadHost* view);
  void start();

  static constexpr double kStallLimitMs = 50.0;

  double maxStallMs() const { return maxStallMs_; }
  // Seconds after start() of the worst stall, and how many ticks came later than kStallLimitMs.
  double maxStallAtS() const { return maxStallAtS_; }
  int stallsOverLimit() const { return stallsOverLimit_; }
  double fps() const;
  // p in 0..100 of the recorded frame render times, ms (0 with no frames).
  double frameMsPercentile(double p) const;
  int frames() const { return static_cast<int>(frameMs_.size()); }
  QString report() const;

 private:
  void tick();

  QTimer timer_;
  QElapsedTimer clock_;
  qint64 lastTickNs_ = 0;
  double maxStallMs_ = 0.0;
  double maxStallAtS_ = 0.0;
  int stallsOverLimit_ = 0;
  std::vector<double> stallMs_;
  Phase phase_ = Phase::kStartUp;
  Phase tickPhase_ = Phase::kStartUp;  // the phase at the last tick
  QString action_;
  QString tickAction_;
  std::vector<std::pair<QString, double>> actionMaxMs_;  // in the order first seen
  std::array<double, kPhases> phaseMaxMs_{};
  std::vector<double> frameMs_;
  qint64 firstFrameNs_ = -1;
  qint64 lastFrameNs_ = -1;
};

}  // namespace ballcloth::gui
