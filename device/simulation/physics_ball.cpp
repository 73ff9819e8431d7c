#include "device/simulation/physics_ball.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "device/simulation/cloth_drape.h"
#include "device/simulation/mujoco_guard.h"
#include "model/equilibrium_solver.h"
#include "model/number_text.h"

namespace ballcloth::device {
namespace {

using model::numberText;

constexpr double kMmPerM = 1000.0;
constexpr const char* kModelFileName = "ballcloth_physics.xml";

// The guarded calls: plain structs and functions, so a longjmp out of MuJoCo passes no destructor.
struct LoadCall {
  const char* xml;
  int size;
  mjModel* model;
  char error[1000];
};

void loadModel(void* context) {
  auto* c = static_cast<LoadCall*>(context);
  c->model = nullptr;
  c->error[0] = '\0';
  // mjVFS holds 2000 file names of 1000 bytes: about 2 MB, never on the stack.
  auto* vfs = static_cast<mjVFS*>(mju_malloc(sizeof(mjVFS)));
  mj_defaultVFS(vfs);
  if (mj_makeEmptyFileVFS(vfs, kModelFileName, c->size) != 0) {
    std::strncpy(c->error, "could not make the model file in MuJoCo's VFS", sizeof c->error);
  } else {
    const int index = mj_findFileVFS(vfs, kModelFileName);
    std::memcpy(vfs->filedata[index], c->xml, static_cast<std::size_t>(c->size));
    c->model = mj_loadXML(kModelFileName, vfs, c->error, sizeof c->error);
  }
  mj_deleteVFS(vfs);
  mju_free(vfs);
}

struct MakeDataCall {
  const mjModel* model;
  mjData* data;
};

void makeData(void* context) {
  auto* c = static_cast<MakeDataCall*>(context);
  c->data = mj_makeData(c->model);
}

struct StepCall {
  const mjModel* model;
  mjData* data;
};

void stepOnce(void* context) {
  auto* c = static_cast<StepCall*>(context);
  mj_step(c->model, c->data);
}

void forwardOnce(void* context) {
  auto* c = static_cast<StepCall*>(context);
  mj_forward(c->model, c->data);
}

std::string settingText(PhysicsSetting s) {
  const auto& i = info(s);
  return i.name;
}

PhysicsFailure makeFailure(PhysicsFailureKind kind, std::optional<PhysicsSetting> setting,
                           double timeS, std::string message) {
  PhysicsFailure f;
  f.kind = kind;
  f.setting = setting;
  f.timeS = timeS;
  f.message = std::move(message);
  return f;
}

}  // namespace

void PhysicsBall::MjDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void PhysicsBall::MjDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

PhysicsBall::PhysicsBall(const model::Params& params, const PhysicsSettings& settings,
                         ClothLattice lattice)
    : params_(params), settings_(settings), lattice_(std::move(lattice)) {}

PhysicsBall::~PhysicsBall() = default;

PhysicsBallCreation PhysicsBall::create(const model::Params& params,
                                        const PhysicsSettings& settings,
                                        const Eigen::Vector2d& zStartMm,
                                        const SettleCriterion& settle) {
  PhysicsBallCreation out;
  if (auto e = model::validate(params)) {
    out.failure =
        makeFailure(PhysicsFailureKind::kInvalidParams, std::nullopt, 0.0, "physics: " + *e);
    return out;
  }
  if (auto problem = checkPhysicsSettings(settings)) {
    out.failure =
        makeFailure(PhysicsFailureKind::kInvalidSettings, problem->setting, 0.0, text(*problem));
    out.failure.settingsProblem = problem;
    return out;
  }
  if (!zStartMm.allFinite()) {
    out.failure = makeFailure(PhysicsFailureKind::kInvalidStep, std::nullopt, 0.0,
                              "physics: the start heights must be finite");
    return out;
  }
  const model::EquilibriumSolver solver(params);
  const model::Equilibrium eq = solver.solve(zStartMm);
  if (!eq.ok()) {
    out.failure =
        makeFailure(PhysicsFailureKind::kNoStartEquilibrium, std::nullopt, 0.0,
                    "physics: no equilibrium of the quasi-static model to start from at z1 = " +
                        numberText(zStartMm.x()) + " mm, z2 = " + numberText(zStartMm.y()) +
                        " mm: " + eq.reason);
    out.failure.why = eq.why;
    return out;
  }
  ClothLattice lattice(params.A, settings.latticeDivisions, settings.memberShells);
  PhysicsModelStart start;
  start.nodesMm = drapeCloth(lattice, params, eq);
  start.ballCentreMm = eq.xG;
  start.fingertipsMm = zStartMm;
  std::unique_ptr<PhysicsBall> ball(new PhysicsBall(params, settings, std::move(lattice)));
  if (auto f = ball->load(start)) {
    out.failure = *f;
    return out;
  }
  const auto settled = ball->settle(settle);
  if (!settled) {
    out.failure = *ball->failure();
    return out;
  }
  ball->startSettleS_ = *settled;
  // A uniform sphere's orientation changes nothing of the contact: the run starts at Q = 1.
  double* q = ball->d_->qpos + ball->ballQpos_ + 3;
  q[0] = 1.0;
  q[1] = q[2] = q[3] = 0.0;
  for (int i = 3; i < 6; ++i) ball->d_->qvel[ball->ballDof_ + i] = 0.0;
  ball->d_->time = 0.0;
  ball->targetTimeS_ = 0.0;
  ball->accelerationMmPerS2_.setZero();
  ball->saveGood();
  out.ball = std::move(ball);
  return out;
}

std::optional<PhysicsFailure> PhysicsBall::load(const PhysicsModelStart& start) {
  const std::string xml = physicsModelXml(params_, settings_, lattice_, start);
  LoadCall load{xml.c_str(), static_cast<int>(xml.size()), nullptr, {}};
  if (auto e = guardedMujocoCall(&loadModel, &load)) {
    return makeFailure(PhysicsFailureKind::kMujocoError, std::nullopt, 0.0,
                       "physics: MuJoCo failed while loading the model: " + *e);
  }
  if (!load.model) {
    return makeFailure(PhysicsFailureKind::kModelRefused, std::nullopt, 0.0,
                       std::string("physics: MuJoCo refused the generated model: ") + load.error);
  }
  m_.reset(load.model);
  MakeDataCall make{m_.get(), nullptr};
  if (auto e = guardedMujocoCall(&makeData, &make); e || !make.data) {
    return makeFailure(PhysicsFailureKind::kMujocoError, PhysicsSetting::kLatticeDivisions, 0.0,
                       "physics: MuJoCo could not make its data for the model: " +
                           (e ? *e : std::string("out of memory")));
  }
  d_.reset(make.data);

  ballBody_ = mj_name2id(m_.get(), mjOBJ_BODY, kPhysicsBallName);
  const int ballJoint = mj_name2id(m_.get(), mjOBJ_JOINT, kPhysicsBallName);
  ballQpos_ = m_->jnt_qposadr[ballJoint];
  ballDof_ = m_->jnt_dofadr[ballJoint];
  const int n = static_cast<int>(lattice_.nodes().size());
  nodeBody_.assign(static_cast<std::size_t>(n), -1);
  nodeDof_.assign(static_cast<std::size_t>(n), -1);
  nodeQpos_.assign(static_cast<std::size_t>(n), -1);
  for (int k = 0; k < n; ++k) {
    if (lattice_.isCorner(k)) continue;
    const int body = mj_name2id(m_.get(), mjOBJ_BODY, physicsNodeName(k).c_str());
    const int joint = m_->body_jntadr[body];
    nodeBody_[k] = body;
    nodeDof_[k] = m_->jnt_dofadr[joint];
    nodeQpos_[k] = m_->jnt_qposadr[joint];
  }
  for (int i = 0; i < 3; ++i) {
    const int body = mj_name2id(m_.get(), mjOBJ_BODY, physicsFingertipName(i).c_str());
    fingertipMocap_[i] = m_->body_mocapid[body];
  }
  fingertipsMm_ = start.fingertipsMm;
  StepCall call{m_.get(), d_.get()};
  if (auto e = guardedMujocoCall(&forwardOnce, &call)) {
    return makeFailure(PhysicsFailureKind::kMujocoError, std::nullopt, 0.0,
                       "physics: MuJoCo failed at the start: " + *e);
  }
  saveGood();
  return std::nullopt;
}

double PhysicsBall::timeS() const { return d_->time; }

Eigen::Vector3d PhysicsBall::centreMm() const {
  return kMmPerM *
         Eigen::Vector3d(d_->qpos[ballQpos_], d_->qpos[ballQpos_ + 1], d_->qpos[ballQpos_ + 2]);
}

Eigen::Quaterniond PhysicsBall::orientation() const {
  const double* q = d_->qpos + ballQpos_ + 3;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

Eigen::Vector3d PhysicsBall::omegaBody() const {
  // A free joint's angular velocity is in the body's own frame.
  const double* w = d_->qvel + ballDof_ + 3;
  return Eigen::Vector3d(w[0], w[1], w[2]);
}

Eigen::Vector3d PhysicsBall::omegaBase() const { return orientation() * omegaBody(); }

Eigen::Vector3d PhysicsBall::velocityMmPerS() const {
  const double* v = d_->qvel + ballDof_;
  return kMmPerM * Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d PhysicsBall::specificForceBodyG() const {
  const Eigen::Vector3d gravityMmPerS2(0.0, 0.0, -params_.gMPerS2 * kMmPerM);
  return orientation().conjugate() * (accelerationMmPerS2_ - gravityMmPerS2) /
         (params_.gMPerS2 * kMmPerM);
}

Eigen::Vector3d PhysicsBall::nodeMm(int node) const {
  if (nodeBody_[node] < 0) {
    for (int i = 0; i < 3; ++i) {
      if (lattice_.corners()[i] == node) {
        const double* p = d_->mocap_pos + 3 * fingertipMocap_[i];
        return kMmPerM * Eigen::Vector3d(p[0], p[1], p[2]);
      }
    }
  }
  // World-aligned slide joints on a child of the world: the position is the body's reference
  // position plus the joints' values (computed from qpos, so it is the state after the step, not
  // the kinematics MuJoCo computed before it).
  const double* ref = m_->body_pos + 3 * nodeBody_[node];
  const double* q = d_->qpos + nodeQpos_[node];
  return kMmPerM * Eigen::Vector3d(ref[0] + q[0], ref[1] + q[1], ref[2] + q[2]);
}

Eigen::Vector3d PhysicsBall::nodeVelocityMmPerS(int node) const {
  if (nodeDof_[node] < 0) return Eigen::Vector3d::Zero();
  const double* v = d_->qvel + nodeDof_[node];
  return kMmPerM * Eigen::Vector3d(v[0], v[1], v[2]);
}

std::vector<Eigen::Vector3d> PhysicsBall::nodePositionsMm() const {
  std::vector<Eigen::Vector3d> out(lattice_.nodes().size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = nodeMm(static_cast<int>(k));
  return out;
}

PhysicsContact PhysicsBall::contact() const {
  PhysicsContact best;
  const Eigen::Vector3d xG = centreMm();
  const Eigen::Vector3d low = xG - params_.R * Eigen::Vector3d::UnitZ();
  const std::vector<Eigen::Vector3d> nodes = nodePositionsMm();
  double bestGap = std::numeric_limits<double>::infinity();
  const auto& triangles = lattice_.triangles();
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    const auto w = barycentric(xG.head<2>(), nodes[tri[0]].head<2>(), nodes[tri[1]].head<2>(),
                               nodes[tri[2]].head<2>());
    if (!w || w->minCoeff() < -1e-9) continue;
    const Eigen::Vector3d cloth =
        (*w)[0] * nodes[tri[0]] + (*w)[1] * nodes[tri[1]] + (*w)[2] * nodes[tri[2]];
    const double gap = std::abs(cloth.z() - low.z());
    if (gap >= bestGap) continue;
    bestGap = gap;
    best.found = true;
    best.triangle = static_cast<int>(t);
    best.weights = *w;
    best.clothMm = cloth;
    best.depthMm = cloth.z() - low.z();
    const auto& flat = lattice_.nodes();
    best.Xc = (*w)[0] * flat[tri[0]] + (*w)[1] * flat[tri[1]] + (*w)[2] * flat[tri[2]];
  }
  return best;
}

Eigen::Vector2d PhysicsBall::slipMmPerS() const {
  const PhysicsContact c = contact();
  if (!c.found) return Eigen::Vector2d::Zero();
  const Eigen::Vector3d point =
      velocityMmPerS() + omegaBase().cross(Eigen::Vector3d(0.0, 0.0, -params_.R));
  const auto& tri = lattice_.triangles()[c.triangle];
  Eigen::Vector3d cloth = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) cloth += c.weights[i] * nodeVelocityMmPerS(tri[i]);
  return (point - cloth).head<2>();
}

double PhysicsBall::maxStretchPct() const {
  const std::vector<Eigen::Vector3d> nodes = nodePositionsMm();
  double worst = 0.0;
  for (const ClothMember& member : lattice_.members()) {
    const double stretch = (nodes[member.to] - nodes[member.from]).norm() / member.restLengthMm;
    worst = std::max(worst, stretch - 1.0);
  }
  return 100.0 * worst;
}

int PhysicsBall::constraintRows() const { return d_->nefc; }
int PhysicsBall::contacts() const { return d_->ncon; }
int PhysicsBall::solverIterationsUsed() const { return d_->solver_iter; }

void PhysicsBall::setSettling(bool on) {
  setSettleDamping(on ? settings_.settleDampingPerS : 0.0);
  // Every geom has the contact's friction (sliding, torsional, rolling); MuJoCo mixes a pair's by
  // the maximum at every collision, so this takes effect at the next step. MuJoCo keeps a
  // contact's friction at least mjMINMU.
  for (int g = 0; g < m_->ngeom; ++g) {
    m_->geom_friction[3 * g] = on ? 0.0 : settings_.slidingFriction;
    m_->geom_friction[3 * g + 1] = on ? 0.0 : settings_.torsionalFrictionMm / kMmPerM;
  }
}

void PhysicsBall::setSettleDamping(double perS) {
  const double inertia =
      settings_.ballInertiaFactor * params_.massKg * (params_.R / kMmPerM) * (params_.R / kMmPerM);
  for (int i = 0; i < 3; ++i) m_->dof_damping[ballDof_ + i] = perS * params_.massKg;
  for (int i = 3; i < 6; ++i) m_->dof_damping[ballDof_ + i] = perS * inertia;
  // The nodes at the same rate on their inertia (mass and armature), over their air drag.
  const double nodeInertia = settings_.clothMassKg / static_cast<double>(lattice_.nodes().size()) +
                             settings_.nodeArmatureKg;
  for (const int dof : nodeDof_) {
    if (dof < 0) continue;
    for (int i = 0; i < 3; ++i) {
      m_->dof_damping[dof + i] = settings_.nodeDampingNsPerM + perS * nodeInertia;
    }
  }
}

void PhysicsBall::saveGood() {
  goodQpos_.assign(d_->qpos, d_->qpos + m_->nq);
  goodQvel_.assign(d_->qvel, d_->qvel + m_->nv);
  goodWarmstart_.assign(d_->qacc_warmstart, d_->qacc_warmstart + m_->nv);
  goodMocap_.assign(d_->mocap_pos, d_->mocap_pos + 3 * m_->nmocap);
  goodTime_ = d_->time;
  goodFingertipsMm_ = fingertipsMm_;
}

void PhysicsBall::restoreGood() {
  mj_resetData(m_.get(), d_.get());
  std::copy(goodQpos_.begin(), goodQpos_.end(), d_->qpos);
  std::copy(goodQvel_.begin(), goodQvel_.end(), d_->qvel);
  std::copy(goodWarmstart_.begin(), goodWarmstart_.end(), d_->qacc_warmstart);
  std::copy(goodMocap_.begin(), goodMocap_.end(), d_->mocap_pos);
  d_->time = goodTime_;
  fingertipsMm_ = goodFingertipsMm_;
  StepCall call{m_.get(), d_.get()};
  // The state was good when saved, so this forward pass only refreshes derived quantities; if
  // MuJoCo fails even here the accessors still read the restored qpos and qvel.
  (void)guardedMujocoCall(&forwardOnce, &call);
}

void PhysicsBall::fail(PhysicsFailure f) {
  failure_ = std::move(f);
  broken_ = true;
  restoreGood();
}

std::optional<PhysicsFailure> PhysicsBall::checkState() const {
  const double t = d_->time;
  const auto warned = [&](int w) { return d_->warning[w].number > 0; };
  if (warned(mjWARN_BADQPOS) || warned(mjWARN_BADQVEL) || warned(mjWARN_BADQACC)) {
    const char* what = warned(mjWARN_BADQACC)   ? "acceleration"
                       : warned(mjWARN_BADQVEL) ? "velocity"
                                                : "position";
    return makeFailure(PhysicsFailureKind::kNotFinite, PhysicsSetting::kTimestep, t,
                       std::string("physics: the simulation blew up at t = ") + numberText(t) +
                           " s (MuJoCo found a bad " + what + "); a shorter " +
                           settingText(PhysicsSetting::kTimestep) + " than " +
                           numberText(settings_.timestepS) + " s or softer constraints may hold");
  }
  for (int i = 0; i < m_->nq; ++i) {
    if (!std::isfinite(d_->qpos[i])) {
      return makeFailure(PhysicsFailureKind::kNotFinite, PhysicsSetting::kTimestep, t,
                         "physics: the simulation blew up at t = " + numberText(t) +
                             " s (a position is not finite); try a shorter timestep than " +
                             numberText(settings_.timestepS) + " s");
    }
  }
  for (int i = 0; i < m_->nv; ++i) {
    if (!std::isfinite(d_->qvel[i])) {
      return makeFailure(PhysicsFailureKind::kNotFinite, PhysicsSetting::kTimestep, t,
                         "physics: the simulation blew up at t = " + numberText(t) +
                             " s (a velocity is not finite); try a shorter timestep than " +
                             numberText(settings_.timestepS) + " s");
    }
  }
  if (warned(mjWARN_CONTACTFULL) || warned(mjWARN_CNSTRFULL)) {
    return makeFailure(
        PhysicsFailureKind::kConstraintOverflow, PhysicsSetting::kLatticeDivisions, t,
        "physics: MuJoCo ran out of " +
            std::string(warned(mjWARN_CONTACTFULL) ? "contacts" : "constraint rows") +
            " at t = " + numberText(t) + " s");
  }
  return std::nullopt;
}

bool PhysicsBall::substep(const Eigen::Vector2d& z) {
  for (int i = 0; i < 2; ++i) d_->mocap_pos[3 * fingertipMocap_[i] + 2] = z[i] / kMmPerM;
  StepCall call{m_.get(), d_.get()};
  if (auto e = guardedMujocoCall(&stepOnce, &call)) {
    fail(makeFailure(PhysicsFailureKind::kMujocoError, std::nullopt, d_->time,
                     "physics: MuJoCo failed at t = " + numberText(d_->time) + " s: " + *e));
    return false;
  }
  if (auto f = checkState()) {
    fail(*f);
    return false;
  }
  return true;
}

bool PhysicsBall::step(double dtS, const Eigen::Vector2d& fingertipsMm) {
  if (broken_) return false;
  if (!std::isfinite(dtS) || dtS <= 0.0 || !fingertipsMm.allFinite()) {
    // A refused input is not the plant's failure: it stays usable.
    failure_ = makeFailure(PhysicsFailureKind::kInvalidStep, std::nullopt, d_->time,
                           "physics: a step needs a finite dt > 0 s and finite fingertip heights");
    return false;
  }
  const double h = m_->opt.timestep;
  targetTimeS_ += dtS;
  const double t0 = d_->time;
  int count = 0;
  while (t0 + (count + 0.5) * h <= targetTimeS_) ++count;
  const Eigen::Vector2d from = fingertipsMm_;
  const Eigen::Vector3d v0 = velocityMmPerS();
  for (int k = 1; k <= count; ++k) {
    if (!substep(from + (fingertipsMm - from) * (static_cast<double>(k) / count))) return false;
  }
  fingertipsMm_ = fingertipsMm;
  if (count > 0) accelerationMmPerS2_ = (velocityMmPerS() - v0) / (d_->time - t0);
  if (auto f = checkPlacement()) {
    fail(*f);
    return false;
  }
  if (const double stretch = maxStretchPct(); stretch > kBlowUpStretchPct) {
    fail(makeFailure(
        PhysicsFailureKind::kOverStretched, PhysicsSetting::kConstraintTimeConstant, d_->time,
        "physics: a cloth member stretched " + numberText(stretch) +
            " % at t = " + numberText(d_->time) + " s (more than " + numberText(kBlowUpStretchPct) +
            " %); a shorter constraint time constant or timestep may hold"));
    return false;
  }
  saveGood();
  return true;
}

std::optional<PhysicsFailure> PhysicsBall::checkPlacement() const {
  const PhysicsContact c = contact();
  const double t = d_->time;
  if (!c.found) {
    return makeFailure(PhysicsFailureKind::kBallOffCloth, std::nullopt, t,
                       "physics: the ball left the cloth at t = " + numberText(t) + " s");
  }
  if (c.depthMm > kThroughClothMm) {
    return makeFailure(PhysicsFailureKind::kBallThroughCloth, PhysicsSetting::kTimestep, t,
                       "physics: the ball went " + numberText(c.depthMm) +
                           " mm through the cloth at t = " + numberText(t) +
                           " s; a shorter timestep or a finer lattice may hold");
  }
  return std::nullopt;
}

std::optional<double> PhysicsBall::settle(const SettleCriterion& criterion) {
  if (broken_) return std::nullopt;
  setSettling(true);
  const double t0 = d_->time;
  const double h = m_->opt.timestep;
  double restS = 0.0;
  std::optional<double> out;
  while (d_->time - t0 < criterion.maxS) {
    if (!substep(fingertipsMm_)) break;
    const bool still = velocityMmPerS().norm() < criterion.ballSpeedMmPerS &&
                       omegaBody().norm() < criterion.ballOmegaRadPerS;
    restS = still ? restS + h : 0.0;
    if (restS >= criterion.restS) {
      out = d_->time - t0;
      break;
    }
  }
  setSettling(false);
  if (broken_) return std::nullopt;
  if (auto f = checkPlacement()) {
    fail(*f);
    return std::nullopt;
  }
  if (!out) {
    // Not at rest is not broken: the state is good, only the criterion was not met.
    failure_ = makeFailure(
        PhysicsFailureKind::kNotSettled, PhysicsSetting::kSettleDamping, d_->time,
        "physics: the ball did not come to rest within " + numberText(criterion.maxS) +
            " s of simulated time (settle damping = " + numberText(settings_.settleDampingPerS) +
            " 1/s)");
  }
  targetTimeS_ = d_->time;
  accelerationMmPerS2_.setZero();
  saveGood();
  return out;
}

}  // namespace ballcloth::device
