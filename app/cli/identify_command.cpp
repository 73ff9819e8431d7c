// ballcloth-cli identify: the effective model of a recorded run
// (device/run/session_identification.h, docs/model.md section 11): the map's k and B, the spin
// efficiency, the servo lag and the gyro bias, each with its standard error, the fit's residual and
// the slip indicator (docs/model.md section 5.7); --out saves it for `run --identified`.
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "device/recording/session_reader.h"
#include "device/run/session_identification.h"

namespace ballcloth::cli {
namespace {

struct IdentifyOptions {
  std::string sessionDir;
  std::string outFile;
  bool json = false;
};

std::string pm(double value, double stdError, int decimals) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << value << " +- " << stdError;
  return s.str();
}

void printText(std::ostream& out, const device::SessionIdentification& r) {
  const device::IdentifiedModel& m = r.model;
  out << "identified from " << m.session << " (" << m.samples << " IMU samples, " << std::fixed
      << std::setprecision(1) << m.durationS << " s)\n";
  out << "  k (effective)      " << pm(m.map.k, m.kStdError, 4) << "\n";
  out << "  k of the planner   " << std::fixed << std::setprecision(4) << m.kModel
      << "  (gain ratio " << std::setprecision(3) << m.gainRatio()
      << ": roll efficiency and geometry together)\n";
  out << "  B column angles    " << pm(m.columnDeg[0], m.columnStdErrorDeg[0], 2) << " deg, "
      << pm(m.columnDeg[1], m.columnStdErrorDeg[1], 2) << " deg\n";
  out << "  B                  " << formatVector(Eigen::Vector2d(m.map.B.row(0).transpose()), 4)
      << " " << formatVector(Eigen::Vector2d(m.map.B.row(1).transpose()), 4) << "\n";
  out << "  spin efficiency    " << pm(m.spinEfficiency, m.spinEfficiencyStdError, 3) << "\n";
  out << "  servo lag          " << pm(m.lagS * 1000.0, m.lagStdErrorS * 1000.0, 1) << " ms\n";
  if (m.gyroBiasDps) {
    out << "  gyro bias          " << formatVector(*m.gyroBiasDps, 3) << " deg/s +- "
        << formatVector(m.gyroBiasStdErrorDps, 3) << " (from " << std::setprecision(1)
        << r.fit.restS << " s at rest)\n";
  } else {
    out << "  gyro bias          not identified: no rest of at least " << model::kMinRestS
        << " s (taken as 0)\n";
  }
  out << "  residual           " << std::setprecision(3) << m.residualMm << " mm rms\n";
  if (m.slipIndicator) {
    out << "  slip indicator     " << std::setprecision(3) << *m.slipIndicator
        << "  (gyro path / kinematic path: the roll efficiency, and the geometry's gain error)\n";
  } else {
    out << "  slip indicator     not measured: the servos' heights made no kinematic path\n";
  }
}

int runIdentify(const IdentifyOptions& o, Io& io) {
  const auto fail = [&](const std::string& message) {
    return reportFailure(io, "identify", message, kExitFailure, o.json);
  };
  const device::RecordedSession session = device::readSession(o.sessionDir);
  if (!session.ok) return fail(session.error);
  if (session.samples.tornLastLine) {
    io.err << "ballcloth-cli identify: note: " << session.samples.note << "\n";
  }
  const device::SessionIdentification r = device::identifySession(session);
  if (!r.ok) return fail(r.error);
  if (!o.outFile.empty()) {
    if (const std::string e = device::saveIdentifiedModel(r.model, o.outFile); !e.empty()) {
      return fail(e);
    }
  }
  if (o.json) {
    printJson(io.out, device::toJson(r.model));
  } else {
    printText(io.out, r);
    if (!o.outFile.empty()) io.out << "saved to " << o.outFile << "\n";
  }
  return kExitOk;
}

}  // namespace

void addIdentifyCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<IdentifyOptions>();
  CLI::App* sub = app.add_subcommand(
      "identify",
      "Identify the effective model (k, B, spin efficiency, servo lag, gyro bias) from a recorded "
      "session; best from a `run --excite` session");
  sub->add_option("SESSION_DIR", opts->sessionDir, "a session folder made by ballcloth-cli run")
      ->required();
  sub->add_option("--out", opts->outFile,
                  "save the identified model (versioned JSON) for `run --identified FILE`");
  sub->add_flag("--json", opts->json, "print the identified model as JSON");
  sub->callback([opts, &action] { action = [opts](Io& io) { return runIdentify(*opts, io); }; });
}

}  // namespace ballcloth::cli
