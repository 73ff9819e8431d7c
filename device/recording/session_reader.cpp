#include "device/recording/session_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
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

std::string expectedHeader(bool withModel) {
  std::string h;
  for (auto c : kSessionColumns) h += (h.empty() ? "" : ",") + std::string(c);
  if (withModel) {
    for (auto c : kSessionModelColumns) h += "," + std::string(c);
  }
  return h;
}

SessionRow rowFrom(const std::vector<double>& v, bool hasModelXc, bool hasRawImu) {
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
  if (hasModelXc) {
    s.hasModelXc = true;
    s.XcModelMm = {v[18], v[19]};
  }
  if (hasRawImu) {
    const std::size_t at = hasModelXc ? 20 : 18;
    s.hasRawImu = true;
    s.gyroRawDps = {v[at], v[at + 1], v[at + 2]};
    s.accRawG = {v[at + 3], v[at + 4], v[at + 5]};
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
  // The base columns, then the optional groups in their order: model Xc, raw IMU.
  const auto groupAt = [&](std::size_t at, auto group) {
    if (header.size() < at + group.size()) return false;
    for (std::size_t i = 0; i < group.size(); ++i) {
      if (header[at + i] != group[i]) return false;
    }
    return true;
  };
  const bool hasModelXc = groupAt(kSessionColumns.size(), kSessionModelColumns);
  const std::size_t rawAt = kSessionColumns.size() + (hasModelXc ? kSessionModelColumns.size() : 0);
  const bool hasRawImu = groupAt(rawAt, kSessionRawImuColumns);
  const std::size_t columns = rawAt + (hasRawImu ? kSessionRawImuColumns.size() : 0);
  bool headerOk = header.size() == columns;
  for (std::size_t i = 0; headerOk && i < kSessionColumns.size(); ++i) {
    headerOk = header[i] == kSessionColumns[i];
  }
  if (!headerOk) {
    return refuse(1, "not a ballcloth samples header; expected \"" + expectedHeader(false) +
                         "\" (optionally followed by ,Xc_model_mm,Yc_model_mm and then by "
                         ",gyro_raw_x_dps,...,acc_raw_z_g)");
  }

  SamplesCsv result;
  result.hasModelXc = hasModelXc;
  result.hasRawImu = hasRawImu;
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
    result.rows.push_back(rowFrom(values, hasModelXc, hasRawImu));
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
