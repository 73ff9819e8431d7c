#include "device/simulation/physics_model_xml.h"

#include <sstream>

#include "model/equilibrium.h"
#include "model/number_text.h"

namespace ballcloth::device {
namespace {

constexpr double kMPerMm = 1e-3;

// A length in mm as metres, exactly as the double it is.
std::string metres(double mm) { return model::roundTripText(mm * kMPerMm); }
std::string number(double v) { return model::roundTripText(v); }

std::string position(const Eigen::Vector3d& mm) {
  return metres(mm.x()) + " " + metres(mm.y()) + " " + metres(mm.z());
}

}  // namespace

std::string physicsNodeName(int node) { return "node" + std::to_string(node); }
std::string physicsFingertipName(int i) { return "fingertip" + std::to_string(i + 1); }
std::string physicsCornerSiteName(int i) { return "corner" + std::to_string(i + 1); }
std::string physicsMemberName(int member) { return "member" + std::to_string(member); }

std::string physicsModelXml(const model::Params& p, const PhysicsSettings& s,
                            const ClothLattice& lattice, const PhysicsModelStart& start) {
  const int nodes = static_cast<int>(lattice.nodes().size());
  const int members = static_cast<int>(lattice.members().size());
  const double nodeMassKg = s.clothMassKg / nodes;
  const double ballInertia = s.ballInertiaFactor * p.massKg * (p.R * kMPerMm) * (p.R * kMPerMm);
  const std::string solref = number(s.constraintTimeConstantS) + " 1";
  // Full impedance from the first 0.01 mm of violation on.
  const std::string solimp =
      number(s.constraintImpedance) + " " + number(s.constraintImpedance) + " " + number(1e-5);
  // Every member's limit and every node's contact can be active at once: no overflow.
  const int njmax = members + kPhysicsRowsPerContact * nodes + 16;
  const int nconmax = nodes + 8;
  // MuJoCo's own stack guess, 5 (njmax + nv)^2 numbers, is hundreds of MB here; the solver and
  // the factorisations need a few nv^2 and tens of numbers per row.
  const long nv = 3L * nodes + 6;
  const long nstack = 4L * nv * nv + 60L * (njmax + nv) + 200000L;

  std::ostringstream x;
  x << "<mujoco model=\"ballcloth physics bench\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "  <option timestep=\"" << number(s.timestepS) << "\" gravity=\"0 0 " << number(-p.gMPerS2)
    << "\" integrator=\"Euler\" solver=\"CG\" iterations=\"" << s.solverIterations
    << "\" tolerance=\"" << number(s.solverTolerance)
    << "\" cone=\"elliptic\" jacobian=\"sparse\"/>\n"
    << "  <size njmax=\"" << njmax << "\" nconmax=\"" << nconmax << "\" nstack=\"" << nstack
    << "\"/>\n"
    << "  <default>\n"
    << "    <joint type=\"slide\" damping=\"" << number(s.nodeDampingNsPerM) << "\" armature=\""
    << number(s.nodeArmatureKg) << "\"/>\n"
    << "    <geom type=\"sphere\" condim=\"4\" friction=\"" << number(s.slidingFriction) << " "
    << metres(s.torsionalFrictionMm) << " 0\" solref=\"" << solref << "\" solimp=\"" << solimp
    << "\"/>\n"
    << "    <tendon limited=\"true\" solreflimit=\"" << solref << "\" solimplimit=\"" << solimp
    << "\" width=\"0.0005\"/>\n"
    << "  </default>\n"
    << "  <worldbody>\n";
  for (int i = 0; i < 3; ++i) {
    x << "    <body name=\"" << physicsFingertipName(i) << "\" mocap=\"true\" pos=\""
      << position(model::anchorBase(p, i, start.fingertipsMm)) << "\">\n"
      << "      <site name=\"" << physicsCornerSiteName(i) << "\"/>\n"
      << "    </body>\n";
  }
  x << "    <body name=\"" << kPhysicsBallName << "\" pos=\"" << position(start.ballCentreMm)
    << "\">\n"
    << "      <freejoint name=\"" << kPhysicsBallName << "\"/>\n"
    << "      <inertial pos=\"0 0 0\" mass=\"" << number(p.massKg) << "\" diaginertia=\""
    << number(ballInertia) << " " << number(ballInertia) << " " << number(ballInertia) << "\"/>\n"
    << "      <geom size=\"" << metres(p.R - kParticleRadiusMm)
    << "\" contype=\"1\" conaffinity=\"1\"/>\n"
    << "    </body>\n";
  for (int k = 0; k < nodes; ++k) {
    if (lattice.isCorner(k)) continue;
    const std::string name = physicsNodeName(k);
    x << "    <body name=\"" << name << "\" pos=\"" << position(start.nodesMm[k]) << "\">\n"
      << "      <inertial pos=\"0 0 0\" mass=\"" << number(nodeMassKg)
      << "\" diaginertia=\"1e-12 1e-12 1e-12\"/>\n"
      << "      <joint axis=\"1 0 0\"/><joint axis=\"0 1 0\"/><joint axis=\"0 0 1\"/>\n"
      << "      <geom size=\"" << metres(kParticleRadiusMm)
      << "\" contype=\"0\" conaffinity=\"1\"/>\n"
      << "      <site name=\"" << name << "\"/>\n"
      << "    </body>\n";
  }
  x << "  </worldbody>\n"
    << "  <tendon>\n";
  const auto siteOf = [&](int node) {
    for (int i = 0; i < 3; ++i) {
      if (lattice.corners()[i] == node) return physicsCornerSiteName(i);
    }
    return physicsNodeName(node);
  };
  for (int m = 0; m < members; ++m) {
    const ClothMember& member = lattice.members()[m];
    x << "    <spatial name=\"" << physicsMemberName(m) << "\" range=\"0 "
      << metres(member.restLengthMm) << "\"><site site=\"" << siteOf(member.from)
      << "\"/><site site=\"" << siteOf(member.to) << "\"/></spatial>\n";
  }
  x << "  </tendon>\n"
    << "</mujoco>\n";
  return x.str();
}

}  // namespace ballcloth::device
