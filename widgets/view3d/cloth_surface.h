// The triangulated cloth of an equilibrium (docs/model.md sections 1 and 2), built from the model's
// three curves for the 3-D view. Pure VTK data, no rendering.
#pragma once

#include <vtkSmartPointer.h>

#include "model/equilibrium.h"

class vtkPolyData;

namespace ballcloth::widgets {

// The cloth is drawn this far (as a factor of the ball radius) outside the ball so the two
// surfaces do not z-fight.
constexpr double kClothClearance = 1.012;

// Builds the triangulated cloth of an equilibrium. Each model curve i (lowest point -> arc -> anchor
// i) is resampled by arc length to the same number of points; between neighbouring curves i and j
// the surface is the ruled fan P(s, t) = (1 - t) C_i(s) + t C_j(s), which reaches the lowest point at
// s = 0 and the cloth edge between anchors i and j at s = 1. Interpolated points that fall inside
// the ball are pushed out to its surface, so the cloth wraps the ball instead of cutting through it.
// Returns an empty polydata when eq is not ok.
vtkSmartPointer<vtkPolyData> buildClothSurface(const model::Equilibrium& eq, double radiusMm,
                                               int samplesAlong = 48, int samplesAcross = 16);

}  // namespace ballcloth::widgets
