// The MJCF text of the physics bench, generated from the model's geometry (model::Params a, A, R,
// z3, M, g) and the PhysicsSettings. MuJoCo 2.2.2 has no cloth that can go slack (its composite
// grid and cloth keep every edge at its length) and no API to build a model in code, so the cloth
// is spelled out here. In MuJoCo's SI units (m, kg, s); the base frame Σ of docs/model.md is the
// world frame (anchor-triangle centroid at the origin, z up).
//
//   - every lattice node but the corners is a particle body with three world-aligned slide joints
//     (damping: air drag; armature: inertia without weight) and a small sphere of radius
//     kParticleRadiusMm that collides with the ball only; the cloth's mass is shared by all nodes;
//   - every member is a spatial tendon between two node sites, limited="true" range="0 L0":
//     it cannot stretch beyond its flat length L0, but goes slack when shorter, so the cloth
//     wrinkles instead of pushing;
//   - the corners are sites on three mocap bodies, the fingertips, at the anchors
//     x_i = (., ., z_i) of docs/model.md section 1 (z3 fixed);
//   - the ball is a free body, a sphere of radius R - kParticleRadiusMm (so the nodes' centres,
//     the cloth's mid-surface, touch it at R), mass M, inertia ballInertiaFactor M R^2;
//   - contacts have condim 4 (sliding and torsional friction) on elliptic cones; the solver is CG
//     with a sparse Jacobian, the integrator semi-implicit Euler.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "device/simulation/cloth_lattice.h"
#include "device/simulation/physics_settings.h"
#include "model/params.h"

namespace ballcloth::device {

// Radius of a node's collision sphere, mm; the ball's sphere is this much smaller than R.
inline constexpr double kParticleRadiusMm = 1.0;

// Names in the model: body "node<k>" with site "node<k>" for lattice node k (not a corner), body
// "fingertip<i>" with site "corner<i>" for i = 1, 2, 3, body "ball" with its free joint "ball", and
// tendon "member<m>" for lattice member m, in the lattice's order.
std::string physicsNodeName(int node);
std::string physicsFingertipName(int i);  // i = 0, 1, 2 for fingertip 1, 2, 3
std::string physicsCornerSiteName(int i);
std::string physicsMemberName(int member);
inline constexpr const char* kPhysicsBallName = "ball";

// The constraint rows one ball-node contact takes (condim 4 on an elliptic cone).
inline constexpr int kPhysicsRowsPerContact = 4;

struct PhysicsModelStart {
  std::vector<Eigen::Vector3d> nodesMm;  // base frame, one per lattice node (corners ignored)
  Eigen::Vector3d ballCentreMm{0, 0, 0};
  Eigen::Vector2d fingertipsMm{0, 0};  // z1, z2; z3 is p.z3
};

// The model text; the start gives the bodies' reference positions (qpos0). Expects valid params
// and settings (validate() them first) and a start with one position per lattice node.
std::string physicsModelXml(const model::Params& p, const PhysicsSettings& s,
                            const ClothLattice& lattice, const PhysicsModelStart& start);

}  // namespace ballcloth::device
