// ballcloth-cli calibrate: the fingertips' zero and direction on the bench
// (device/dynamixel/fingertip_zeroing.h, docs/hardware.md section 5.1), one step per call
// so that a script can do it: jog a fingertip until the cloth is level, record the zero, check each
// servo's direction. The calibration file (--out) is read when it exists and written back merged.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/cli/command_bus.h"
#include "app/cli/json_output.h"
#include "app/common/numeric_options.h"
#include "device/dynamixel/bus_client.h"
#include "device/dynamixel/fingertip_zeroing.h"
#include "device/transport/open_transport.h"

namespace ballcloth::cli {
namespace {

struct CalibrateOptions {
  std::string servoPort;
  int servoBaud = 57600;
  std::string out;
  std::vector<int> servoIds;
  double pinionRadiusMm = 0.0;  // 0: keep the file's (or the default's) mm per tick
  int finger = 0;
  double mm = 0.0;
  std::vector<std::string> confirm;
  bool json = false;
};

enum class CalibrateAction { kZero, kJog, kCheckDirection };

// The calibration to work with: the file's when it exists, with the command line's changes.
std::string startingCalibration(const CalibrateOptions& o, device::dxl::FingertipCalibration& c) {
  if (!o.out.empty() && std::filesystem::exists(o.out)) {
    const device::dxl::CalibrationLoad load = device::dxl::loadCalibration(o.out);
    if (!load.calibration) return load.error + " (fix or remove it, or choose another --out)";
    c = *load.calibration;
  }
  if (!o.servoIds.empty()) {
    if (o.servoIds.size() != 2) return "--servo-ids takes two ids, finger 1's and finger 2's";
    for (std::size_t i = 0; i < 2; ++i) {
      if (o.servoIds[i] < 0 || o.servoIds[i] > 252) return "--servo-ids: an id must be 0..252";
      c.fingers[i].servoId = static_cast<std::uint8_t>(o.servoIds[i]);
    }
  }
  if (o.pinionRadiusMm != 0.0) {
    if (!(o.pinionRadiusMm > 0.0) || !std::isfinite(o.pinionRadiusMm)) {
      return "--pinion-radius-mm must be a positive number";
    }
    for (auto& f : c.fingers) f.mmPerTick = device::dxl::mmPerTickForPinionRadius(o.pinionRadiusMm);
  }
  if (auto e = device::dxl::validate(c)) return "calibration: " + *e;
  return {};
}

nlohmann::json moveJson(int finger, const device::dxl::FingerMove& m,
                        const device::dxl::FingerCalibration& f) {
  return {{"finger", finger + 1},          {"from_ticks", m.fromTicks},
          {"goal_ticks", m.goalTicks},     {"present_ticks", m.presentTicks},
          {"moved_ticks", m.movedTicks()}, {"present_mm", f.toMm(m.presentTicks)}};
}

int runCalibrate(CalibrateAction what, const CalibrateOptions& o, Io& io) {
  const auto fail = [&](const std::string& message, int status) {
    return reportFailure(io, "calibrate", message, status, o.json);
  };
  if (what != CalibrateAction::kJog && o.out.empty()) {
    return fail("--out FILE is required: it receives the calibration", kExitUsage);
  }
  std::vector<bool> rose;
  for (const std::string& c : o.confirm) {
    if (c != "up" && c != "down") {
      return fail("--confirm takes up or down for each finger, got \"" + c + "\"", kExitUsage);
    }
    rose.push_back(c == "up");
  }
  if (!rose.empty() && rose.size() != 2) {
    return fail("--confirm takes two answers, finger 1's and finger 2's (e.g. --confirm up,down)",
                kExitUsage);
  }
  if (what == CalibrateAction::kJog &&
      !(std::abs(o.mm) <= device::dxl::ZeroingOptions{}.maxJogMm)) {
    return fail("jog MM must be at most 10 mm either way", kExitUsage);
  }
  device::dxl::FingertipCalibration calibration;
  if (std::string e = startingCalibration(o, calibration); !e.empty()) return fail(e, kExitUsage);

  auto transport = device::makeTransport(o.servoPort);
  if (const device::TransportStatus s = transport->open(o.servoBaud); !s.ok()) {
    return fail(s.message, kExitFailure);
  }
  device::dxl::BusClient bus(std::move(transport), kCommandBusOptions);
  device::dxl::FingertipServos servos(bus, calibration);
  device::dxl::FingertipZeroing zeroing(servos);
  const auto save = [&](const device::dxl::FingertipCalibration& c) {
    return device::dxl::saveCalibration(o.out, c);
  };

  switch (what) {
    case CalibrateAction::kJog: {
      const device::dxl::FingerMove m = zeroing.jog(o.finger - 1, o.mm);
      if (!m.ok()) return fail(m.error, kExitFailure);
      const auto& f = calibration.fingers[static_cast<std::size_t>(o.finger - 1)];
      if (o.json) {
        printJson(io.out, moveJson(o.finger - 1, m, f));
      } else {
        char buf[160];
        std::snprintf(buf, sizeof buf, "finger %d: %d -> %d ticks (goal %d), %.3f mm\n", o.finger,
                      m.fromTicks, m.presentTicks, m.goalTicks, f.toMm(m.presentTicks));
        io.out << buf;
      }
      return kExitOk;
    }
    case CalibrateAction::kZero: {
      const auto present = zeroing.presentTicks();
      if (!present.ok()) {
        return fail("cannot read the fingertips' positions: " + present.status.message,
                    kExitFailure);
      }
      const auto c = device::dxl::withZero(calibration, present.value);
      if (std::string e = save(c); !e.empty()) return fail(e, kExitFailure);
      if (o.json) {
        printJson(io.out, {{"zero_ticks", {present.value[0], present.value[1]}}, {"file", o.out}});
      } else {
        io.out << "zero: finger 1 at " << present.value[0] << " ticks, finger 2 at "
               << present.value[1] << " ticks; written to " << o.out << "\n";
      }
      return kExitOk;
    }
    case CalibrateAction::kCheckDirection: {
      nlohmann::json fingers = nlohmann::json::array();
      device::dxl::FingertipCalibration c = calibration;
      for (int i = 0; i < 2; ++i) {
        const device::dxl::FingerMove m = zeroing.checkDirection(i);
        if (!m.ok()) return fail(m.error, kExitFailure);
        nlohmann::json one = moveJson(i, m, calibration.fingers[static_cast<std::size_t>(i)]);
        if (!rose.empty()) {
          c = device::dxl::withConfirmedDirection(c, i, rose[static_cast<std::size_t>(i)]);
          one["sign"] = c.fingers[static_cast<std::size_t>(i)].sign;
        }
        fingers.push_back(one);
        if (!o.json) {
          io.out << "finger " << i + 1 << ": moved up 2 mm by " << m.movedTicks()
                 << " ticks and back";
          if (!rose.empty()) io.out << "; sign " << c.fingers[static_cast<std::size_t>(i)].sign;
          io.out << "\n";
        }
      }
      if (!rose.empty()) {
        if (std::string e = save(c); !e.empty()) return fail(e, kExitFailure);
        if (!o.json) io.out << "directions written to " << o.out << "\n";
      } else if (!o.json) {
        io.out << "watch the fingertips and run again with --confirm up|down,up|down to record "
                  "which way each one went\n";
      }
      if (o.json) printJson(io.out, {{"fingers", fingers}, {"written", !rose.empty()}});
      return kExitOk;
    }
  }
  return kExitFailure;
}

}  // namespace

void addCalibrateCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<CalibrateOptions>();
  CLI::App* sub = app.add_subcommand(
      "calibrate", "Fingertip zero and direction on the bench: jog, zero, check-direction");
  sub->require_subcommand(1);
  sub->add_option("--servo-port", opts->servoPort, "serial port of the servo bus")->required();
  sub->add_option("--servo-baud", opts->servoBaud, "servo bus baud rate")->capture_default_str();
  sub->add_option("--out", opts->out,
                  "calibration file: read when it exists, written by zero and check-direction");
  sub->add_option("--servo-ids", opts->servoIds, "servo ids of finger 1 and finger 2, e.g. 1,2")
      ->delimiter(',');
  sub->add_option("--pinion-radius-mm", opts->pinionRadiusMm,
                  "pinion pitch radius, mm: sets the mm per tick (2 pi r / 4096)");
  sub->add_flag("--json", opts->json, "print the result as JSON");
  const auto bind = [&action, opts](CLI::App* s, CalibrateAction what) {
    s->callback([&action, opts, what] {
      action = [opts, what](Io& io) { return runCalibrate(what, *opts, io); };
    });
  };
  bind(sub->add_subcommand("zero", "record both fingertips' present ticks as zero in --out"),
       CalibrateAction::kZero);
  CLI::App* jog = sub->add_subcommand("jog", "move a fingertip by MM from where it stands");
  jog->add_option("FINGER", opts->finger, "1 or 2")->required()->check(app::inRange(1, 2));
  jog->add_option("MM", opts->mm, "distance, mm (up is positive), at most 10")->required();
  bind(jog, CalibrateAction::kJog);
  CLI::App* check = sub->add_subcommand(
      "check-direction", "move each fingertip up 2 mm and back, and report the ticks moved");
  check
      ->add_option("--confirm", opts->confirm,
                   "what each fingertip did, finger 1's and 2's: up or down (writes the sign)")
      ->delimiter(',');
  bind(check, CalibrateAction::kCheckDirection);
}

}  // namespace ballcloth::cli
