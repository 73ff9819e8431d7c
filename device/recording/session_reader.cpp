#include "device/recording/session_reader.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>

namespace ballcloth::device {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

bool parseNumber(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

SamplesCsv refuse(int line, const std::string& what) {
  SamplesCsv r;
  r.errorLine = line;
  r.error = "line " + std::to_string(line) + ": " + what;
  return r;
}

std::string joined(std::span<const std::string_view> names) {
  std::string s;
  for (std::string_view n : names) {
    if (!s.empty()) s += ',';
    s += n;
  }
  return s;
}

struct HeaderLayout {
  std::string error;  // empty when the header is a ballcloth one
  bool hasModelXc = false;
  bool hasTruth = false;
  bool hasRawImu = false;
  bool hasCommand = false;
};

// The optional column groups, in the order they follow the base columns (session_row.h).
struct ColumnGroup {
  std::span<const std::string_view> names;
  bool HeaderLayout::*present;
};
const std::array<ColumnGroup, 4> kOptionalGroups = {{
    {kSessionModelColumns, &HeaderLayout::hasModelXc},
    {kSessionTruthColumns, &HeaderLayout::hasTruth},
    {kSessionRawImuColumns, &HeaderLayout::hasRawImu},
    {kSessionCommandColumns, &HeaderLayout::hasCommand},
}};

std::string groupOrder() {
  std::string s;
  for (const ColumnGroup& g : kOptionalGroups) s += (s.empty() ? "" : "; ") + joined(g.names);
  return s;
}

// Why header column `at` (0-based), which no group took, cannot be there.
std::string misplacedColumn(const std::vector<std::string_view>& header, std::size_t at) {
  const std::string name(header[at]);
  const std::string where = "column " + std::to_string(at + 1) + " (" + name + ")";
  for (const ColumnGroup& g : kOptionalGroups) {
    const auto it = std::find(g.names.begin(), g.names.end(), header[at]);
    if (it == g.names.end()) continue;
    if (it != g.names.begin() && header[at - 1] != *(it - 1)) {
      return where + " comes without " + std::string(*(it - 1)) + " before it: the columns " +
             joined(g.names) + " come together, in this order";
    }
    return where +
           " is out of place: the optional column groups come whole, once each and in "
           "this order: " +
           groupOrder();
  }
  return where + " is not a ballcloth samples column; after " +
         std::string(kSessionColumns.back()) + " come only the optional groups " + groupOrder();
}

HeaderLayout readHeader(const std::vector<std::string_view>& header) {
  HeaderLayout layout;
  bool baseOk = header.size() >= kSessionColumns.size();
  for (std::size_t i = 0; baseOk && i < kSessionColumns.size(); ++i) {
    baseOk = header[i] == kSessionColumns[i];
  }
  if (!baseOk) {
    layout.error = "not a ballcloth samples header; expected \"" + joined(kSessionColumns) +
                   "\", optionally followed by the groups " + groupOrder();
    return layout;
  }
  std::size_t at = kSessionColumns.size();
  for (const ColumnGroup& g : kOptionalGroups) {
    if (at >= header.size() || header[at] != g.names.front()) continue;
    for (std::size_t i = 1; i < g.names.size(); ++i) {
      if (at + i >= header.size() || header[at + i] != g.names[i]) {
        layout.error = "column " + std::to_string(at + i) + " (" + std::string(g.names[i - 1]) +
                       ") is not followed by " + std::string(g.names[i]) + ": the columns " +
                       joined(g.names) + " come together, in this order";
        return layout;
      }
    }
    layout.*g.present = true;
    at += g.names.size();
  }
  if (at < header.size()) {
    layout.error = misplacedColumn(header, at);
  } else if (layout.hasModelXc && layout.hasTruth) {
    layout.error = "the columns " + joined(kSessionModelColumns) + " (older sessions) and " +
                   joined(kSessionTruthColumns) +
                   " both give the plant's truth; a session has one of the two";
  }
  return layout;
}

SessionRow rowFrom(const std::vector<double>& v, const HeaderLayout& layout) {
  SessionRow row;
  Sample& s = row.sample;
  s.tS = v[0];
  s.zCmdMm = {v[1], v[2]};
  s.zMm = {v[3], v[4]};
  s.gyroDps = {v[5], v[6], v[7]};
  s.accG = {v[8], v[9], v[10]};
  s.anglesDeg = {v[11], v[12], v[13]};
  s.hasImu = true;
  row.XcrMm = {v[14], v[15]};
  row.XceMm = {v[16], v[17]};
  std::size_t at = kSessionColumns.size();
  if (layout.hasModelXc) {
    // The older sessions' model contact point: the plant's truth, without the ball's pose.
    PlantTruth t;
    t.XcMm = {v[at], v[at + 1]};
    t.hasPose = false;
    t.xGMm.setConstant(std::numeric_limits<double>::quiet_NaN());
    t.Q.coeffs().setConstant(std::numeric_limits<double>::quiet_NaN());
    row.truth = t;
    at += kSessionModelColumns.size();
  }
  if (layout.hasTruth) {
    // A row written without a truth has nan there (session_writer.cpp).
    if (!(std::isnan(v[at]) && std::isnan(v[at + 1]))) {
      PlantTruth t;
      t.XcMm = {v[at], v[at + 1]};
      t.xGMm = {v[at + 2], v[at + 3], v[at + 4]};
      t.Q = Eigen::Quaterniond(v[at + 5], v[at + 6], v[at + 7], v[at + 8]);
      t.hasPose = t.xGMm.allFinite() && t.Q.coeffs().allFinite();
      row.truth = t;
    }
    at += kSessionTruthColumns.size();
  }
  if (layout.hasRawImu) {
    s.hasRawImu = true;
    s.gyroRawDps = {v[at], v[at + 1], v[at + 2]};
    s.accRawG = {v[at + 3], v[at + 4], v[at + 5]};
    at += kSessionRawImuColumns.size();
  }
  // nan,nan is a row the loop gave no command (session_row.h).
  if (layout.hasCommand && !(std::isnan(v[at]) && std::isnan(v[at + 1]))) {
    row.commandMm = Eigen::Vector2d(v[at], v[at + 1]);
  }
  return row;
}

}  // namespace

SamplesCsv parseSamplesCsv(std::string_view text) {
  // Lines, each with whether it ended in a newline.
  std::vector<std::string_view> lines;
  bool lastTerminated = true;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) {
      lines.push_back(text.substr(start));
      lastTerminated = false;
      break;
    }
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  if (lines.empty()) return refuse(1, "the file is empty; expected the header line");

  const auto header = splitFields(lines[0]);
  const HeaderLayout layout = readHeader(header);
  if (!layout.error.empty()) return refuse(1, layout.error);

  SamplesCsv result;
  result.hasTruth = layout.hasModelXc || layout.hasTruth;
  result.legacyTruth = layout.hasModelXc;
  result.hasRawImu = layout.hasRawImu;
  result.hasCommand = layout.hasCommand;
  std::size_t last = lines.size();
  if (!lastTerminated && lines.size() > 1) {
    --last;
    result.tornLastLine = true;
    result.note = "line " + std::to_string(lines.size()) +
                  " has no line end (the write was cut short); skipped it";
  }
  std::vector<double> values(header.size());
  for (std::size_t i = 1; i < last; ++i) {
    const int lineNo = static_cast<int>(i + 1);
    if (trim(lines[i]).empty()) return refuse(lineNo, "empty line inside the samples");
    const auto fields = splitFields(lines[i]);
    if (fields.size() != header.size()) {
      return refuse(lineNo, "expected " + std::to_string(header.size()) + " fields, found " +
                                std::to_string(fields.size()));
    }
    for (std::size_t f = 0; f < fields.size(); ++f) {
      if (!parseNumber(fields[f], values[f])) {
        return refuse(lineNo, "column " + std::string(header[f]) + ": \"" + std::string(fields[f]) +
                                  "\" is not a number");
      }
    }
    // from_chars reads "nan" and "inf", fine for the measurements but not for the clock: replay
    // paces and seeks by t_s.
    if (!std::isfinite(values[0])) {
      return refuse(lineNo, "t_s: \"" + std::string(fields[0]) + "\" is not a finite time");
    }
    if (!result.rows.empty() && !(values[0] > result.rows.back().sample.tS)) {
      return refuse(lineNo, "t_s does not increase (" + std::string(fields[0]) + " after " +
                                std::to_string(result.rows.back().sample.tS) + ")");
    }
    result.rows.push_back(rowFrom(values, layout));
  }
  result.ok = true;
  return result;
}

RecordedSession readSession(const std::filesystem::path& dir) {
  RecordedSession s;
  s.dir = dir;
  const auto readAll = [](const std::filesystem::path& p, std::string& out) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    out = ss.str();
    return true;
  };
  std::string text;
  if (!std::filesystem::is_directory(dir)) {
    s.error = dir.string() + " is not a session folder (no such directory)";
    return s;
  }
  if (!readAll(dir / "session.json", text)) {
    s.error = "cannot read " + (dir / "session.json").string();
    return s;
  }
  ManifestRead manifest = parseManifest(text);
  if (!manifest.manifest) {
    s.error = (dir / "session.json").string() + ": " + manifest.error;
    return s;
  }
  s.manifest = std::move(*manifest.manifest);
  if (!readAll(dir / "samples.csv", text)) {
    s.error = "cannot read " + (dir / "samples.csv").string();
    return s;
  }
  s.samples = parseSamplesCsv(text);
  if (!s.samples.ok) {
    s.error = (dir / "samples.csv").string() + " is damaged at " + s.samples.error;
    return s;
  }
  s.ok = true;
  return s;
}

}  // namespace ballcloth::device
