// The cloth's starting shape for the physics bench: the quasi-static model's equilibrium
// (docs/model.md section 2) spread over the whole lattice, so the physics starts near rest.
//
// The model gives, for each anchor i, a strand from the ball's lowest point: an arc of angle
// gamma_i on the ball in the vertical plane through xG and x_i, then straight to x_i, of length
// l_i = |X_i - Xc|. A flat-cloth point X at distance s from Xc in flat direction theta is placed on
// the strand of that direction, s along it: the strand's vertical plane (azimuth phi about xG) and
// wrap angle gamma are interpolated linearly in theta between the neighbouring anchors' (theta_i,
// phi_i, gamma_i). Each corner lands on its anchor; the map keeps distances along the strands and
// shortens them across (the strands converge on the ball and towards the anchors), so the members
// start taut or slack, never stretched beyond the few tenths of a percent the interpolation costs.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "device/simulation/cloth_lattice.h"
#include "model/equilibrium.h"
#include "model/params.h"

namespace ballcloth::device {

// Base-frame positions (mm) of the lattice's nodes for an ok equilibrium eq of p.
std::vector<Eigen::Vector3d> drapeCloth(const ClothLattice& lattice, const model::Params& p,
                                        const model::Equilibrium& eq);

}  // namespace ballcloth::device
