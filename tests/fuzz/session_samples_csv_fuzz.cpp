// libFuzzer target for the session CSV reader (device/recording/session_reader.h,
// parseSamplesCsv): the input is the whole samples.csv text. Besides memory errors it checks, and
// traps when one fails:
//   1. a refusal names a line (errorLine >= 1, the message starts with "line N: "), a success none;
//   2. accepted rows have finite, strictly increasing t_s and never outnumber the input's lines;
//   3. round trip: the accepted rows, written again in the shortest exact form (std::to_chars, as
//      the writer does) with the same optional column groups, parse back to the same rows bit for
//      bit (any NaN reads back as a NaN; a row without a command, written nan,nan, without one).
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "device/recording/session_reader.h"

namespace {

using ballcloth::device::SamplesCsv;
using ballcloth::device::SessionRow;

void check(bool property) {
  if (!property) __builtin_trap();
}

// The row's fields in the file's columns: the base ones, then each optional group it has.
std::vector<double> fieldsOf(const SamplesCsv& csv, const SessionRow& r) {
  const auto& s = r.sample;
  std::vector<double> v = {
      s.tS,          s.zCmdMm.x(),    s.zCmdMm.y(),    s.zMm.x(),       s.zMm.y(),
      s.gyroDps.x(), s.gyroDps.y(),   s.gyroDps.z(),   s.accG.x(),      s.accG.y(),
      s.accG.z(),    s.anglesDeg.x(), s.anglesDeg.y(), s.anglesDeg.z(), r.XcrMm.x(),
      r.XcrMm.y(),   r.XceMm.x(),     r.XceMm.y()};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (csv.legacyTruth) v.insert(v.end(), {r.truth->XcMm.x(), r.truth->XcMm.y()});
  if (csv.hasTruth && !csv.legacyTruth) {
    if (!r.truth) {
      v.insert(v.end(), 9, nan);
    } else {
      const auto& t = *r.truth;
      // A pose with a nan in it reads back as none (hasPose false) but keeps what the file held.
      v.insert(v.end(), {t.XcMm.x(), t.XcMm.y(), t.xGMm.x(), t.xGMm.y(), t.xGMm.z(), t.Q.w(),
                         t.Q.x(), t.Q.y(), t.Q.z()});
    }
  }
  if (csv.hasRawImu) {
    v.insert(v.end(), {s.gyroRawDps.x(), s.gyroRawDps.y(), s.gyroRawDps.z(), s.accRawG.x(),
                       s.accRawG.y(), s.accRawG.z()});
  }
  if (csv.hasCommand) {
    v.insert(v.end(), {r.commandMm ? r.commandMm->x() : nan, r.commandMm ? r.commandMm->y() : nan});
  }
  return v;
}

std::string rewrite(const SamplesCsv& csv) {
  std::string text;
  const auto addColumns = [&text](auto group) {
    for (auto c : group) {
      if (!text.empty()) text += ',';
      text += c;
    }
  };
  addColumns(ballcloth::device::kSessionColumns);
  if (csv.legacyTruth) addColumns(ballcloth::device::kSessionModelColumns);
  if (csv.hasTruth && !csv.legacyTruth) addColumns(ballcloth::device::kSessionTruthColumns);
  if (csv.hasRawImu) addColumns(ballcloth::device::kSessionRawImuColumns);
  if (csv.hasCommand) addColumns(ballcloth::device::kSessionCommandColumns);
  text += '\n';
  for (const SessionRow& row : csv.rows) {
    const std::vector<double> values = fieldsOf(csv, row);
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::array<char, 32> buf{};
      const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), values[i]);
      check(ec == std::errc());
      if (i > 0) text += ',';
      text.append(buf.data(), end);
    }
    text += '\n';
  }
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const SamplesCsv csv = ballcloth::device::parseSamplesCsv(text);

  if (!csv.ok) {
    check(csv.errorLine >= 1);
    check(csv.error.rfind("line " + std::to_string(csv.errorLine) + ": ", 0) == 0);
    check(csv.rows.empty());
    return 0;
  }
  check(csv.errorLine == 0 && csv.error.empty());
  std::size_t newlines = 0;
  for (char c : text) newlines += c == '\n' ? 1 : 0;
  check(csv.rows.size() <= newlines);  // the header's line end and one per row
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    check(std::isfinite(csv.rows[i].sample.tS));
    if (i > 0) check(csv.rows[i].sample.tS > csv.rows[i - 1].sample.tS);
  }

  const SamplesCsv again = ballcloth::device::parseSamplesCsv(rewrite(csv));
  check(again.ok && !again.tornLastLine && again.hasTruth == csv.hasTruth &&
        again.legacyTruth == csv.legacyTruth && again.hasRawImu == csv.hasRawImu &&
        again.hasCommand == csv.hasCommand);
  check(again.rows.size() == csv.rows.size());
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    check(again.rows[i].commandMm.has_value() == csv.rows[i].commandMm.has_value());
    const auto a = fieldsOf(csv, csv.rows[i]);
    const auto b = fieldsOf(again, again.rows[i]);
    check(a.size() == b.size());
    for (std::size_t f = 0; f < a.size(); ++f) {
      check((std::isnan(a[f]) && std::isnan(b[f])) ||
            std::memcmp(&a[f], &b[f], sizeof(double)) == 0);
    }
  }
  return 0;
}
