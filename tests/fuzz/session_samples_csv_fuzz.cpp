// libFuzzer target for the session CSV reader (device/recording/session_reader.h,
// parseSamplesCsv): the input is the whole samples.csv text. Besides memory errors it checks, and
// traps when one fails:
//   1. a refusal names a line (errorLine >= 1, the message starts with "line N: "), a success none;
//   2. accepted rows have finite, strictly increasing t_s and never outnumber the input's lines;
//   3. round trip: the accepted rows, written again in the shortest exact form (std::to_chars, as
//      the writer does), parse back to the same rows bit for bit (any NaN reads back as a NaN).
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "device/recording/session_reader.h"

namespace {

using ballcloth::device::SamplesCsv;
using ballcloth::device::SessionRow;

void check(bool property) {
  if (!property) __builtin_trap();
}

std::array<double, 20> fieldsOf(const SessionRow& r) {
  const auto& s = r.sample;
  return {s.tS,          s.zCmdMm.x(),    s.zCmdMm.y(),    s.zMm.x(),       s.zMm.y(),
          s.gyroDps.x(), s.gyroDps.y(),   s.gyroDps.z(),   s.accG.x(),      s.accG.y(),
          s.accG.z(),    s.anglesDeg.x(), s.anglesDeg.y(), s.anglesDeg.z(), r.XcrMm.x(),
          r.XcrMm.y(),   r.XceMm.x(),     r.XceMm.y(),     s.XcModelMm.x(), s.XcModelMm.y()};
}

std::string rewrite(const SamplesCsv& csv) {
  std::string text;
  for (auto c : ballcloth::device::kSessionColumns) {
    text += (text.empty() ? "" : ",") + std::string(c);
  }
  if (csv.hasModelXc) {
    for (auto c : ballcloth::device::kSessionModelColumns) text += "," + std::string(c);
  }
  text += '\n';
  const std::size_t n = csv.hasModelXc ? 20 : 18;
  for (const SessionRow& row : csv.rows) {
    const auto values = fieldsOf(row);
    for (std::size_t i = 0; i < n; ++i) {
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
  check(again.ok && !again.tornLastLine && again.hasModelXc == csv.hasModelXc);
  check(again.rows.size() == csv.rows.size());
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const auto a = fieldsOf(csv.rows[i]);
    const auto b = fieldsOf(again.rows[i]);
    for (std::size_t f = 0; f < a.size(); ++f) {
      check((std::isnan(a[f]) && std::isnan(b[f])) ||
            std::memcmp(&a[f], &b[f], sizeof(double)) == 0);
    }
  }
  return 0;
}
