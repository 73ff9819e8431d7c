#include "scene_support.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QWidget>

#include "model/equilibrium_solver.h"

namespace ballcloth::widgets::testing {

model::Params benchParams() { return model::Params{}; }

model::Equilibrium solvedEquilibrium(const Eigen::Vector2d& u) {
  const model::EquilibriumSolver solver(benchParams());
  model::Equilibrium eq = solver.solve(u);
  if (!eq.ok()) ADD_FAILURE() << "no equilibrium at u = " << u.transpose() << ": " << eq.reason;
  return eq;
}

void dragLeft(QWidget* widget, const QPointF& from, const QPointF& to, int steps) {
  QMouseEvent press(QEvent::MouseButtonPress, from, widget->mapToGlobal(from), Qt::LeftButton,
                    Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(widget, &press);
  for (int i = 1; i <= steps; ++i) {
    const QPointF p = from + (to - from) * i / static_cast<double>(steps);
    QMouseEvent move(QEvent::MouseMove, p, widget->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(widget, &move);
  }
  QMouseEvent release(QEvent::MouseButtonRelease, to, widget->mapToGlobal(to), Qt::LeftButton,
                      Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(widget, &release);
}

}  // namespace ballcloth::widgets::testing
