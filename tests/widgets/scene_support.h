// Shared set-up of the widget tests: solved equilibria of the bench parameters.
#pragma once

#include <Eigen/Core>
#include <QPointF>

class QWidget;

#include "model/equilibrium.h"
#include "model/params.h"

namespace ballcloth::widgets::testing {

model::Params benchParams();
// Solves the equilibrium for u; fails the calling test (ADD_FAILURE) if the solver finds none.
model::Equilibrium solvedEquilibrium(const Eigen::Vector2d& u);
// A left-button drag from -> to in `steps` moves, sent straight to the widget as Qt events.
void dragLeft(QWidget* widget, const QPointF& from, const QPointF& to, int steps);

}  // namespace ballcloth::widgets::testing
