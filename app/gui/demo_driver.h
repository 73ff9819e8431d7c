// What --quit-after, --screenshot and --bench do around the main window, for demos, the README's
// screenshot and the frame-time figures: after quitAfterS seconds it saves the whole window as PNG,
// closes the window (with --bench, after the operator's actions of BenchActions), and once it has
// closed (its hand disconnected) prints the UI-stall and
// frame-time report, with the largest lateness of each phase, and emits finished() (main() quits
// the application on it). Without --quit-after it only measures, when --bench asks for it.
#pragma once

#include <QObject>
#include <QString>
#include <memory>

#include "app/gui/bench_actions.h"
#include "app/gui/gui_options.h"
#include "app/gui/ui_stall_meter.h"

namespace ballcloth::gui {

class MainWindow;

class DemoDriver : public QObject {
  Q_OBJECT

 public:
  // window must outlive the driver.
  DemoDriver(GuiOptions  options, MainWindow& window, QObject* parent = nullptr);

  // Starts the stall meter (--bench) and the quit timer (--quit-after).
  void start();

  // Why the last screenshot could not be written; empty when it was (or none was asked for).
  const QString& screenshotError() const { return screenshotError_; }
  const UiStallMeter& meter() const { return meter_; }

 signals:
  void finished();

 private:
  void finish();

  GuiOptions options_;
  MainWindow& window_;
  UiStallMeter meter_;
  QString screenshotError_;
  bool closing_ = false;
  bool actionsDone_ = false;
  std::unique_ptr<BenchActions> actions_;
};

}  // namespace ballcloth::gui
