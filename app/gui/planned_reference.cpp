#include "app/gui/planned_reference.h"

#include <cmath>

namespace ballcloth::gui {
namespace {

// Cycles of f drawn for a Lissajous figure with no period: enough to show its shape.
constexpr double kOpenOrbitCycles = 10.0;

}  // namespace

std::vector<Eigen::Vector2d> plannedReference(const model::Orbit& orbit, int points) {
  std::vector<Eigen::Vector2d> out;
  if (points < 1 || model::validate(orbit)) {
    return out;
  }
  const double period = orbit.periodS();
  const double spanS = std::isfinite(period) ? period : kOpenOrbitCycles / orbit.fHz;
  out.reserve(static_cast<std::size_t>(points) + 1);
  for (int i = 0; i <= points; ++i) {
    out.push_back(orbit.at(spanS * i / points));
  }
  return out;
}

}  // namespace ballcloth::gui
