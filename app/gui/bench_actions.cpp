#include "app/gui/bench_actions.h"

#include <QAction>
#include <QDateTime>
#include <QElapsedTimer>
#include <QPushButton>
#include <QTimer>
#include <cstdio>
#include <memory>

#include "app/gui/hand_controller.h"
#include "app/gui/main_menus.h"
#include "app/gui/main_window.h"
#include "app/gui/ui_stall_meter.h"
#include "widgets/panels/connection_panel.h"
#include "widgets/panels/run_control.h"

namespace ballcloth::gui {
namespace {

constexpr int kActionTimeoutMs = 20000;
constexpr int kSettleMs = 500;  // between actions: the plots and the view catch up

}  // namespace

BenchActions::BenchActions(MainWindow& window, UiStallMeter& meter, QObject* parent)
    : QObject(parent), window_(window), meter_(meter) {
  HandController& c = window_.controller();
  widgets::RunControl* run = window_.runControl();
  using Phase = HandController::RunPhase;
  actions_ = {
      {QStringLiteral("stop"), [run] { run->stopButton()->click(); },
       [&c] { return !c.isRunning(); }},
      {QStringLiteral("start"), [run] { run->startButton()->click(); },
       [&c] { return c.runPhase() == Phase::kRunning || !c.isRunning(); }},
      {QStringLiteral("e-stop"),
       [run] {
         // Through the event queue, as the Esc key's shortcut arrives, and then what it does.
         std::printf(
             "bench: e-stop key at %s\n",
             qPrintable(QDateTime::currentDateTimeUtc().toString(QStringLiteral("HH:mm:ss.zzz"))));
         std::fflush(stdout);
         QMetaObject::invokeMethod(
             run, [run] { run->emergencyStopButton()->click(); }, Qt::QueuedConnection);
       },
       [&c] { return c.status().emergencyStopped && !c.stopPending() && !c.isRunning(); }},
      {QStringLiteral("reset"),
       [run] { run->findChild<QPushButton*>(QStringLiteral("clearEmergencyButton"))->click(); },
       [&c] { return !c.status().emergencyStopped; }},
      {QStringLiteral("torque"),
       [run] { run->findChild<QPushButton*>(QStringLiteral("torqueButton"))->click(); },
       [&c] { return !c.torquePending(); }},
      {QStringLiteral("disconnect"), [this] { window_.menus().actions().disconnect->trigger(); },
       [&c] { return !c.isConnected() && !c.isDisconnecting(); }},
      {QStringLiteral("connect"),
       [this] {
         window_.connectionPanel()
             ->findChild<QPushButton*>(QStringLiteral("connectButton"))
             ->click();
       },
       [&c] { return c.isConnected(); }},
  };
}

void BenchActions::start() {
  at_ = 0;
  next();
}

void BenchActions::next() {
  if (at_ >= actions_.size()) {
    meter_.setAction({});
    emit finished();
    return;
  }
  const Action& a = actions_[at_];
  meter_.setAction(a.name);
  a.act();
  auto clock = std::make_shared<QElapsedTimer>();
  clock->start();
  auto* poll = new QTimer(this);
  poll->setInterval(5);
  connect(poll, &QTimer::timeout, this, [this, poll, clock] {
    const Action& a = actions_[at_];
    const bool timedOut = clock->elapsed() > kActionTimeoutMs;
    if (!a.done() && !timedOut) return;
    poll->deleteLater();
    if (timedOut) std::printf("bench: %s did not finish\n", qPrintable(a.name));
    std::printf("bench: %s answered after %lld ms\n", qPrintable(a.name),
                static_cast<long long>(clock->elapsed()));
    ++at_;
    QTimer::singleShot(kSettleMs, this, &BenchActions::next);
  });
  poll->start();
}

}  // namespace ballcloth::gui
