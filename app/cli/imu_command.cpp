// ballcloth-cli imu: bench bring-up of the WitMotion IMU in the ball (device/witmotion/imu_setup.h,
// docs/hardware.md sections 6.4 and 6.6): what arrives (info), the output rate (set-rate), the baud
// rate (set-baud), the gyro bias at rest (bias) and the sensor's mounting tilt (level).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <tuple>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "app/common/numeric_options.h"
#include "device/transport/open_transport.h"
#include "device/witmotion/commands.h"
#include "device/witmotion/imu_setup.h"

namespace ballcloth::cli {
namespace {

struct ImuCommandOptions {
  std::string port;
  int baud = 0;  // 0: detect
  bool json = false;
  double listenS = 1.0;
  int rateHz = 0;
  int newBaud = 0;
  double seconds = 5.0;
  double maxDeviationDps = device::wit::RestLimits{}.maxGyroDeviationDps;
};

std::string frameName(std::uint8_t type) {
  switch (type) {
    case device::wit::frame_type::kAcceleration:
      return "acceleration";
    case device::wit::frame_type::kAngularVelocity:
      return "angular_velocity";
    case device::wit::frame_type::kAngle:
      return "angle";
    default: {
      char buf[8];
      std::snprintf(buf, sizeof buf, "0x%02X", type);
      return buf;
    }
  }
}

nlohmann::json listenJson(const device::wit::ImuListen& l, int baud) {
  nlohmann::json frames = nlohmann::json::object();
  for (const auto& [type, count] : l.frames) frames[frameName(type)] = count;
  return {{"baud", baud},
          {"rate_hz", l.rateHz},
          {"nearest_rate_hz", l.nearestRateHz},
          {"seconds", l.seconds},
          {"frames", frames},
          {"checksum_errors", l.parser.checksumErrors},
          {"discarded_bytes", l.parser.discardedBytes},
          {"resyncs", l.parser.resyncs}};
}

void printListen(std::ostream& out, const device::wit::ImuListen& l, int baud) {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.1f", l.rateHz);
  out << "baud: " << baud << "\n"
      << "output rate: " << rate << " Hz (nearest setting " << l.nearestRateHz << " Hz)\n"
      << "frames in " << l.seconds << " s:";
  if (l.frames.empty()) out << " none";
  for (const auto& [type, count] : l.frames) out << " " << frameName(type) << " " << count;
  out << "\nparser: " << l.parser.checksumErrors << " checksum errors, " << l.parser.discardedBytes
      << " discarded bytes, " << l.parser.resyncs << " resyncs\n";
}

enum class ImuAction { kInfo, kSetRate, kSetBaud, kBias, kLevel };

int runImu(ImuAction what, const ImuCommandOptions& o, Io& io) {
  const auto fail = [&](const std::string& message, int status) {
    return reportFailure(io, "imu", message, status, o.json);
  };
  if (o.listenS <= 0.0 || !std::isfinite(o.listenS)) {
    return fail("--listen-seconds must be positive", kExitUsage);
  }
  if (what == ImuAction::kSetRate && !device::wit::outputRateForHz(o.rateHz)) {
    return fail("set-rate HZ must be 10, 50, 100 or 200, got " + std::to_string(o.rateHz),
                kExitUsage);
  }
  if (what == ImuAction::kSetBaud && !device::wit::baudCommand(o.newBaud)) {
    return fail("set-baud B must be 4800, 9600, 19200, 38400, 57600, 115200 or 230400, got " +
                    std::to_string(o.newBaud),
                kExitUsage);
  }
  auto transport = device::makeTransport(o.port);
  int baud = 0;
  if (std::string e = device::wit::openImu(*transport, o.baud, &baud); !e.empty()) {
    return fail(e, kExitFailure);
  }
  const device::Clock& clock = *device::steadyClock();
  switch (what) {
    case ImuAction::kInfo: {
      const device::wit::ImuListen l = device::wit::listenImu(*transport, o.listenS, clock);
      if (o.json) {
        printJson(io.out, listenJson(l, baud));
      } else {
        printListen(io.out, l, baud);
      }
      return kExitOk;
    }
    case ImuAction::kSetRate:
    case ImuAction::kSetBaud: {
      const device::wit::ImuCommandResult r =
          what == ImuAction::kSetRate
              ? device::wit::setImuOutputRate(*transport, o.rateHz, clock, o.listenS)
              : device::wit::setImuBaud(*transport, o.newBaud, clock, o.listenS);
      if (!r.ok()) return fail(r.error, kExitFailure);
      if (o.json) {
        printJson(io.out, listenJson(r.listen, r.baud));
      } else {
        io.out << (what == ImuAction::kSetRate ? "output rate set and saved\n"
                                               : "baud rate set and saved\n");
        printListen(io.out, r.listen, r.baud);
      }
      return kExitOk;
    }
    case ImuAction::kBias:
    case ImuAction::kLevel: {
      if (!(o.seconds > 0.0) || !std::isfinite(o.seconds)) {
        return fail("--seconds must be positive", kExitUsage);
      }
      device::wit::RestLimits limits;
      limits.maxGyroDeviationDps = o.maxDeviationDps;
      const device::wit::RestResult r =
          device::wit::measureRest(*transport, o.seconds, clock, limits);
      if (!r.ok()) return fail(r.error, kExitFailure);
      if (what == ImuAction::kBias) {
        if (o.json) {
          printJson(io.out, {{"bias_dps", toJson(r.biasDps)},
                             {"std_dps", toJson(r.stdDps)},
                             {"samples", r.samples}});
        } else {
          io.out << "gyro bias: " << formatVector(r.biasDps, 3) << " deg/s\n"
                 << "standard deviation: " << formatVector(r.stdDps, 3) << " deg/s\n"
                 << "samples: " << r.samples << "\n";
        }
      } else if (o.json) {
        printJson(io.out, {{"roll_deg", r.tilt.rollDeg},
                           {"pitch_deg", r.tilt.pitchDeg},
                           {"acc_g", toJson(r.meanAccG)},
                           {"samples", r.samples}});
      } else {
        char buf[96];
        std::snprintf(buf, sizeof buf, "mounting tilt: roll %.2f deg, pitch %.2f deg\n",
                      r.tilt.rollDeg, r.tilt.pitchDeg);
        io.out << buf << "mean acceleration: " << formatVector(r.meanAccG, 4) << " g\n"
               << "samples: " << r.samples << "\n";
      }
      return kExitOk;
    }
  }
  return kExitFailure;
}

}  // namespace

void addImuCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ImuCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "imu", "Bring up the WitMotion IMU: what it sends, its rate and baud, gyro bias and tilt");
  sub->require_subcommand(1);
  sub->add_option("--imu-port", opts->port, "serial port of the IMU")->required();
  sub->add_option("--baud", opts->baud, "the IMU's baud rate now; 0 or absent: detect it")
      ->check(app::atLeastZero());
  sub->add_flag("--json", opts->json, "print the result as JSON");
  sub->add_option("--listen-seconds", opts->listenS,
                  "how long info, set-rate and set-baud listen to the frames, s")
      ->capture_default_str();
  const auto bind = [&action, opts](CLI::App* s, ImuAction what) {
    s->callback([&action, opts, what] {
      action = [opts, what](Io& io) { return runImu(what, *opts, io); };
    });
  };
  bind(sub->add_subcommand("info", "detected baud, output rate, frame types and counters"),
       ImuAction::kInfo);
  CLI::App* rate = sub->add_subcommand("set-rate", "set the output rate (unlock, set, save)");
  rate->add_option("HZ", opts->rateHz, "10, 50, 100 or 200")->required();
  bind(rate, ImuAction::kSetRate);
  CLI::App* baud = sub->add_subcommand(
      "set-baud", "set the baud rate (unlock, set, save), then detect it again at the new rate");
  baud->add_option("B", opts->newBaud, "4800, 9600, 19200, 38400, 57600, 115200 or 230400")
      ->required();
  bind(baud, ImuAction::kSetBaud);
  for (auto [name, help, what] :
       {std::tuple{"bias", "mean gyro at rest and its standard deviation, deg/s", ImuAction::kBias},
        std::tuple{"level", "the accelerometer's roll and pitch at rest: the IMU's mounting tilt",
                   ImuAction::kLevel}}) {
    CLI::App* s = sub->add_subcommand(name, help);
    s->add_option("--seconds", opts->seconds, "how long to measure, s")->capture_default_str();
    s->add_option("--max-deviation-dps", opts->maxDeviationDps,
                  "a gyro reading further than this from the mean means the ball moved, deg/s")
        ->capture_default_str()
        ->check(app::positive());
    bind(s, what);
  }
}

}  // namespace ballcloth::cli
