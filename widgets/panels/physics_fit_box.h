// The physics bench's own linear map Xc = k B u (docs/model.md section 4, "The physics bench"): k
// and B fitted to where the MuJoCo ball comes to rest over a grid of fingertip inputs
// (device::fitPhysicsLinearMap). Offered only while the simulated hand runs a physics bench
// (setAvailable()). Settling takes long, so the operator asks for it (Fit on the physics bench),
// chooses a coarse grid or the bench grid, watches a determinate progress bar and may cancel. The
// box only shows and asks; the app's PhysicsFitService fits and reports back through show...().
// The result sits beside the model's map: the planner keeps the model's. A physics bench is a
// model, not data, and the box says so.
#pragma once

#include <QGroupBox>
#include <optional>

#include "model/linear_map.h"
#include "model/params.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace ballcloth::widgets {

class PhysicsFitBox : public QGroupBox {
  Q_OBJECT

 public:
  explicit PhysicsFitBox(QWidget* parent = nullptr);

  // The grid the operator chose: coarse (step 10 mm, 25 inputs) or the bench's (step 4 mm, 121).
  model::Grid grid() const;
  bool available() const { return available_; }
  bool fitting() const { return fitting_; }
  // The last fit that succeeded; empty until one does.
  const std::optional<model::LinearFit>& fit() const { return fit_; }

 public slots:
  // A physics bench is connected (or no longer is: a fit asked for stays until it ends).
  void setAvailable(bool available);
  void showFitStarted();
  void showFitProgress(int solved, int total);
  void showFitFinished(const ballcloth::model::LinearFit& fit);
  // The Fit and Cancel buttons.
  void requestFit();
  void cancelFit();

 signals:
  void fitRequested(const ballcloth::model::Grid& g);
  void fitCancelRequested();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void refresh();
  void retranslate();

  QLabel* note_ = nullptr;
  QComboBox* grid_ = nullptr;
  QPushButton* fitButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QLabel* result_ = nullptr;
  QLabel* status_ = nullptr;
  bool available_ = false;
  bool fitting_ = false;
  bool cancelRequested_ = false;
  std::optional<model::LinearFit> fit_;
  std::optional<model::LinearFit> lastFailure_;  // the last fit that failed or was cancelled
};

}  // namespace ballcloth::widgets
