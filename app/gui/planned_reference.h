// The planned reference orbit the 3-D view draws on the cloth before a run: one period of Xcr(t)
// (docs/model.md sections 6 and 7), or, for a Lissajous figure that never repeats, its first
// ten cycles of f.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/orbit.h"

namespace ballcloth::gui {

// points + 1 samples evenly spaced in time from t = 0 to the end of the span, both ends included
// (a closed orbit ends where it starts). Empty for points < 1 or an orbit that validate() refuses.
std::vector<Eigen::Vector2d> plannedReference(const model::Orbit& orbit, int points);

}  // namespace ballcloth::gui
