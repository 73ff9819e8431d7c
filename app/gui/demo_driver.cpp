#include "app/gui/demo_driver.h"

#include <QTimer>
#include <cstdio>
#include <utility>

#include "app/gui/bench_actions.h"
#include "app/gui/hand_controller.h"
#include "app/gui/main_window.h"
#include "widgets/view3d/cloth_view.h"

namespace ballcloth::gui {

DemoDriver::DemoDriver(GuiOptions options, MainWindow& window, QObject* parent)
    : QObject(parent), options_(std::move(options)), window_(window) {}

void DemoDriver::start() {
  if (options_.bench) {
    meter_.attach(window_.clothView());
    HandController& c = window_.controller();
    const auto phase = [this, &c] {
      using Phase = UiStallMeter::Phase;
      if (closing_ || c.stopPending() || c.isDisconnecting() ||
          c.runPhase() == HandController::RunPhase::kStopping) {
        meter_.setPhase(Phase::kStopping);
      } else if (c.isRunning()) {
        meter_.setPhase(Phase::kRunning);
      } else if (c.isConnected()) {
        meter_.setPhase(Phase::kConnected);
      }  // else: still starting up, or between hands
    };
    connect(&c, &HandController::requestsChanged, this, phase);
    connect(&c, &HandController::connected, this, phase);
    meter_.start();
  }
  if (options_.quitAfterS) {
    QTimer::singleShot(static_cast<int>(*options_.quitAfterS * 1000.0), this, &DemoDriver::finish);
  }
}

void DemoDriver::finish() {
  if (options_.bench && !actionsDone_) {
    // The operator's actions first, then the quit.
    actions_ = std::make_unique<BenchActions>(window_, meter_);
    connect(actions_.get(), &BenchActions::finished, this, [this] {
      actionsDone_ = true;
      finish();
    });
    actions_->start();
    return;
  }
  if (!options_.screenshotPath.empty()) {
    const QString path = QString::fromStdString(options_.screenshotPath);
    // The whole window as it is on screen, just before it closes.
    if (!window_.grab().save(path)) {
      screenshotError_ = tr("could not write the screenshot %1").arg(path);
      std::fprintf(stderr, "ballcloth: %s\n", qPrintable(screenshotError_));
    }
  }
  closing_ = true;
  if (options_.bench) {
    meter_.setPhase(UiStallMeter::Phase::kStopping);
    meter_.setAction(QStringLiteral("quit"));
  }
  // The window closes once its hand is disconnected; the meter goes on measuring until then.
  connect(&window_, &MainWindow::closed, this, [this] {
    if (options_.bench) std::printf("%s\n", qPrintable(meter_.report()));
    emit finished();
  });
  window_.close();
}

}  // namespace ballcloth::gui
