// Why a run failed, as data: a code with the numbers and names it needs, next to the English
// message RunController::error() gives (the CLI prints that one). A front end words the failure in
// its own language from this (the GUI: widgets/common/device_text.*); detail and the fit are the
// lower layer's own report where the failure passes one on (a recording error, the torque-off
// cause, a plan that cannot run). As JSON it crosses from a `ballcloth-cli run` child to the sweep
// that started it and on to the GUI (toJson(), runFailureFromJson()).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <utility>

#include "model/linear_map.h"
#include "model/spin_plan.h"

namespace ballcloth::device {

enum class RunFailureCode {
  kNone,
  kAlreadyStarted,      // start() called twice
  kInvalidParams,       // detail: the model's English
  kBadDuration,         // value: the duration asked for, s
  kFitFailed,           // fit: the failed fit
  kNoPlan,              // detail: the planner's English; travel: when the spin is beyond the travel
  kPositioningTimeout,  // value: the timeout, s; x, y: the start position, mm
  kRecording,           // detail: the recorder's English
  kTorqueOff,           // detail: the hand's torque-off cause (may be empty)
  kStalled,             // value: the time without samples, s
};

struct RunFailure {
  RunFailure() = default;
  // NOLINTNEXTLINE(google-explicit-constructor): {code, numbers..., detail} reads as the data it is
  RunFailure(RunFailureCode c, double v = 0.0, double xMm = 0.0, double yMm = 0.0,
             std::string d = {})
      : code(c), value(v), x(xMm), y(yMm), detail(std::move(d)) {}

  RunFailureCode code = RunFailureCode::kNone;
  double value = 0.0;
  double x = 0.0;
  double y = 0.0;
  std::string detail;
  std::optional<model::LinearFit> fit;
  std::optional<model::SpinWarning> travel;
};

// {"code": "stalled", "value": 2, "x": 0, "y": 0, "detail": "", "fit": {...}, "travel": {...}}:
// the code by name, the fit and the travel warning only when the failure carries them.
nlohmann::json toJson(const RunFailure& f);
// The failure toJson() wrote; nullopt for anything else (an unknown code, a missing field).
std::optional<RunFailure> runFailureFromJson(const nlohmann::json& j);

}  // namespace ballcloth::device
