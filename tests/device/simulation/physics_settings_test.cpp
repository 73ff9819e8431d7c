#include "device/simulation/physics_settings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

namespace ballcloth::device {
namespace {

TEST(PhysicsSettings, TheDefaultsAndPresetsAreInRange) {
  EXPECT_FALSE(validate(PhysicsSettings{}));
  for (const char* name : physicsPresetNames()) {
    const auto preset = physicsPreset(name);
    ASSERT_TRUE(preset) << name;
    EXPECT_FALSE(validate(*preset)) << name << ": " << *validate(*preset);
  }
  EXPECT_EQ(*physicsPreset("default"), PhysicsSettings{});
  EXPECT_FALSE(physicsPreset("nonsense"));
  // The fine preset is finer than the default, the coarse one coarser.
  const PhysicsSettings fine = *physicsPreset("fine");
  const PhysicsSettings coarse = *physicsPreset("coarse");
  EXPECT_GT(fine.latticeDivisions, PhysicsSettings{}.latticeDivisions);
  EXPECT_LE(fine.timestepS, PhysicsSettings{}.timestepS);
  EXPECT_LT(coarse.latticeDivisions, PhysicsSettings{}.latticeDivisions);
}

TEST(PhysicsSettings, EverySettingHasAUniqueSnakeCaseKeyAndAnOrderedRange) {
  std::set<std::string> keys;
  for (const auto& i : physicsSettingInfos()) {
    EXPECT_TRUE(keys.insert(i.key).second) << i.key;
    for (const char* c = i.key; *c; ++c) {
      EXPECT_TRUE((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') || *c == '_') << i.key;
    }
    EXPECT_LT(i.min, i.max) << i.key;
    EXPECT_EQ(&info(i.setting), &i);
    const double v = value(PhysicsSettings{}, i.setting);
    EXPECT_GE(v, i.min) << i.key;
    EXPECT_LE(v, i.max) << i.key;
  }
  EXPECT_EQ(toJson(PhysicsSettings{}).size(), keys.size());
}

TEST(PhysicsSettings, EachValueOutOfRangeIsRefusedByName) {
  for (const auto& i : physicsSettingInfos()) {
    const double span = i.max - i.min;
    for (const double bad : {i.min - 0.5 * span - 1.0, i.max + 0.5 * span + 1.0,
                             std::numeric_limits<double>::quiet_NaN()}) {
      PhysicsSettings s;
      setValue(s, i.setting, bad);
      const auto problem = checkPhysicsSettings(s);
      ASSERT_TRUE(problem) << i.key << " = " << bad;
      EXPECT_EQ(problem->setting, i.setting) << i.key;
      EXPECT_EQ(problem->min, i.min);
      EXPECT_EQ(problem->max, i.max);
      const std::string message = *validate(s);
      EXPECT_NE(message.find(i.name), std::string::npos) << message;
      EXPECT_NE(message.find("outside its range"), std::string::npos) << message;
      // The JSON reader refuses it too, naming the key.
      if (std::isfinite(bad)) {
        nlohmann::json j = {
            {i.key, i.integer ? nlohmann::json(std::lround(bad)) : nlohmann::json(bad)}};
        try {
          physicsSettingsFromJson(j);
          ADD_FAILURE() << i.key << " = " << bad << " was accepted";
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find(i.key), std::string::npos) << e.what();
        }
      }
    }
  }
}

TEST(PhysicsSettings, TheRangesEndsAreAccepted) {
  for (const auto& i : physicsSettingInfos()) {
    for (const double ok : {i.min, i.max}) {
      PhysicsSettings s;
      setValue(s, i.setting, ok);
      EXPECT_FALSE(checkPhysicsSettings(s)) << i.key << " = " << ok;
    }
  }
}

TEST(PhysicsSettings, JsonRoundTripKeepsEveryField) {
  PhysicsSettings s;
  s.latticeDivisions = 11;
  s.memberShells = 2;
  s.timestepS = 0.00025;
  s.solverIterations = 77;
  s.solverTolerance = 1e-7;
  s.slidingFriction = 0.5;
  s.torsionalFrictionMm = 1.25;
  s.clothMassKg = 0.003;
  s.nodeDampingNsPerM = 0.01;
  s.nodeArmatureKg = 0.0004;
  s.constraintTimeConstantS = 0.002;
  s.constraintImpedance = 0.99;
  s.ballInertiaFactor = 2.0 / 3.0;
  s.settleDampingPerS = 12.0;
  EXPECT_EQ(physicsSettingsFromJson(toJson(s)), s);
  EXPECT_EQ(physicsSettingsFromJson(toJson(PhysicsSettings{})), PhysicsSettings{});
  // Keys absent keep the base's value.
  const PhysicsSettings partial = physicsSettingsFromJson({{"timestep_s", 0.0002}}, s);
  EXPECT_EQ(partial.timestepS, 0.0002);
  EXPECT_EQ(partial.latticeDivisions, 11);
}

std::string refusal(const nlohmann::json& j) {
  try {
    physicsSettingsFromJson(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PhysicsSettings, JsonRefusesWrongTypesAndUnknownKeysByName) {
  EXPECT_NE(refusal({{"timestep_s", "fast"}}).find("timestep_s"), std::string::npos);
  EXPECT_NE(refusal({{"lattice_divisions", 7.5}}).find("lattice_divisions"), std::string::npos);
  EXPECT_NE(refusal({{"lattice_divisions", 7.5}}).find("whole number"), std::string::npos);
  EXPECT_NE(refusal({{"latice_divisions", 7}}).find("unknown key \"latice_divisions\""),
            std::string::npos);
  EXPECT_NE(refusal(nlohmann::json::array()).find("object"), std::string::npos);
  EXPECT_EQ(refusal({{"sliding_friction", 1}}), "");  // an integer is a number
}

}  // namespace
}  // namespace ballcloth::device
