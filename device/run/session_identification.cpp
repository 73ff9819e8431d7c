#include "device/run/session_identification.h"

#include <chrono>
#include <numbers>

#include "device/run/ball_estimator.h"
#include "model/linear_map.h"
#include "model/orientation.h"

namespace ballcloth::device {

model::IdentificationInput identificationInput(const RecordedSession& session) {
  model::IdentificationInput in;
  if (session.manifest.parameters) in.R = session.manifest.parameters->params.R;
  bool first = true;
  // The bench part of each row only: a recorded truth is never identified from.
  for (const BenchRow& row : session.samples.rows) {
    const Sample& s = row.sample;
    if (!s.hasImu || !s.gyroDps.allFinite()) continue;
    if (first) {
      in.Q0 = model::quaternionFromRollPitchYaw(s.anglesDeg * std::numbers::pi / 180.0);
      first = false;
    }
    in.tS.push_back(s.tS);
    in.zCmdMm.push_back(s.zCmdMm);
    in.zMm.push_back(s.zMm);
    in.gyroDps.push_back(s.gyroDps);
  }
  return in;
}

std::optional<double> sessionSlipIndicator(const RecordedSession& session,
                                           const Eigen::Vector3d& gyroBiasDps) {
  if (!session.manifest.parameters) return std::nullopt;
  BallEstimator estimator(session.manifest.parameters->params);
  double gyroMm = 0.0;
  double kinematicMm = 0.0;
  for (const BenchRow& row : session.samples.rows) {
    Sample s = row.sample;
    s.gyroDps -= gyroBiasDps;
    // Xce0 matters only for the first row, and not for the path lengths.
    estimator.add(s, row.XceMm);
    gyroMm += estimator.lastSteps().gyroMm;
    kinematicMm += estimator.lastSteps().kinematicMm;
  }
  return slipIndicator(gyroMm, kinematicMm);
}

SessionIdentification identifySession(const RecordedSession& session) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  SessionIdentification r;
  if (!session.ok) {
    r.error = session.error;
    return r;
  }
  if (!session.manifest.parameters) {
    r.error = "session.json lacks the parameters of the run (the ball radius, the geometry)";
    return r;
  }
  const model::IdentificationInput in = identificationInput(session);
  if (in.tS.empty()) {
    r.error = "the session has no IMU rows: there is nothing to identify from";
    return r;
  }
  r.fit = model::identify(in);
  if (!r.fit.ok) {
    r.error = r.fit.error;
    return r;
  }
  const model::LinearFit planner = model::fitLinearMap(session.manifest.parameters->params);
  if (!planner.ok) {
    r.error = "fitting the planner's linear map failed: " + planner.error;
    return r;
  }
  IdentifiedModel& m = r.model;
  m.map = r.fit.map;
  m.kStdError = r.fit.k.stdError;
  m.columnDeg = {r.fit.column1Deg.value, r.fit.column2Deg.value};
  m.columnStdErrorDeg = {r.fit.column1Deg.stdError, r.fit.column2Deg.stdError};
  m.kModel = planner.map.k;
  m.spinEfficiency = r.fit.spinEfficiency.value;
  m.spinEfficiencyStdError = r.fit.spinEfficiency.stdError;
  m.lagS = r.fit.lagS.value;
  m.lagStdErrorS = r.fit.lagS.stdError;
  m.gyroBiasDps = r.fit.gyroBiasDps;
  m.gyroBiasStdErrorDps = r.fit.gyroBiasStdErrorDps;
  m.residualMm = r.fit.residualMm;
  m.samples = r.fit.samples;
  m.durationS = r.fit.durationS;
  m.session = session.dir.string();
  try {
    m.slipIndicator =
        sessionSlipIndicator(session, m.gyroBiasDps.value_or(Eigen::Vector3d::Zero()));
  } catch (const std::invalid_argument&) {
    // Parameters the estimator refuses: identify() had what it needs; the indicator stays empty.
  }
  if (auto e = validate(m)) {
    r.error = "the identified model is not usable: " + *e;
    return r;
  }
  r.ok = true;
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

}  // namespace ballcloth::device
