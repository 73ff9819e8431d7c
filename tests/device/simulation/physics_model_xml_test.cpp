#include "device/simulation/physics_model_xml.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <string>

#include "device/simulation/cloth_drape.h"
#include "model/equilibrium_solver.h"

namespace ballcloth::device {
namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

// Compiles the text as MuJoCo would (through its VFS); error holds MuJoCo's complaint.
ModelPtr compile(const std::string& xml, std::string& error) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), "m.xml", static_cast<int>(xml.size())), 0);
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "m.xml")], xml.data(), xml.size());
  char buffer[1000] = "";
  ModelPtr m(mj_loadXML("m.xml", vfs.get(), buffer, sizeof buffer));
  mj_deleteVFS(vfs.get());
  error = buffer;
  return m;
}

struct Generated {
  model::Params p;
  PhysicsSettings s;
  ClothLattice lattice{150.0, 6, 3};
  PhysicsModelStart start;
  std::string xml;

  Generated() {
    s.latticeDivisions = 6;
    s.memberShells = 3;
    const model::Equilibrium eq = model::EquilibriumSolver(p).solve({5.0, -3.0});
    start.nodesMm = drapeCloth(lattice, p, eq);
    start.ballCentreMm = eq.xG;
    start.fingertipsMm = {5.0, -3.0};
    xml = physicsModelXml(p, s, lattice, start);
  }
};

TEST(PhysicsModelXml, MuJoCoCompilesTheCloththeBallAndTheFingertips) {
  const Generated g;
  std::string error;
  const ModelPtr m = compile(g.xml, error);
  ASSERT_TRUE(m) << error;
  const int nodes = static_cast<int>(g.lattice.nodes().size());
  EXPECT_EQ(m->nbody, 1 + 3 + 1 + nodes - 3);  // world, fingertips, ball, free nodes
  EXPECT_EQ(m->nmocap, 3);
  EXPECT_EQ(m->nv, 6 + 3 * (nodes - 3));
  EXPECT_EQ(m->ntendon, static_cast<int>(g.lattice.members().size()));
  // Every member is limited to its flat length and free to go slack.
  for (int t = 0; t < m->ntendon; ++t) {
    EXPECT_TRUE(m->tendon_limited[t]);
    EXPECT_EQ(m->tendon_range[2 * t], 0.0);
    EXPECT_NEAR(m->tendon_range[2 * t + 1], g.lattice.members()[t].restLengthMm / 1000.0, 1e-15);
  }
  // The ball: mass M, inertia 0.4 M R^2 (36 kg mm^2 at 0.1 kg and 30 mm), radius R less a node's.
  const int ball = mj_name2id(m.get(), mjOBJ_BODY, kPhysicsBallName);
  ASSERT_GE(ball, 0);
  EXPECT_DOUBLE_EQ(m->body_mass[ball], 0.1);
  EXPECT_NEAR(m->body_inertia[3 * ball], 36e-6, 1e-15);
  const int geom = m->body_geomadr[ball];
  EXPECT_NEAR(m->geom_size[3 * geom], (30.0 - kParticleRadiusMm) / 1000.0, 1e-15);
  EXPECT_EQ(m->geom_condim[geom], 4);
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * geom], 0.24);
  EXPECT_NEAR(m->geom_friction[3 * geom + 1], g.s.torsionalFrictionMm / 1000.0, 1e-15);
  // The cloth's mass is shared by its nodes; the fingertips carry the corners'.
  double clothKg = 0.0;
  for (int b = 0; b < m->nbody; ++b) {
    if (b != ball && m->body_mocapid[b] < 0) clothKg += m->body_mass[b];
  }
  EXPECT_NEAR(clothKg, g.s.clothMassKg * (nodes - 3) / nodes, 1e-12);
  // The fingertips sit on the anchors.
  for (int i = 0; i < 3; ++i) {
    const int tip = mj_name2id(m.get(), mjOBJ_BODY, physicsFingertipName(i).c_str());
    ASSERT_GE(tip, 0);
    const Eigen::Vector3d x = model::anchorBase(g.p, i, g.start.fingertipsMm) / 1000.0;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m->body_pos[3 * tip + c], x[c], 1e-15);
  }
  EXPECT_DOUBLE_EQ(m->opt.timestep, g.s.timestepS);
  EXPECT_EQ(m->opt.iterations, g.s.solverIterations);
  EXPECT_EQ(m->opt.solver, mjSOL_CG);
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
}

TEST(PhysicsModelXml, NoRowsCanRunOut) {
  const Generated g;
  std::string error;
  const ModelPtr m = compile(g.xml, error);
  ASSERT_TRUE(m) << error;
  const int nodes = static_cast<int>(g.lattice.nodes().size());
  // Every member's limit and a contact of every node at once.
  EXPECT_GE(m->njmax, m->ntendon + kPhysicsRowsPerContact * nodes);
  EXPECT_GE(m->nconmax, nodes);
}

TEST(PhysicsModelXml, TheDrapeStartsTheClothTautOrSlackAndOutsideTheBall) {
  const Generated g;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(
        (g.start.nodesMm[g.lattice.corners()[i]] - model::anchorBase(g.p, i, g.start.fingertipsMm))
            .norm(),
        0.0, 1e-9);
  }
  double worst = 0.0;
  for (const ClothMember& member : g.lattice.members()) {
    const double length = (g.start.nodesMm[member.to] - g.start.nodesMm[member.from]).norm();
    worst = std::max(worst, length / member.restLengthMm - 1.0);
  }
  EXPECT_LT(worst, 0.01) << "no member starts stretched by more than 1 %";
  for (const Eigen::Vector3d& node : g.start.nodesMm) {
    EXPECT_GE((node - g.start.ballCentreMm).norm(), g.p.R - 1e-9);
  }
}

}  // namespace
}  // namespace ballcloth::device
