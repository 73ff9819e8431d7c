#include "device/run/identified_model.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "model/spin_plan.h"

namespace ballcloth::device {
namespace {

IdentifiedModel sample() {
  IdentifiedModel m;
  m.map = {0.65, model::idealB()};
  m.kStdError = 0.004;
  m.columnDeg = {30.0, 150.0};
  m.columnStdErrorDeg = {0.3, 0.4};
  m.kModel = 0.72;
  m.spinEfficiency = 0.6;
  m.spinEfficiencyStdError = 0.01;
  m.lagS = 0.03;
  m.lagStdErrorS = 0.001;
  m.gyroBiasDps = Eigen::Vector3d(0.1, -0.2, 0.3);
  m.gyroBiasStdErrorDps = {0.01, 0.02, 0.03};
  m.residualMm = 0.4;
  m.samples = 1501;
  m.durationS = 30.0;
  m.session = "/tmp/s";
  m.slipIndicator = 0.91;
  return m;
}

TEST(IdentifiedModel, JsonRoundTripsEveryField) {
  const IdentifiedModel m = sample();
  const nlohmann::json j = toJson(m);
  EXPECT_NEAR(j.at("gain_ratio").get<double>(), 0.65 / 0.72, 1e-15);
  const IdentifiedModel back = identifiedModelFromJson(j);
  EXPECT_EQ(back.map.k, m.map.k);
  EXPECT_EQ(back.map.B, m.map.B);
  EXPECT_NEAR(back.columnDeg[0], 30.0, 1e-12);  // from B itself
  EXPECT_NEAR(back.columnDeg[1], 150.0, 1e-12);
  EXPECT_EQ(back.columnStdErrorDeg, m.columnStdErrorDeg);
  EXPECT_EQ(back.spinEfficiency, m.spinEfficiency);
  EXPECT_EQ(back.lagS, m.lagS);
  EXPECT_EQ(*back.gyroBiasDps, *m.gyroBiasDps);
  EXPECT_EQ(back.gyroBiasStdErrorDps, m.gyroBiasStdErrorDps);
  EXPECT_EQ(back.samples, m.samples);
  EXPECT_EQ(back.session, m.session);
  EXPECT_EQ(toJson(back), j);

  IdentifiedModel noBias = m;
  noBias.gyroBiasDps.reset();
  EXPECT_TRUE(toJson(noBias).at("gyro_bias_dps").is_null());
  EXPECT_FALSE(identifiedModelFromJson(toJson(noBias)).gyroBiasDps.has_value());

  EXPECT_EQ(*back.slipIndicator, 0.91);
  // A file from before the slip indicator reads without one; null is none too.
  nlohmann::json older = j;
  older.erase("slip_indicator");
  EXPECT_FALSE(identifiedModelFromJson(older).slipIndicator.has_value());
  older["slip_indicator"] = nullptr;
  EXPECT_FALSE(identifiedModelFromJson(older).slipIndicator.has_value());
}

TEST(IdentifiedModel, RefusesNamingTheField) {
  const nlohmann::json good = toJson(sample());
  const auto refusal = [](const nlohmann::json& j) {
    try {
      identifiedModelFromJson(j);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  nlohmann::json j = good;
  j.erase("lag_s");
  EXPECT_EQ(refusal(j), "lag_s: missing");
  j = good;
  j["version"] = 2;
  EXPECT_NE(refusal(j).find("version"), std::string::npos);
  j = good;
  j["format"] = "ballcloth-session";
  EXPECT_NE(refusal(j).find("format"), std::string::npos);
  j = good;
  j["B"] = {{1.0, 1.0}, {0.0, 0.0}};
  EXPECT_NE(refusal(j).find("B"), std::string::npos);
  j = good;
  j["spin_efficiency"] = -0.5;
  EXPECT_NE(refusal(j).find("spin_efficiency"), std::string::npos);
  j = good;
  j["std_error"].erase("k");
  EXPECT_EQ(refusal(j), "std_error.k: missing");
  j = good;
  j["slip_indicator"] = "high";
  EXPECT_NE(refusal(j).find("slip_indicator"), std::string::npos);
  j["slip_indicator"] = -0.1;
  EXPECT_NE(refusal(j).find("slip_indicator"), std::string::npos);
}

TEST(IdentifiedModel, SavesAndLoadsAFile) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("ballcloth-identified-" + std::to_string(::getpid()) + ".json"))
                               .string();
  ASSERT_EQ(saveIdentifiedModel(sample(), path), "");
  EXPECT_EQ(toJson(loadIdentifiedModel(path)), toJson(sample()));
  std::ofstream(path) << "{\"format\": ";
  EXPECT_THROW(loadIdentifiedModel(path), std::runtime_error);
  std::filesystem::remove(path);
  EXPECT_THROW(loadIdentifiedModel(path), std::runtime_error);
  IdentifiedModel bad = sample();
  bad.map.k = 0.0;
  EXPECT_NE(saveIdentifiedModel(bad, path).find("k"), std::string::npos);
}

}  // namespace
}  // namespace ballcloth::device
