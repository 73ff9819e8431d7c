// Identification of a recorded session (docs/model.md section 11): reads the session's IMU rows
// into the arrays model::identify() works on (commanded and measured heights, body gyro, the
// orientation at the first row from the IMU's own angles, the ball radius the run dead-reckoned
// with) and turns the result into an IdentifiedModel, with k_model the gain the planner's geometry
// fits to (model::fitLinearMap on the session's parameters), and with the slip indicator of the
// session: its rows through the run's own estimator (BallEstimator), the gyro's contact path over
// the kinematic one (docs/model.md section 5.7).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "device/recording/session_reader.h"
#include "device/run/identified_model.h"
#include "model/identification.h"

namespace ballcloth::device {

struct SessionIdentification {
  bool ok = false;
  std::string error;  // English, names what cannot be identified and why
  IdentifiedModel model;
  model::Identification fit;  // the figures behind it (offset, drift, rest time, lag residual)
  double seconds = 0.0;       // time spent identifying (fit of k_model included)
};

// Never throws.
SessionIdentification identifySession(const RecordedSession& session);

// The arrays identification works on: the rows with a finite gyro, in order.
model::IdentificationInput identificationInput(const RecordedSession& session);

// The gyro's contact path over the kinematic one over the session's IMU rows (the session's
// geometry), the gyro less gyroBiasDps; empty when the kinematic path is 0 or the session has no
// parameters.
std::optional<double> sessionSlipIndicator(const RecordedSession& session,
                                           const Eigen::Vector3d& gyroBiasDps = {0, 0, 0});

}  // namespace ballcloth::device
