#include "device/recording/session_writer.h"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
#include <system_error>

#include "ballcloth_version.h"
#include "device/recording/atomic_file.h"

namespace ballcloth::device {

namespace {

std::string utcTimestamp(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::array<char, 64> buf{};
  const std::size_t n = std::strftime(buf.data(), buf.size(), format, &tm);
  return std::string(buf.data(), n);
}

// Shortest text that reads back as the same double (std::to_chars), so recorded figures
// reproduce exactly.
void appendNumber(std::string& line, double v) {
  v += 0.0;  // -0 (e.g. -C sin 0) reads as 0
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  line.append(buf.data(), ec == std::errc() ? end : buf.data());
}

}  // namespace

std::filesystem::path newSessionDir(const std::filesystem::path& parent) {
  const std::string stamp = utcTimestamp("%Y%m%d-%H%M%S");
  std::filesystem::path dir = parent / stamp;
  for (int n = 2; std::filesystem::exists(dir); ++n)
    dir = parent / (stamp + "-" + std::to_string(n));
  return dir;
}

SessionWriter::~SessionWriter() { close(); }

std::string SessionWriter::open(const std::filesystem::path& dir, const SessionInfo& info) {
  close();
  error_.clear();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create the session folder " + dir.string() + ": " + ec.message();
  if (std::filesystem::exists(dir / "samples.csv")) {
    return "the folder " + dir.string() + " already holds a recording; choose another";
  }
  dir_ = dir;
  hasTruth_ = info.hasTruth;
  hasRawImu_ = info.imuCorrection.has_value();
  hasCommand_ = info.hasCommand;
  rows_ = 0;
  durableRows_ = 0;

  manifest_ = SessionManifest{};
  manifest_.programVersion = kVersion;
  manifest_.startTime = utcTimestamp("%Y-%m-%dT%H:%M:%SZ");
  manifest_.parameters = info.parameters;
  manifest_.plan = info.plan;
  manifest_.ports = info.ports;
  manifest_.calibration = info.calibration;
  manifest_.imuCorrection = info.imuCorrection;
  for (auto c : kSessionColumns) manifest_.columns.emplace_back(c);
  if (hasTruth_) {
    for (auto c : kSessionTruthColumns) manifest_.columns.emplace_back(c);
  }
  if (hasRawImu_) {
    for (auto c : kSessionRawImuColumns) manifest_.columns.emplace_back(c);
  }
  if (hasCommand_) {
    for (auto c : kSessionCommandColumns) manifest_.columns.emplace_back(c);
  }
  writeManifest();
  if (!error_.empty()) return error_;

  file_ = std::fopen((dir / "samples.csv").c_str(), "w");
  if (file_ == nullptr) {
    return "cannot create " + (dir / "samples.csv").string() + ": " + std::strerror(errno);
  }
  std::string header;
  for (const std::string& c : manifest_.columns) {
    if (!header.empty()) header += ',';
    header += c;
  }
  header += '\n';
  // Handed to the kernel only: an fsync here would stall the caller (the GUI opens sessions on its
  // UI thread); the first periodic flush puts the header on the disk with the first rows.
  if (std::fputs(header.c_str(), file_) < 0 || std::fflush(file_) != 0) {
    error_ = "writing " + (dir / "samples.csv").string() + " failed: " + std::strerror(errno);
  }
  lastFlush_ = std::chrono::steady_clock::now();
  return error_;
}

bool SessionWriter::append(const SessionRow& row) {
  if (file_ == nullptr) {
    if (error_.empty()) error_ = "the session is not open";
    return false;
  }
  const Sample& s = row.sample;
  const std::array<double, 18> values = {
      s.tS,          s.zCmdMm.x(),    s.zCmdMm.y(),    s.zMm.x(),       s.zMm.y(),
      s.gyroDps.x(), s.gyroDps.y(),   s.gyroDps.z(),   s.accG.x(),      s.accG.y(),
      s.accG.z(),    s.anglesDeg.x(), s.anglesDeg.y(), s.anglesDeg.z(), row.XcrMm.x(),
      row.XcrMm.y(), row.XceMm.x(),   row.XceMm.y()};
  std::string line;
  line.reserve(320);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line += ',';
    appendNumber(line, values[i]);
  }
  if (hasTruth_) {
    // nan for a row without a truth, or for the pose of a truth that has none.
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    PlantTruth none;
    none.XcMm.setConstant(nan);
    const PlantTruth& t = row.truth ? *row.truth : none;
    const bool pose = row.truth && t.hasPose;
    for (double v : {t.XcMm.x(), t.XcMm.y(), pose ? t.xGMm.x() : nan, pose ? t.xGMm.y() : nan,
                     pose ? t.xGMm.z() : nan, pose ? t.Q.w() : nan, pose ? t.Q.x() : nan,
                     pose ? t.Q.y() : nan, pose ? t.Q.z() : nan}) {
      line += ',';
      appendNumber(line, v);
    }
  }
  if (hasRawImu_) {
    // A sample the hand did not correct has raw = what it carries.
    const Eigen::Vector3d& g = s.hasRawImu ? s.gyroRawDps : s.gyroDps;
    const Eigen::Vector3d& a = s.hasRawImu ? s.accRawG : s.accG;
    for (double v : {g.x(), g.y(), g.z(), a.x(), a.y(), a.z()}) {
      line += ',';
      appendNumber(line, v);
    }
  }
  if (hasCommand_) {
    // nan,nan for a row without a command, which the reader takes back as none.
    const Eigen::Vector2d c =
        row.commandMm.value_or(Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
    line += ',';
    appendNumber(line, c.x());
    line += ',';
    appendNumber(line, c.y());
  }
  line += '\n';
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) {
    error_ = "writing " + (dir_ / "samples.csv").string() + " failed: " + std::strerror(errno);
    return false;
  }
  ++rows_;
  flushIfDue();
  return true;
}

void SessionWriter::flushIfDue() {
  if (file_ == nullptr) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - lastFlush_).count() >= flushIntervalS_) flush();
}

bool SessionWriter::flush() {
  lastFlush_ = std::chrono::steady_clock::now();
  if (file_ == nullptr) return false;
  // fflush hands the rows to the kernel (enough for a crash); fsync puts them on the disk (a power
  // cut).
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) {
    error_ = "flushing " + (dir_ / "samples.csv").string() + " failed: " + std::strerror(errno);
    return false;
  }
  durableRows_ = rows_;
  return true;
}

void SessionWriter::close(const std::optional<SessionSummary>& summary) {
  if (file_ == nullptr) return;
  flush();
  std::fclose(file_);
  file_ = nullptr;
  manifest_.endTime = utcTimestamp("%Y-%m-%dT%H:%M:%SZ");
  // Only what reached the disk: after a write error the rows still buffered are not in the file.
  manifest_.rows = error_.empty() ? rows_ : durableRows_;
  if (summary) manifest_.summary = summary;
  writeManifest();
}

void SessionWriter::writeManifest() {
  // Written beside and renamed over, so a crash leaves the old or the new file, never half of one.
  std::string text = toJson(manifest_).dump(2);
  text += '\n';
  if (std::string e = writeFileAtomically((dir_ / "session.json").string(), text); !e.empty()) {
    error_ = std::move(e);
  }
}

}  // namespace ballcloth::device
