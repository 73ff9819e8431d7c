#include "device/recording/session_plan.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace ballcloth::device {

std::string_view toString(InverseKind k) { return k == InverseKind::kExact ? "exact" : "linear"; }

std::optional<InverseKind> inverseKindFromString(std::string_view s) {
  if (s == "linear") return InverseKind::kLinear;
  if (s == "exact") return InverseKind::kExact;
  return std::nullopt;
}

nlohmann::json toJson(const RunPlan& p) {
  nlohmann::json j;
  j["f_hz"] = p.fHz;
  if (p.kind == PlanKind::kSpin) {
    j["kind"] = "spin";
    j["spin_deg_s"] = p.spinDegPerS;
  } else if (p.kind == PlanKind::kExcite) {
    j["kind"] = "excite";
  } else {
    j["kind"] = "orbit";
    j["orbit"] = std::string(model::toString(p.orbit.type));
    j["param"] = p.orbit.param;
    j["amplitude_mm"] = p.orbit.amplitudeMm;
  }
  j["inverse"] = std::string(toString(p.inverse));
  if (p.inverse == InverseKind::kExact) j["exact_points"] = p.exactPoints;
  return j;
}

namespace {

[[noreturn]] void refuse(const std::string& field, const std::string& what) {
  throw std::invalid_argument("plan." + field + ": " + what);
}

const nlohmann::json& field(const nlohmann::json& j, const char* name) {
  if (!j.contains(name) || j.at(name).is_null()) refuse(name, "missing");
  return j.at(name);
}

double number(const nlohmann::json& j, const char* name) {
  const nlohmann::json& v = field(j, name);
  // A number too large for a double reads as infinity, which JSON cannot write back.
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    refuse(name, "expected a finite number, found " + v.dump());
  }
  return v.get<double>();
}

std::string text(const nlohmann::json& j, const char* name) {
  const nlohmann::json& v = field(j, name);
  if (!v.is_string()) refuse(name, "expected a string, found " + v.dump());
  return v.get<std::string>();
}

}  // namespace

RunPlan runPlanFromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("plan: expected an object, found " + j.dump());
  RunPlan p;
  p.fHz = number(j, "f_hz");
  const std::string kind = text(j, "kind");
  if (kind == "spin") {
    p.kind = PlanKind::kSpin;
    p.spinDegPerS = number(j, "spin_deg_s");
  } else if (kind == "orbit") {
    p.kind = PlanKind::kOrbit;
    const std::string orbit = text(j, "orbit");
    const auto type = model::orbitTypeFromString(orbit);
    if (!type) refuse("orbit", "unknown orbit type \"" + orbit + "\"");
    p.orbit.type = *type;
    p.orbit.param = number(j, "param");
    p.orbit.amplitudeMm = number(j, "amplitude_mm");
    p.orbit.fHz = p.fHz;
  } else if (kind == "excite") {
    p.kind = PlanKind::kExcite;
  } else {
    refuse("kind", "unknown plan kind \"" + kind + "\" (spin, orbit or excite)");
  }
  if (j.contains("inverse")) {
    const std::string inverse = text(j, "inverse");
    const auto k = inverseKindFromString(inverse);
    if (!k) refuse("inverse", "unknown inverse \"" + inverse + "\" (linear or exact)");
    p.inverse = *k;
  }
  if (j.contains("exact_points")) {
    const nlohmann::json& v = j.at("exact_points");
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > 1 << 20) {
      refuse("exact_points", "expected a whole number of points, found " + v.dump());
    }
    // Only the exact inverse has points; a linear plan's (a file edited by hand) is checked and
    // dropped, as the writer never writes one.
    if (p.inverse == InverseKind::kExact) p.exactPoints = v.get<int>();
  }
  return p;
}

}  // namespace ballcloth::device
