#include "device/run/run_failure.h"

#include <array>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

namespace ballcloth::device {
namespace {

template <class Code>
struct Named {
  Code code;
  const char* name;
};

constexpr std::array<Named<RunFailureCode>, 10> kRunFailureNames = {{
    {RunFailureCode::kNone, "none"},
    {RunFailureCode::kAlreadyStarted, "already_started"},
    {RunFailureCode::kInvalidParams, "invalid_params"},
    {RunFailureCode::kBadDuration, "bad_duration"},
    {RunFailureCode::kFitFailed, "fit_failed"},
    {RunFailureCode::kNoPlan, "no_plan"},
    {RunFailureCode::kPositioningTimeout, "positioning_timeout"},
    {RunFailureCode::kRecording, "recording"},
    {RunFailureCode::kTorqueOff, "torque_off"},
    {RunFailureCode::kStalled, "stalled"},
}};

constexpr std::array<Named<model::FitStatus>, 6> kFitStatusNames = {{
    {model::FitStatus::kOk, "ok"},
    {model::FitStatus::kInvalidParams, "invalid_params"},
    {model::FitStatus::kInvalidGrid, "invalid_grid"},
    {model::FitStatus::kTooFewSolved, "too_few_solved"},
    {model::FitStatus::kSolverFailed, "solver_failed"},
    {model::FitStatus::kCancelled, "cancelled"},
}};

constexpr std::array<Named<model::SpinWarningCode>, 4> kSpinWarningNames = {{
    {model::SpinWarningCode::kExceedsTravel, "exceeds_travel"},
    {model::SpinWarningCode::kBeyondLinearMap, "beyond_linear_map"},
    {model::SpinWarningCode::kAmbiguousCycle, "ambiguous_cycle"},
    {model::SpinWarningCode::kExceedsSpeed, "exceeds_speed"},
}};

template <class Code, std::size_t N>
const char* nameOf(const std::array<Named<Code>, N>& names, Code code) {
  for (const auto& n : names) {
    if (n.code == code) return n.name;
  }
  return "unknown";
}

// Throws for a name not in the table, as at() does for a missing field.
template <class Code, std::size_t N>
Code codeOf(const std::array<Named<Code>, N>& names, const std::string& name) {
  for (const auto& n : names) {
    if (name == n.name) return n.code;
  }
  throw std::invalid_argument("unknown code " + name);
}

// The SpinWarning's numbers by name, for both directions.
const std::array<std::pair<const char*, double model::SpinWarning::*>, 10>& warningFields() {
  static const std::array<std::pair<const char*, double model::SpinWarning::*>, 10> fields = {{
      {"p_mm", &model::SpinWarning::PMm},
      {"z_limit_mm", &model::SpinWarning::zLimitMm},
      {"f_hz", &model::SpinWarning::fHz},
      {"omega_deg_s", &model::SpinWarning::omegaDegPerS},
      {"f_min_hz", &model::SpinWarning::fMinHz},
      {"c_mm", &model::SpinWarning::CMm},
      {"limit_mm", &model::SpinWarning::limitMm},
      {"dtheta_deg", &model::SpinWarning::dthetaDeg},
      {"speed_mm_s", &model::SpinWarning::speedMmPerS},
      {"max_speed_mm_s", &model::SpinWarning::maxSpeedMmPerS},
  }};
  return fields;
}

}  // namespace

nlohmann::json toJson(const RunFailure& f) {
  nlohmann::json j = {{"code", nameOf(kRunFailureNames, f.code)},
                      {"value", f.value},
                      {"x", f.x},
                      {"y", f.y},
                      {"detail", f.detail}};
  if (f.fit) {
    j["fit"] = {{"status", nameOf(kFitStatusNames, f.fit->status)},
                {"error", f.fit->error},
                {"inputs", f.fit->inputs},
                {"solved", f.fit->solved}};
  }
  if (f.travel) {
    nlohmann::json t = {{"code", nameOf(kSpinWarningNames, f.travel->code)}};
    for (const auto& [name, field] : warningFields()) t[name] = (*f.travel).*field;
    j["travel"] = t;
  }
  return j;
}

std::optional<RunFailure> runFailureFromJson(const nlohmann::json& j) {
  try {
    RunFailure f(codeOf(kRunFailureNames, j.at("code").get<std::string>()),
                 j.at("value").get<double>(), j.at("x").get<double>(), j.at("y").get<double>(),
                 j.at("detail").get<std::string>());
    if (j.contains("fit")) {
      const nlohmann::json& fit = j.at("fit");
      model::LinearFit l;
      l.status = codeOf(kFitStatusNames, fit.at("status").get<std::string>());
      l.ok = l.status == model::FitStatus::kOk;
      l.error = fit.at("error").get<std::string>();
      l.inputs = fit.at("inputs").get<int>();
      l.solved = fit.at("solved").get<int>();
      f.fit = l;
    }
    if (j.contains("travel")) {
      const nlohmann::json& t = j.at("travel");
      model::SpinWarning w;
      w.code = codeOf(kSpinWarningNames, t.at("code").get<std::string>());
      for (const auto& [name, field] : warningFields()) w.*field = t.at(name).get<double>();
      f.travel = w;
    }
    return f;
  } catch (const std::exception&) {  // nlohmann's for a missing or mistyped field, codeOf()'s
    return std::nullopt;
  }
}

}  // namespace ballcloth::device
