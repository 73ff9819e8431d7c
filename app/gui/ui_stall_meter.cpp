#include "app/gui/ui_stall_meter.h"

#include <algorithm>
#include <cmath>

#include "widgets/view3d/vtk_thread_host.h"

namespace ballcloth::gui {
namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(v.size() - 1);
  return v[static_cast<std::size_t>(std::lround(rank))];
}

}  // namespace

UiStallMeter::UiStallMeter(QObject* parent) : QObject(parent) {
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(kTickMs);
  connect(&timer_, &QTimer::timeout, this, &UiStallMeter::tick);
}

void UiStallMeter::attach(widgets::VtkThreadHost* view) {
  connect(view, &widgets::VtkThreadHost::frameShown, this, [this, view] {
    const qint64 now = clock_.isValid() ? clock_.nsecsElapsed() : 0;
    if (firstFrameNs_ < 0) firstFrameNs_ = now;
    lastFrameNs_ = now;
    frameMs_.push_back(view->lastFrameMs());
  });
}

void UiStallMeter::start() {
  clock_.start();
  lastTickNs_ = 0;
  timer_.start();
}

void UiStallMeter::tick() {
  const qint64 now = clock_.nsecsElapsed();
  const double lateMs = static_cast<double>(now - lastTickNs_) / 1e6 - kTickMs;
  lastTickNs_ = now;
  stallMs_.push_back(std::max(0.0, lateMs));
  // A late tick was held up by what ran since the one before, in the phase that was on then.
  double& phaseMax = phaseMaxMs_[static_cast<int>(tickPhase_)];
  phaseMax = std::max(phaseMax, lateMs);
  tickPhase_ = phase_;
  if (!tickAction_.isEmpty()) {
    auto it = std::find_if(actionMaxMs_.begin(), actionMaxMs_.end(),
                           [&](const auto& a) { return a.first == tickAction_; });
    if (it == actionMaxMs_.end()) it = actionMaxMs_.insert(actionMaxMs_.end(), {tickAction_, 0.0});
    it->second = std::max(it->second, lateMs);
  }
  tickAction_ = action_;
  if (lateMs > kStallLimitMs) ++stallsOverLimit_;
  if (lateMs > maxStallMs_) {
    maxStallMs_ = lateMs;
    maxStallAtS_ = static_cast<double>(now) / 1e9;
  }
}

double UiStallMeter::fps() const {
  if (frameMs_.size() < 2 || lastFrameNs_ <= firstFrameNs_) return 0.0;
  return static_cast<double>(frameMs_.size() - 1) / (static_cast<double>(lastFrameNs_ - firstFrameNs_) / 1e9);
}

double UiStallMeter::frameMsPercentile(double p) const { return percentile(frameMs_, p); }

QString UiStallMeter::report() const {
  return QStringLiteral(
             "bench: frames %1, fps %2, 3-D frame ms p50 %3 p95 %4 p99 %5 max %6; "
             "UI-thread timer lateness ms p50 %7 p99 %8 max %9 (at %10 s), %11 over %12 ms")
             .arg(frames())
             .arg(fps(), 0, 'f', 1)
             .arg(frameMsPercentile(50), 0, 'f', 1)
             .arg(frameMsPercentile(95), 0, 'f', 1)
             .arg(frameMsPercentile(99), 0, 'f', 1)
             .arg(frameMsPercentile(100), 0, 'f', 1)
             .arg(percentile(stallMs_, 50), 0, 'f', 1)
             .arg(percentile(stallMs_, 99), 0, 'f', 1)
             .arg(maxStallMs_, 0, 'f', 1)
             .arg(maxStallAtS_, 0, 'f', 2)
             .arg(stallsOverLimit_)
             .arg(kStallLimitMs, 0, 'f', 0) +
         QStringLiteral(
             "; largest lateness ms by phase: start-up %1, connected %2, running %3, "
             "stopping %4")
             .arg(maxStallMs(Phase::kStartUp), 0, 'f', 1)
             .arg(maxStallMs(Phase::kConnected), 0, 'f', 1)
             .arg(maxStallMs(Phase::kRunning), 0, 'f', 1)
             .arg(maxStallMs(Phase::kStopping), 0, 'f', 1) +
         [this] {
           QString actions;
           for (const auto& [name, ms] : actionMaxMs_) {
             actions +=
                 (actions.isEmpty() ? QStringLiteral("; by action: ") : QStringLiteral(", ")) +
                 QStringLiteral("%1 %2").arg(name).arg(ms, 0, 'f', 1);
           }
           return actions;
         }();
}

}  // namespace ballcloth::gui
