#include <exception>

#include "app/cli/command.h"
#include "ballcloth_version.h"

namespace ballcloth::cli {

void addParamsOptions(CLI::App& sub, model::Params& p, bool withZ3) {
  sub.add_option("--a", p.a, "fingertip triangle side, mm")->capture_default_str();
  sub.add_option("--A", p.A, "cloth triangle side, mm")->capture_default_str();
  sub.add_option("--R", p.R, "ball radius, mm")->capture_default_str();
  if (withZ3) sub.add_option("--z3", p.z3, "height of the fixed back fingertip, mm")->capture_default_str();
}

int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"ballcloth-cli: the ball-on-cloth model and hand runs, without a screen"};
  app.set_version_flag("--version", std::string("ballcloth-cli ") + kVersion);
  app.require_subcommand(1);
  Action action;
  addEquilibriumCommand(app, action);
  addFitCommand(app, action);
  addInverseCommand(app, action);
  addPlanRotationCommand(app, action);
  addOrbitCommand(app, action);
  addRunCommand(app, action);
  addReplayCommand(app, action);
  addIdentifyCommand(app, action);
  addPortsCommand(app, action);
  addImuCommand(app, action);
  addCalibrateCommand(app, action);
  addSweepCommand(app, action);
  addScanCommand(app, action);
  addServoCommand(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return kExitOk;
  } catch (const CLI::CallForVersion&) {
    out << app.version() << "\n";
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    err << "ballcloth-cli: " << e.what() << "\n"
        << "Run with --help for usage.\n";
    return kExitUsage;
  }
  if (!action) {
    err << "ballcloth-cli: no subcommand chosen\n";
    return kExitUsage;
  }
  Io io{out, err};
  try {
    return action(io);
  } catch (const std::exception& e) {
    err << "ballcloth-cli: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace ballcloth::cli
