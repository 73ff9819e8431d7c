#include "model/number_text.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <string>

namespace ballcloth::model {
namespace {

constexpr int kSignificant = 3;

std::string nonFinite(double v) {
  if (std::isnan(v)) return "nan";
  return v < 0.0 ? "-inf" : "inf";
}

// std::to_chars, not printf: the C locale of a GUI process may write a decimal comma.
std::string printed(std::chars_format format, int precision, double v) {
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v, format, precision);
  return ec == std::errc() ? std::string(buf.data(), end) : std::string();
}

double parsed(const std::string& s) {
  double v = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

// "1.50" -> "1.5", "2.00" -> "2", "1.50e-07" -> "1.5e-07".
std::string withoutTrailingZeros(std::string s) {
  const std::size_t e = s.find('e');
  std::string exponent = e == std::string::npos ? std::string() : s.substr(e);
  std::string mantissa = s.substr(0, e);
  if (mantissa.find('.') != std::string::npos) {
    while (mantissa.back() == '0') mantissa.pop_back();
    if (mantissa.back() == '.') mantissa.pop_back();
  }
  return mantissa + exponent;
}

}  // namespace

std::string numberText(double v) {
  if (!std::isfinite(v)) return nonFinite(v);
  v += 0.0;  // -0 reads as 0
  if (v == 0.0) return "0";
  const double magnitude = std::fabs(v);
  if (magnitude < 1e-4 || magnitude >= 1e9) {
    return withoutTrailingZeros(printed(std::chars_format::scientific, kSignificant - 1, v));
  }
  // Decimals for 3 significant digits; none once the integer part has that many.
  const int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
  int decimals = std::max(0, kSignificant - 1 - exponent);
  std::string s = printed(std::chars_format::fixed, decimals, v);
  // Rounding may carry into a new digit (9.996 -> "10.00"): one decimal fewer then.
  if (decimals > 0 && std::fabs(parsed(s)) >= std::pow(10.0, exponent + 1)) {
    s = printed(std::chars_format::fixed, --decimals, v);
  }
  if (s == "-0") s = "0";
  return withoutTrailingZeros(s);
}

std::string mmText(double v) {
  if (!std::isfinite(v)) return nonFinite(v);
  std::string s = printed(std::chars_format::fixed, 1, v + 0.0);
  if (s == "-0.0") s = "0.0";
  return s;
}

std::string roundTripText(double v) {
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v + 0.0);
  return ec == std::errc() ? std::string(buf.data(), end) : std::string();
}

}  // namespace ballcloth::model
