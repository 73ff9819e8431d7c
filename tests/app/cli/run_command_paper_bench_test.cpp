// The "paper" bench preset against the paper's measurements of the open-loop method, through
// ballcloth-cli run as a user runs it. The bands are the requirement (docs/model.md, "The
// simulated bench"); the preset is a calibrated model, not data.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "device/recording/session_reader.h"
#include "tests/app/cli/run_cli_support.h"

namespace ballcloth::cli {
namespace {

namespace fs = std::filesystem;

struct PaperRun {
  nlohmann::json summary;
  device::RecordedSession session;
};

PaperRun runOnPaperBench(const std::string& name, std::vector<std::string> plan) {
  const fs::path dir =
      fs::temp_directory_path() / ("ballcloth-paper-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::vector<std::string> args = {"run",          "--simulated", "--bench-preset",
                                   "paper",        "--f",         "0.5",
                                   "--seconds",    "8",           "--time-scale",
                                   "0",            "--json",      "--record-dir",
                                   dir.string()};
  args.insert(args.end(), plan.begin(), plan.end());
  const CliResult run = runCliCapture(args);
  PaperRun r;
  EXPECT_EQ(run.status, 0) << run.err;
  if (run.status != 0) return r;
  r.summary = nlohmann::json::parse(run.out);
  r.session = device::readSession(r.summary["session"].get<std::string>());
  EXPECT_TRUE(r.session.ok) << r.session.error;
  fs::remove_all(dir);
  return r;
}

// Mean distance of the points from their centroid.
double meanRadius(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const auto& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  double sum = 0.0;
  for (const auto& p : points) sum += (p - centre).norm();
  return sum / static_cast<double>(points.size());
}

// Paper: 80 deg planned in four cycles (10 deg/s at 0.5 Hz), 36 deg measured.
TEST(PaperBench, TheDefaultSpinTurnsNearWhatThePaperMeasured) {
  const PaperRun r = runOnPaperBench("spin", {"--spin-deg-s", "10"});
  ASSERT_TRUE(r.summary.contains("net_rotation_deg"));
  const double turned = r.summary["net_rotation_deg"].get<double>();
  std::cout << "paper bench: 10 deg/s at 0.5 Hz, 4 cycles: " << turned << " deg\n";
  EXPECT_GE(turned, 30.0);
  EXPECT_LE(turned, 42.0);
  // The session says which bench it was.
  const auto& sim = r.session.manifest.ports->simulated;
  ASSERT_TRUE(sim);
  EXPECT_EQ(sim->bench, *device::benchPreset("paper"));
}

// Paper: the measured orbit radii were slightly smaller than planned.
TEST(PaperBench, TheSpinCirclesComeOutSmallerThanPlanned) {
  for (const char* spin : {"1", "5", "10"}) {
    const PaperRun r = runOnPaperBench(std::string("radius") + spin, {"--spin-deg-s", spin});
    ASSERT_TRUE(r.session.ok);
    std::vector<Eigen::Vector2d> reckoned, planned;
    for (const auto& row : r.session.samples.rows) {
      reckoned.push_back(row.XceMm);
      planned.push_back(row.XcrMm);
    }
    const double shortfall = 1.0 - meanRadius(reckoned) / meanRadius(planned);
    std::cout << "paper bench: " << spin << " deg/s, radius " << meanRadius(reckoned)
              << " mm against " << meanRadius(planned) << " mm planned, shortfall "
              << 100.0 * shortfall << " %\n";
    EXPECT_GE(shortfall, 0.05) << spin << " deg/s";
    EXPECT_LE(shortfall, 0.15) << spin << " deg/s";
  }
}

// Paper: 2.62 mm tracking error, the mean over all its orbit experiments (10 mm, 0.5 Hz); the
// ellipse eta = 1 stands in for them here.
TEST(PaperBench, TheEllipseTracksAsBadlyAsThePaperMeasured) {
  const PaperRun r = runOnPaperBench(
      "ellipse", {"--orbit", "ellipse", "--param", "1", "--amplitude", "10"});
  ASSERT_TRUE(r.summary.contains("tracking_error_mm"));
  const double error = r.summary["tracking_error_mm"].get<double>();
  std::cout << "paper bench: ellipse eta 1, 10 mm, 0.5 Hz: tracking error " << error << " mm\n";
  EXPECT_GE(error, 1.5);
  EXPECT_LE(error, 3.5);
}

}  // namespace
}  // namespace ballcloth::cli

namespace ballcloth::cli {
namespace {

TEST(BenchModelFlags, ABadValueExitsTwoNamingTheOptionAndTheOldNameStillWorks) {
  const CliResult bad =
      runCliCapture({"run", "--simulated", "--seconds", "1", "--roll-efficiency", "2"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--roll-efficiency"), std::string::npos) << bad.err;
  const CliResult old = runCliCapture({"run", "--simulated", "--seconds", "1", "--time-scale", "0",
                                       "--rolling-efficiency", "0"});
  EXPECT_EQ(old.status, 2);
  EXPECT_NE(old.err.find("--rolling-efficiency"), std::string::npos) << old.err;
  const CliResult serial = runCliCapture({"run", "--servo-port", "/dev/null", "--imu-port",
                                          "/dev/null", "--seconds", "1", "--bench-preset", "paper"});
  EXPECT_EQ(serial.status, 2);
  EXPECT_NE(serial.err.find("simulated hand"), std::string::npos) << serial.err;
}

}  // namespace
}  // namespace ballcloth::cli
