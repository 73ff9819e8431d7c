#include "widgets/panels/run_control.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QVBoxLayout>

namespace ballcloth::widgets {

RunControl::RunControl(QWidget* parent) : QWidget(parent) {
  start_ = new QPushButton(this);
  start_->setObjectName(QStringLiteral("startButton"));
  stop_ = new QPushButton(this);
  stop_->setObjectName(QStringLiteral("stopButton"));
  torque_ = new QPushButton(this);
  torque_->setCheckable(true);
  torque_->setObjectName(QStringLiteral("torqueButton"));
  estop_ = new QPushButton(this);
  estop_->setObjectName(QStringLiteral("emergencyStopButton"));
  estop_->setMinimumHeight(40);
  estop_->setStyleSheet(QStringLiteral(
      "QPushButton { background: #c62828; color: white; font-weight: bold; border-radius: 4px;"
      " padding: 6px 12px; } QPushButton:pressed { background: #8e0000; }"));
  clear_ = new QPushButton(this);
  clear_->setObjectName(QStringLiteral("clearEmergencyButton"));
  torqueLabel_ = new QLabel(this);
  torqueLabel_->setObjectName(QStringLiteral("torqueState"));

  // Esc reaches the stop from anywhere in the application, also from a floating dock.
  escape_ = new QShortcut(QKeySequence(Qt::Key_Escape), this);
  escape_->setContext(Qt::ApplicationShortcut);
  connect(escape_, &QShortcut::activated, estop_, &QPushButton::click);

  connect(start_, &QPushButton::clicked, this, &RunControl::startRequested);
  connect(stop_, &QPushButton::clicked, this, &RunControl::stopRequested);
  connect(estop_, &QPushButton::clicked, this, &RunControl::emergencyStopRequested);
  connect(clear_, &QPushButton::clicked, this, &RunControl::clearEmergencyStopRequested);
  connect(torque_, &QPushButton::clicked, this, &RunControl::torqueRequested);

  // Three short rows: this sits above the scrolling tabs and must fit a 640 px high screen.
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(stop_);
  buttons->addWidget(torque_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(4);
  layout->addWidget(estop_);
  layout->addLayout(buttons);
  auto* state = new QHBoxLayout;
  state->addWidget(torqueLabel_, 1);
  state->addWidget(clear_);
  layout->addLayout(state);

  retranslate();
  setState(State{});
}

void RunControl::setState(const State& state) {
  if (state == state_ && initialized_)
    return;  // called at the poll rate: restyling costs a re-polish
  initialized_ = true;
  state_ = state;
  const bool halted = state.emergencyStopped || state.stopPending;
  start_->setEnabled(state.connected && !state.running && !halted);
  stop_->setEnabled(state.connected && state.running && !state.runStopping);
  torque_->setEnabled(state.connected && !halted && !state.torqueRequested);
  torque_->setChecked(state.torqueRequested.value_or(state.torqueOn));
  clear_->setVisible(state.emergencyStopped && !state.stopPending);
  estop_->setEnabled(true);  // never greyed out: pressing it when idle is harmless
  retranslate();
}

QString RunControl::torqueText() const { return torqueLabel_->text(); }

void RunControl::retranslate() {
  start_->setText(tr("Start"));
  start_->setToolTip(tr("Start the selected mode (F5)"));
  stop_->setText(state_.runStopping ? tr("Stopping…") : tr("Stop"));
  stop_->setToolTip(tr("Stop the run and hold the fingertips where they are (Shift+F5)"));
  torque_->setText(state_.torqueRequested.value_or(state_.torqueOn) ? tr("Torque off")
                                                                    : tr("Torque on"));
  estop_->setText(tr("EMERGENCY STOP (Esc)"));
  estop_->setToolTip(tr("Torque off at once. The hand stays stopped until you reset."));
  clear_->setText(tr("Reset stop"));
  QString text;
  const bool alarm = state_.stopPending || state_.emergencyStopped;
  if (state_.stopPending) {
    text = tr("Emergency stop: turning the torque off…");
  } else if (state_.emergencyStopped) {
    text = tr("Emergency stop: torque OFF");
  } else if (state_.replay) {
    text = tr("Replay: no torque to drive");
  } else if (!state_.connected) {
    text = tr("Not connected");
  } else if (state_.torqueRequested) {
    text = *state_.torqueRequested ? tr("Turning the torque on…") : tr("Turning the torque off…");
  } else {
    text = state_.torqueOn ? tr("Torque ON") : tr("Torque off");
  }
  torqueLabel_->setText(text);
  torqueLabel_->setStyleSheet(alarm ? QStringLiteral("color: #c62828; font-weight: bold;")
                                    : QString());
}

void RunControl::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

}  // namespace ballcloth::widgets
