// The Experiments tab: the spin-rate sweep after the paper's Fig. 12 (device/run/sweep_plan.h), as
// ballcloth-cli sweep runs it, on the simulated bench. The operator gives the target rates (12 over
// the paper's range by default), repeats, f, cycles, the closed loop (off, on, both) and the bench
// preset; Start asks for the sweep (startRequested), Cancel asks to stop it (cancelRequested). The
// panel shows what it is told: the progress ("run k of n"), a status line, the output folder (with
// Open folder) and the two figures (radius and spin) drawn by device/run/sweep_plot.h, each scaled
// to the panel's width. The runs themselves are the app's (app/gui/sweep_service.h).
#pragma once

#include <QImage>
#include <QString>
#include <QWidget>
#include <optional>
#include <string>

#include "device/run/sweep_plan.h"
#include "device/run/sweep_plot.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace ballcloth::widgets {

// What Start asks for: the sweep and the simulated bench's preset it runs on.
struct SweepStart {
  device::SweepRequest request;
  std::string benchPreset;  // a name of device::benchPresetNames()
};

class SweepPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SweepPanel(QWidget* parent = nullptr);

  // What the inputs describe, or nothing when the target list does not parse or the request is
  // invalid (the status line then names the field and the bad entry).
  std::optional<SweepStart> start();
  void setTargets(const QString& commaSeparated);
  void setRepeats(int repeats);
  void setCycles(int cycles);
  void setLoops(device::SweepLoops loops);
  void setBenchPreset(const QString& name);

  // Where the sweeps go (each into a new folder under it); shown and editable.
  QString outputFolder() const;
  void setOutputFolder(const QString& folder);
  // The folder of the latest sweep, which Open folder opens (the output folder before any).
  void setLastSweepFolder(const QString& folder);
  QString lastSweepFolder() const { return lastSweep_; }

  // Between Start and the end: Start disabled, Cancel enabled, inputs locked.
  void setRunning(bool running);
  bool running() const { return running_; }
  void setProgress(int done, int total);
  void setStatus(const QString& text);
  QString status() const;
  // The figures of the latest sweep. Null images clear them.
  void setFigures(const QImage& radius, const QImage& spin);

  // The figures' words in the UI's language, and the line that says where the runs came from
  // (a simulated bench is a model, not data).
  device::SweepPlotText plotText() const;
  QString caption(const std::string& benchPreset) const;

  QPushButton* startButton() const { return start_; }
  QPushButton* cancelButton() const { return cancel_; }
  QPushButton* openFolderButton() const { return openFolder_; }
  QProgressBar* progressBar() const { return progress_; }
  // The figures as shown (scaled to the panel's width), for tests and screenshots.
  QImage shownRadius() const;
  QImage shownSpin() const;

 signals:
  void startRequested(const ballcloth::widgets::SweepStart& start);
  void cancelRequested();

 protected:
  void changeEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  void retranslate();
  void showFigures();

  QLineEdit* targets_ = nullptr;
  QSpinBox* repeats_ = nullptr;
  QDoubleSpinBox* f_ = nullptr;
  QSpinBox* cycles_ = nullptr;
  QComboBox* loops_ = nullptr;
  QComboBox* bench_ = nullptr;
  QLineEdit* folder_ = nullptr;
  QLabel* targetsLabel_ = nullptr;
  QLabel* repeatsLabel_ = nullptr;
  QLabel* fLabel_ = nullptr;
  QLabel* cyclesLabel_ = nullptr;
  QLabel* loopsLabel_ = nullptr;
  QLabel* benchLabel_ = nullptr;
  QLabel* folderLabel_ = nullptr;
  QLabel* note_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* openFolder_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* radiusPlot_ = nullptr;
  QLabel* spinPlot_ = nullptr;
  QImage radius_;
  QImage spin_;
  QString lastSweep_;
  bool running_ = false;
  int done_ = 0;
  int total_ = 0;
};

}  // namespace ballcloth::widgets
