// Runs the Experiments tab's spin-rate sweep (widgets/panels/sweep_panel.h) as ballcloth-cli sweep
// in a child process (QProcess), so the GUI's sweep is the CLI's to the byte: the same runs in the
// same child processes, the same sweep.csv and figure files. The UI thread never waits: progress
// comes from the CLI's "run k of n" lines on stderr as they arrive; cancel() sends SIGTERM, on
// which the CLI stops its runs and keeps the finished ones (exit status 130). When the process
// ends, a background task reads sweep.csv and draws the two figures again with the GUI's words
// (device/run/sweep_plot.h, the same code the CLI draws with) for the panel; nothing the CLI wrote
// is touched.
#pragma once

#include <QImage>
#include <QObject>
#include <QProcess>
#include <QString>
#include <functional>
#include <memory>
#include <vector>

#include "device/run/sweep_plan.h"
#include "device/run/sweep_plot.h"
#include "device/run/sweep_table.h"
#include "model/params.h"
#include "widgets/common/background_tasks.h"

namespace ballcloth::widgets {
class SweepPanel;
struct SweepStart;
}  // namespace ballcloth::widgets

namespace ballcloth::gui {

struct SweepLaunch {
  device::SweepRequest request;
  std::string benchPreset = "ideal";
  model::Params params;  // the planner's geometry (--a, --A, --R)
  QString dir;           // the sweep's folder (made here)
  double timeScale = 0.0;
  int parallel = 0;  // 0: the CLI's default, one process per core
  device::SweepPlotText text;  // the figures' words for the panel
  QString caption;
};

struct SweepOutcome {
  int runsPlanned = 0;
  std::vector<device::SweepRow> rows;  // sweep.csv as the sweep left it
  bool cancelled = false;
  // Why the sweep stopped, in the UI's language (a failed run worded from the sweep's data,
  // DeviceText::sweepFailure); the CLI's English only for what it reports as text alone. Empty on
  // success.
  QString error;
  QString dir;
  QImage radius;  // drawn for the panel; null when there was nothing to draw
  QImage spin;
};

class SweepService : public QObject {
  Q_OBJECT

 public:
  // cli: the ballcloth-cli program; empty: defaultCliPath().
  explicit SweepService(QString cli = {}, QObject* parent = nullptr);
  ~SweepService() override;

  // ballcloth-cli next to this program (as installed), else in the build tree's app/cli beside
  // app/gui.
  static QString defaultCliPath();
  QString cliPath() const { return cli_; }

  bool running() const { return process_ != nullptr || drawing_; }
  // Starts the sweep; returns a translated error (nothing started) or empty. Ignored while running.
  QString start(const SweepLaunch& launch);
  // Asks the CLI to stop; finished() follows with the rows of the runs that finished.
  void cancel();

  // The arguments start() gives ballcloth-cli, for tests and the log.
  static QStringList arguments(const SweepLaunch& launch);

 signals:
  void progress(int done, int total);
  void finished(const ballcloth::gui::SweepOutcome& outcome);

 private:
  void readProgress();
  void processEnded(int exitCode, QProcess::ExitStatus status);

  QString cli_;
  std::unique_ptr<QProcess> process_;
  SweepLaunch launch_;
  QByteArray errBuffer_;
  QByteArray errTail_;  // the last lines of stderr, for the error message
  int done_ = 0;
  int total_ = 0;
  bool cancelled_ = false;
  bool drawing_ = false;
  // Last: its destructor joins the drawing task before the members above go.
  widgets::BackgroundTasks tasks_;
};

// The panel's Start and Cancel drive the service, and the panel shows its progress, status and
// figures. launchFor: what to run for the panel's Start (the planner's geometry, a fresh folder
// under the panel's output folder); the request, the bench preset, the figures' words and the
// caption are filled in from the panel after it.
void connectSweepService(SweepService& service, widgets::SweepPanel& panel,
                         std::function<SweepLaunch(const widgets::SweepStart&)> launchFor);

}  // namespace ballcloth::gui
