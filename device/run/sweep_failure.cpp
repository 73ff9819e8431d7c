#include "device/run/sweep_failure.h"

#include <array>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

namespace ballcloth::device {
namespace {

constexpr std::array<std::pair<SweepFailureCode, const char*>, 5> kNames = {{
    {SweepFailureCode::kRunFailed, "run_failed"},
    {SweepFailureCode::kRunExited, "run_exited"},
    {SweepFailureCode::kNotStarted, "not_started"},
    {SweepFailureCode::kBadSummary, "bad_summary"},
    {SweepFailureCode::kUnscored, "unscored"},
}};

}  // namespace

nlohmann::json toJson(const SweepFailure& f) {
  const char* code = "unknown";
  for (const auto& [c, name] : kNames) {
    if (c == f.code) code = name;
  }
  nlohmann::json j = {{"code", code},
                      {"target_deg_s", f.targetDegPerS},
                      {"repeat", f.repeat},
                      {"closed_loop", f.closedLoop},
                      {"exit_status", f.exitStatus},
                      {"session", f.session},
                      {"detail", f.detail},
                      {"message", f.message}};
  if (f.run) j["run"] = toJson(*f.run);
  return j;
}

std::optional<SweepFailure> sweepFailureFromJson(const nlohmann::json& j) {
  try {
    SweepFailure f;
    const std::string code = j.at("code").get<std::string>();
    bool known = false;
    for (const auto& [c, name] : kNames) {
      if (code == name) {
        f.code = c;
        known = true;
      }
    }
    if (!known) return std::nullopt;
    f.targetDegPerS = j.at("target_deg_s").get<double>();
    f.repeat = j.at("repeat").get<int>();
    f.closedLoop = j.at("closed_loop").get<bool>();
    f.exitStatus = j.at("exit_status").get<int>();
    f.session = j.at("session").get<std::string>();
    f.detail = j.at("detail").get<std::string>();
    f.message = j.at("message").get<std::string>();
    if (j.contains("run")) {
      f.run = runFailureFromJson(j.at("run"));
      if (!f.run) return std::nullopt;
    }
    if (f.code == SweepFailureCode::kRunFailed && !f.run) return std::nullopt;
    return f;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace ballcloth::device
