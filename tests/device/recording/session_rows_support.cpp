#include "tests/device/recording/session_rows_support.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace ballcloth::device {

SessionRow makeTestRow(int i) {
  SessionRow r;
  Sample& s = r.sample;
  s.tS = 0.02 * (i + 1);
  s.zCmdMm = {std::sin(0.1 * i) * 12.345678901234, -0.1 * i};
  s.zMm = {s.zCmdMm.x() - 1e-7, s.zCmdMm.y() + 3e-9};
  s.gyroDps = {1.0 / 3.0 * i, -2.5, 1e-300};
  s.accG = {0.01, -0.02, 0.999};
  s.anglesDeg = {1.5, -2.25, 179.999};
  s.hasImu = true;
  PlantTruth t;
  t.XcMm = {0.1 * i, -0.2 * i};
  t.xGMm = {0.3 * i, 1.0 / 7.0 * i, -37.25 + 1e-9 * i};
  t.Q = Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d(1, 2, 3).normalized()));
  r.truth = t;
  r.XcrMm = {10.0 * std::cos(0.3 * i), -10.0 * std::sin(0.3 * i)};
  r.XceMm = {r.XcrMm.x() + 0.01, r.XcrMm.y() - 0.02};
  return r;
}

std::filesystem::path freshTestDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("ballcloth-rec-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expectSameRow(const SessionRow& got, const SessionRow& want) {
  EXPECT_EQ(got.sample.tS, want.sample.tS);
  EXPECT_EQ(got.sample.zCmdMm, want.sample.zCmdMm);
  EXPECT_EQ(got.sample.zMm, want.sample.zMm);
  EXPECT_EQ(got.sample.gyroDps, want.sample.gyroDps);
  EXPECT_EQ(got.sample.accG, want.sample.accG);
  EXPECT_EQ(got.sample.anglesDeg, want.sample.anglesDeg);
  EXPECT_EQ(got.truth.has_value(), want.truth.has_value());
  if (got.truth && want.truth) {
    EXPECT_EQ(got.truth->XcMm, want.truth->XcMm);
    EXPECT_EQ(got.truth->hasPose, want.truth->hasPose);
    EXPECT_EQ(got.truth->xGMm, want.truth->xGMm);
    EXPECT_EQ(got.truth->Q.coeffs(), want.truth->Q.coeffs());
  }
  EXPECT_EQ(got.XcrMm, want.XcrMm);
  EXPECT_EQ(got.XceMm, want.XceMm);
  EXPECT_EQ(got.commandMm.has_value(), want.commandMm.has_value());
  if (got.commandMm && want.commandMm) {
    EXPECT_EQ(*got.commandMm, *want.commandMm);
  }
}

}  // namespace ballcloth::device
