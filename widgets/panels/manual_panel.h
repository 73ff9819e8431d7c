// Manual mode: the operator sets the fingertip heights u = (z1, z2) with sliders or spin boxes and
// sees the static equilibrium (docs/model.md section 3) re-solved as the slider moves. Solving takes
// tens of microseconds, so it runs here on the UI thread, warm-started from the previous answer.
#pragma once

#include <QWidget>
#include <array>
#include <optional>

#include "model/equilibrium.h"
#include "model/equilibrium_solver.h"
#include "model/params.h"

class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace ballcloth::widgets {

class ManualPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ManualPanel(QWidget* parent = nullptr);

  // Replaces the geometry and re-solves at the current input.
  void setParams(const model::Params& p);
  // Half range of each slider, mm (the hand's travel).
  void setTravelMm(double travelMm);

  Eigen::Vector2d input() const { return u_; }
  const model::Equilibrium& equilibrium() const { return eq_; }

  // Moves the controls to u (clamped to the travel) and re-solves; emits as if the operator had.
  void setInput(const Eigen::Vector2d& u);

  // The slider and spin box for z1 (i = 0) and z2 (i = 1), for tests and keyboard focus.
  QSlider* slider(int i) const { return rows_[static_cast<std::size_t>(i)].slider; }
  QDoubleSpinBox* spinBox(int i) const { return rows_[static_cast<std::size_t>(i)].spin; }

 signals:
  void inputChanged(const Eigen::Vector2d& u);
  void equilibriumChanged(const ballcloth::model::Equilibrium& eq);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  struct Row {
    QLabel* name = nullptr;
    QSlider* slider = nullptr;
    QDoubleSpinBox* spin = nullptr;
  };

  void setComponent(int i, double zMm);
  void solve();
  void showResult();
  void retranslate();

  std::array<Row, 2> rows_;
  QLabel* xcLabel_ = nullptr;
  QLabel* zgLabel_ = nullptr;
  QLabel* statusLabel_ = nullptr;
  QLabel* hintLabel_ = nullptr;

  model::EquilibriumSolver solver_{model::Params{}};
  model::Equilibrium eq_;
  std::optional<model::Equilibrium> lastOk_;  // warm start for the next solve
  Eigen::Vector2d u_{0, 0};
  double travelMm_ = 20.0;
  bool updating_ = false;  // set while the controls are moved from code
};

}  // namespace ballcloth::widgets
