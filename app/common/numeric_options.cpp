#include "app/common/numeric_options.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <utility>

#include "model/number_text.h"

namespace ballcloth::app {
namespace {

bool isNumeric(const CLI::Option& o) {
  if (o.get_expected_max() == 0) return false;  // a flag
  const std::string type = o.get_type_name();
  const std::string base = type.substr(0, type.find(':'));
  return base == "INT" || base == "UINT" || base == "FLOAT";
}

// The number text reads as, when it reads as one in full (strtod's syntax, as CLI11 reads it).
std::optional<double> readNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

// A check of a number: `want` says what it needs ("a positive number"), ok() whether v is that.
CLI::Validator numberCheck(std::string want, std::function<bool(double)> ok, std::string desc) {
  return CLI::Validator(
      [want, ok](std::string& text) -> std::string {
        const std::optional<double> v = readNumber(text);
        if (v && std::isfinite(*v) && ok(*v)) return {};
        if (v && !std::isfinite(*v)) return "needs a finite number, not " + text;
        return "needs " + want + ", not " + text;
      },
      std::move(desc));
}

void collect(const CLI::App& app, std::vector<std::string>& path, std::vector<NumericOption>& out) {
  for (const CLI::Option* o : app.get_options()) {
    if (!isNumeric(*o)) continue;
    out.push_back({path, o->get_name(), o->get_lnames().empty() && o->get_snames().empty(),
                   std::max(1, o->get_items_expected_min())});
  }
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    path.push_back(sub->get_name());
    collect(*sub, path, out);
    path.pop_back();
  }
}

}  // namespace

void refuseNonFiniteNumbers(CLI::App& app) {
  for (CLI::Option* o : app.get_options()) {
    if (!isNumeric(*o)) continue;
    // A text that is not a number at all is left to the option's own conversion and checks.
    o->transform(CLI::Validator(
        [](std::string& text) -> std::string {
          const std::optional<double> v = readNumber(text);
          if (!v || std::isfinite(*v)) return {};
          return "needs a finite number, not " + text;
        },
        "", "finite"));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    refuseNonFiniteNumbers(*sub);
  }
}

CLI::Validator atLeastZero() {
  return numberCheck(
      "a number of zero or more", [](double v) { return v >= 0.0; }, "NONNEGATIVE");
}

CLI::Validator positive() {
  return numberCheck(
      "a positive number", [](double v) { return v > 0.0; }, "POSITIVE");
}

CLI::Validator inRange(double lo, double hi) {
  const std::string range = model::numberText(lo) + " to " + model::numberText(hi);
  return numberCheck(
      "a number from " + range, [lo, hi](double v) { return v >= lo && v <= hi; },
      "in [" + model::numberText(lo) + " - " + model::numberText(hi) + "]");
}

std::vector<NumericOption> numericOptions(const CLI::App& app) {
  std::vector<NumericOption> out;
  std::vector<std::string> path;
  collect(app, path, out);
  return out;
}

}  // namespace ballcloth::app
