#include "model/params.h"

#include <algorithm>
#include <cmath>

#include "model/number_text.h"

namespace ballcloth::model {
namespace {

// Grids beyond this many values per axis are a typo, not a fit (1001^2 equilibrium solves).
constexpr int kMaxGridValuesPerAxis = 1001;

std::optional<std::string> requireFinite(const char* name, double v, const char* unit) {
  if (std::isfinite(v)) return std::nullopt;
  return std::string(name) + " must be a finite number of " + unit + " (got " + numberText(v) + ")";
}

std::optional<std::string> requirePositive(const char* name, double v, const char* unit) {
  if (auto e = requireFinite(name, v, unit)) return e;
  if (v > 0.0) return std::nullopt;
  return std::string(name) + " must be > 0 " + unit + " (got " + numberText(v) + ")";
}

struct FieldName {
  const char* name;
  const char* unit;
};

FieldName fieldName(ParamsField f) {
  switch (f) {
    case ParamsField::kA:
      return {"a (fingertip triangle side)", "mm"};
    case ParamsField::kClothA:
      return {"A (cloth triangle side)", "mm"};
    case ParamsField::kR:
      return {"R (ball radius)", "mm"};
    case ParamsField::kMass:
      return {"M (ball mass)", "kg"};
    case ParamsField::kGravity:
      return {"g (gravity)", "m/s^2"};
    case ParamsField::kZ3:
      return {"z3 (fixed fingertip height)", "mm"};
  }
  return {"?", ""};
}

std::optional<ParamsProblem> requirePositive(ParamsField field, double v) {
  if (!std::isfinite(v)) return ParamsProblem{ParamsProblemKind::kNotFinite, field, v};
  if (v > 0.0) return std::nullopt;
  return ParamsProblem{ParamsProblemKind::kNotPositive, field, v};
}

}  // namespace

std::optional<ParamsProblem> checkParams(const Params& p) {
  if (auto e = requirePositive(ParamsField::kA, p.a)) return e;
  if (auto e = requirePositive(ParamsField::kClothA, p.A)) return e;
  if (auto e = requirePositive(ParamsField::kR, p.R)) return e;
  if (auto e = requirePositive(ParamsField::kMass, p.massKg)) return e;
  if (auto e = requirePositive(ParamsField::kGravity, p.gMPerS2)) return e;
  if (!std::isfinite(p.z3))
    return ParamsProblem{ParamsProblemKind::kNotFinite, ParamsField::kZ3, p.z3};
  // Necessary condition for a taut cloth to hold the ball: with the anchors level, each strand runs
  // from the lowest point over an arc of angle gamma > 0 and then straight to its anchor, so its
  // length R gamma + sqrt(d^2 - R^2) exceeds the horizontal distance to the anchor. At the
  // symmetric contact Xc = 0 that length is the cloth's reach A/sqrt(3) and the distance is the
  // anchors' circumradius a/sqrt(3), whatever R is: a cloth no larger than the anchor triangle lies
  // flat or tears, and cannot cradle a ball.
  if (!clothCanHoldBall(p)) {
    return ParamsProblem{ParamsProblemKind::kClothTooSmall, ParamsField::kClothA, p.A};
  }
  return std::nullopt;
}

std::string text(const ParamsProblem& problem, const Params& p) {
  const FieldName f = fieldName(problem.field);
  switch (problem.kind) {
    case ParamsProblemKind::kNotFinite:
      return std::string(f.name) + " must be a finite number of " + f.unit + " (got " +
             numberText(problem.value) + ")";
    case ParamsProblemKind::kNotPositive:
      return std::string(f.name) + " must be > 0 " + f.unit + " (got " + numberText(problem.value) +
             ")";
    case ParamsProblemKind::kClothTooSmall: {
      const double s3 = std::sqrt(3.0);
      return "A (cloth triangle side) = " + numberText(p.A) +
             " mm cannot hold the ball with a = " + numberText(p.a) +
             " mm: the cloth's reach from its centroid to a vertex, A/sqrt(3) = " +
             numberText(p.A / s3) +
             " mm, must exceed the anchors' circumradius a/sqrt(3) = " + numberText(p.a / s3) +
             " mm for the cloth to wrap the ball (necessary condition A > a)";
    }
  }
  return "unusable parameters";
}

std::optional<std::string> validate(const Params& p) {
  if (const auto problem = checkParams(p)) return text(*problem, p);
  return std::nullopt;
}

std::optional<std::string> validate(const Grid& g) {
  if (auto e = requirePositive("grid range", g.range, "mm")) return e;
  if (auto e = requirePositive("grid step", g.step, "mm")) return e;
  const double intervals = 2.0 * g.range / g.step;
  const double whole = std::round(intervals);
  if (std::abs(intervals - whole) > 1e-9 * std::max(1.0, whole)) {
    return "grid step " + numberText(g.step) +
           " mm must divide 2 * range = " + numberText(2.0 * g.range) +
           " mm into whole intervals (got " + numberText(intervals) + ")";
  }
  if (whole + 1.0 > kMaxGridValuesPerAxis) {
    return "grid of range " + numberText(g.range) + " mm and step " + numberText(g.step) +
           " mm has " + numberText(whole + 1.0) + " values per axis; at most " +
           std::to_string(kMaxGridValuesPerAxis) + " are allowed";
  }
  return std::nullopt;
}

std::vector<double> gridValues(const Grid& g) {
  const int intervals = static_cast<int>(std::lround(2.0 * g.range / g.step));
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(intervals) + 1);
  // Computed from both ends so that the grid is exactly symmetric and ends exactly at +-range.
  for (int j = 0; j <= intervals; ++j) {
    values.push_back(j <= intervals / 2 ? -g.range + j * g.step
                                        : g.range - (intervals - j) * g.step);
  }
  return values;
}

}  // namespace ballcloth::model
