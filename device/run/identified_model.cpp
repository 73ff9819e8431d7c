#include "device/run/identified_model.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "device/common/atomic_file.h"
#include "model/number_text.h"

namespace ballcloth::device {

namespace {

[[noreturn]] void refuse(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}

const nlohmann::json& field(const nlohmann::json& j, const std::string& name) {
  if (!j.contains(name)) refuse(name, "missing");
  return j.at(name);
}

double number(const nlohmann::json& j, const std::string& name, const std::string& path) {
  if (!j.contains(name)) refuse(path, "missing");
  const nlohmann::json& v = j.at(name);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    refuse(path, "expected a finite number, found " + v.dump());
  }
  return v.get<double>();
}

template <int N>
Eigen::Matrix<double, N, 1> vectorOf(const nlohmann::json& v, const std::string& path) {
  if (!v.is_array() || v.size() != N) {
    refuse(path, "expected an array of " + std::to_string(N) + " numbers, found " + v.dump());
  }
  Eigen::Matrix<double, N, 1> r;
  for (int i = 0; i < N; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) {
      refuse(path, "expected an array of " + std::to_string(N) + " numbers, found " + v.dump());
    }
    r[i] = v[i].get<double>();
  }
  return r;
}

template <int N>
Eigen::Matrix<double, N, 1> vector(const nlohmann::json& j, const std::string& name,
                                   const std::string& path) {
  return vectorOf<N>(field(j, name), path);
}

template <typename V>
nlohmann::json array(const V& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

}  // namespace

std::optional<std::string> validate(const IdentifiedModel& m) {
  using model::numberText;
  if (!std::isfinite(m.map.k) || m.map.k <= 0.0)
    return "k: must be > 0, got " + numberText(m.map.k);
  if (!m.map.B.allFinite()) return "B: must be finite";
  for (int c = 0; c < 2; ++c) {
    if (std::abs(m.map.B.col(c).norm() - 1.0) > 1e-6) {
      return "B: column " + std::to_string(c + 1) + " must be a unit vector";
    }
  }
  if (std::abs(m.map.B.determinant()) < 1e-3) return "B: its columns are parallel";
  if (!std::isfinite(m.spinEfficiency) || m.spinEfficiency <= 0.0 || m.spinEfficiency > 2.0) {
    return "spin_efficiency: must be in (0, 2], got " + numberText(m.spinEfficiency);
  }
  if (!std::isfinite(m.lagS) || m.lagS < 0.0 || m.lagS > 1.0) {
    return "lag_s: must be in [0, 1] s, got " + numberText(m.lagS);
  }
  if (!std::isfinite(m.kModel) || m.kModel < 0.0) {
    return "k_model: must be >= 0, got " + numberText(m.kModel);
  }
  if (m.slipIndicator && (!std::isfinite(*m.slipIndicator) || *m.slipIndicator < 0.0)) {
    return "slip_indicator: must be >= 0, got " + numberText(*m.slipIndicator);
  }
  return std::nullopt;
}

nlohmann::json toJson(const IdentifiedModel& m) {
  nlohmann::json j;
  j["format"] = std::string(kIdentifiedModelFormat);
  j["version"] = kIdentifiedModelVersion;
  j["k"] = m.map.k;
  j["B"] = {array(Eigen::Vector2d(m.map.B.row(0).transpose())),
            array(Eigen::Vector2d(m.map.B.row(1).transpose()))};
  j["k_model"] = m.kModel;
  j["gain_ratio"] = m.gainRatio();
  j["spin_efficiency"] = m.spinEfficiency;
  j["lag_s"] = m.lagS;
  j["gyro_bias_dps"] = m.gyroBiasDps ? array(*m.gyroBiasDps) : nlohmann::json(nullptr);
  j["residual_mm"] = m.residualMm;
  j["samples"] = m.samples;
  j["duration_s"] = m.durationS;
  j["session"] = m.session;
  nlohmann::json se;
  se["k"] = m.kStdError;
  se["B_column_deg"] = array(m.columnStdErrorDeg);
  se["spin_efficiency"] = m.spinEfficiencyStdError;
  se["lag_s"] = m.lagStdErrorS;
  se["gyro_bias_dps"] = m.gyroBiasDps ? array(m.gyroBiasStdErrorDps) : nlohmann::json(nullptr);
  j["std_error"] = se;
  j["slip_indicator"] =
      m.slipIndicator ? nlohmann::json(*m.slipIndicator) : nlohmann::json(nullptr);
  return j;
}

IdentifiedModel identifiedModelFromJson(const nlohmann::json& j) {
  if (!j.is_object()) refuse("identified model", "expected an object, found " + j.dump());
  const nlohmann::json& format = field(j, "format");
  if (!format.is_string() || format.get<std::string>() != kIdentifiedModelFormat) {
    refuse("format",
           "expected \"" + std::string(kIdentifiedModelFormat) + "\", found " + format.dump());
  }
  const nlohmann::json& version = field(j, "version");
  if (!version.is_number_integer() || version.get<std::int64_t>() < 1 ||
      version.get<std::int64_t>() > kIdentifiedModelVersion) {
    refuse("version", "this program reads version " + std::to_string(kIdentifiedModelVersion) +
                          ", found " + version.dump());
  }
  IdentifiedModel m;
  m.map.k = number(j, "k", "k");
  const nlohmann::json& B = field(j, "B");
  if (!B.is_array() || B.size() != 2) refuse("B", "expected two rows of two numbers");
  for (int r = 0; r < 2; ++r) {
    m.map.B.row(r) = vectorOf<2>(B[r], "B").transpose();
  }
  for (int c = 0; c < 2; ++c) {
    m.columnDeg[c] = std::atan2(m.map.B(1, c), m.map.B(0, c)) * 180.0 / std::numbers::pi;
  }
  m.kModel = number(j, "k_model", "k_model");
  m.spinEfficiency = number(j, "spin_efficiency", "spin_efficiency");
  m.lagS = number(j, "lag_s", "lag_s");
  if (!field(j, "gyro_bias_dps").is_null())
    m.gyroBiasDps = vector<3>(j, "gyro_bias_dps", "gyro_bias_dps");
  m.residualMm = number(j, "residual_mm", "residual_mm");
  const nlohmann::json& samples = field(j, "samples");
  if (!samples.is_number_integer() || samples.get<std::int64_t>() < 0 ||
      samples.get<std::int64_t>() > (std::int64_t{1} << 31) - 1) {
    refuse("samples", "expected a whole number, found " + samples.dump());
  }
  m.samples = samples.get<int>();
  m.durationS = number(j, "duration_s", "duration_s");
  const nlohmann::json& session = field(j, "session");
  if (!session.is_string()) refuse("session", "expected a string, found " + session.dump());
  m.session = session.get<std::string>();
  const nlohmann::json& se = field(j, "std_error");
  if (!se.is_object()) refuse("std_error", "expected an object, found " + se.dump());
  m.kStdError = number(se, "k", "std_error.k");
  m.columnStdErrorDeg = vector<2>(se, "B_column_deg", "std_error.B_column_deg");
  m.spinEfficiencyStdError = number(se, "spin_efficiency", "std_error.spin_efficiency");
  m.lagStdErrorS = number(se, "lag_s", "std_error.lag_s");
  if (m.gyroBiasDps) {
    m.gyroBiasStdErrorDps = vector<3>(se, "gyro_bias_dps", "std_error.gyro_bias_dps");
  }
  if (j.contains("slip_indicator") && !j.at("slip_indicator").is_null()) {
    m.slipIndicator = number(j, "slip_indicator", "slip_indicator");
  }
  if (auto e = validate(m)) throw std::invalid_argument(*e);
  return m;
}

std::string saveIdentifiedModel(const IdentifiedModel& m, const std::string& path) {
  if (auto e = validate(m)) return "not saving an invalid identified model: " + *e;
  return writeFileAtomically(path, toJson(m).dump(2) + "\n");
}

IdentifiedModel loadIdentifiedModel(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read identified model " + path);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return identifiedModelFromJson(nlohmann::json::parse(text.str()));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("identified model " + path + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("identified model " + path + ": " + e.what());
  }
}

}  // namespace ballcloth::device
