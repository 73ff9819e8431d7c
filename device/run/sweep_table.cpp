#include "device/run/sweep_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>

#include "device/recording/atomic_file.h"
#include "model/number_text.h"

namespace ballcloth::device {
namespace {

constexpr std::size_t kColumns = 11;
constexpr std::string_view kColumnNames[kColumns] = {"target_deg_s",   "repeat",
                                                     "closed_loop",    "f_hz",
                                                     "radius_mm",      "radius_planned_mm",
                                                     "spin_deg_s",     "spin_planned_deg_s",
                                                     "radius_true_mm", "spin_true_deg_s",
                                                     "session"};
constexpr std::size_t kColumnsWithoutTruth = 9;

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

bool parseNumber(std::string_view text, double& v) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(v);
}

bool parseInt(std::string_view text, int& v) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return ec == std::errc() && end == text.data() + text.size();
}

auto seriesKey(const SweepRow& r) { return std::make_tuple(r.closedLoop, r.targetDegPerS); }

}  // namespace

std::string formatSweepCsv(const std::vector<SweepRow>& rows) {
  using model::roundTripText;
  std::string text(kSweepCsvHeader);
  text += '\n';
  for (const SweepRow& r : rows) {
    text += roundTripText(r.targetDegPerS);
    text += ',';
    text += std::to_string(r.repeat);
    text += r.closedLoop ? ",1," : ",0,";
    for (double v : {r.fHz, r.radiusMm, r.radiusPlannedMm, r.spinDegPerS, r.spinPlannedDegPerS}) {
      text += roundTripText(v);
      text += ',';
    }
    for (const std::optional<double>& v : {r.radiusTrueMm, r.spinTrueDegPerS}) {
      if (v) text += roundTripText(*v);
      text += ',';
    }
    text += r.session;
    text += '\n';
  }
  return text;
}

SweepCsv parseSweepCsv(std::string_view text) {
  SweepCsv out;
  int lineNumber = 0;
  const auto failAt = [&](const std::string& what) {
    out.error = "line " + std::to_string(lineNumber) + ": " + what;
    out.rows.clear();
    return out;
  };
  std::size_t columns = kColumns;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (lineNumber == 1) {
      if (line == kSweepCsvHeaderWithoutTruth) {
        columns = kColumnsWithoutTruth;
      } else if (line != kSweepCsvHeader) {
        return failAt("the header is not " + std::string(kSweepCsvHeader));
      }
      continue;
    }
    if (line.empty()) continue;
    const std::vector<std::string_view> f = splitFields(line);
    if (f.size() != columns) {
      return failAt("expected " + std::to_string(columns) + " fields, got " +
                    std::to_string(f.size()));
    }
    SweepRow r;
    int closed = 0;
    double* numbers[] = {&r.targetDegPerS,   &r.fHz,         &r.radiusMm,
                         &r.radiusPlannedMm, &r.spinDegPerS, &r.spinPlannedDegPerS};
    const std::size_t numberColumns[] = {0, 3, 4, 5, 6, 7};
    for (std::size_t i = 0; i < std::size(numberColumns); ++i) {
      if (!parseNumber(f[numberColumns[i]], *numbers[i])) {
        return failAt(std::string(kColumnNames[numberColumns[i]]) +
                      " is not a finite number: " + std::string(f[numberColumns[i]]));
      }
    }
    if (!parseInt(f[1], r.repeat) || r.repeat < 1) {
      return failAt("repeat is not a whole number >= 1: " + std::string(f[1]));
    }
    if (!parseInt(f[2], closed) || (closed != 0 && closed != 1)) {
      return failAt("closed_loop is not 0 or 1: " + std::string(f[2]));
    }
    r.closedLoop = closed == 1;
    if (columns == kColumns) {
      // An empty truth field: a run on the bench.
      std::optional<double>* truth[] = {&r.radiusTrueMm, &r.spinTrueDegPerS};
      for (std::size_t i = 0; i < 2; ++i) {
        if (f[8 + i].empty()) continue;
        double v = 0.0;
        if (!parseNumber(f[8 + i], v)) {
          return failAt(std::string(kColumnNames[8 + i]) +
                        " is not a finite number: " + std::string(f[8 + i]));
        }
        *truth[i] = v;
      }
    }
    r.session = std::string(f[columns - 1]);
    out.rows.push_back(std::move(r));
  }
  if (lineNumber == 0) {
    lineNumber = 1;
    return failAt("the file is empty, expected the header " + std::string(kSweepCsvHeader));
  }
  out.ok = true;
  return out;
}

std::vector<SweepRow> mergeSweepRows(std::vector<SweepRow> existing,
                                     const std::vector<SweepRow>& added) {
  std::erase_if(existing, [&](const SweepRow& old) {
    return std::any_of(added.begin(), added.end(),
                       [&](const SweepRow& r) { return seriesKey(r) == seriesKey(old); });
  });
  existing.insert(existing.end(), added.begin(), added.end());
  std::stable_sort(existing.begin(), existing.end(), [](const SweepRow& a, const SweepRow& b) {
    return std::make_tuple(a.closedLoop, a.targetDegPerS, a.repeat) <
           std::make_tuple(b.closedLoop, b.targetDegPerS, b.repeat);
  });
  return existing;
}

SweepCsv readSweepCsv(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return SweepCsv{true, {}, {}};
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) return SweepCsv{false, "cannot read " + file.string(), {}};
  SweepCsv csv = parseSweepCsv(text.str());
  if (!csv.ok) csv.error = file.string() + ", " + csv.error;
  return csv;
}

std::string writeSweepCsv(const std::filesystem::path& file, const std::vector<SweepRow>& rows) {
  return writeFileAtomically(file.string(), formatSweepCsv(rows));
}

}  // namespace ballcloth::device
