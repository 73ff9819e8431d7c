#include <exception>
#include <memory>

#include "app/cli/command.h"
#include "ballcloth_version.h"

namespace ballcloth::cli {

void addParamsOptions(CLI::App& sub, model::Params& p, bool withZ3) {
  sub.add_option("--a", p.a, "fingertip triangle side, mm")->capture_default_str();
  sub.add_option("--A", p.A, "cloth triangle side, mm")->capture_default_str();
  sub.add_option("--R", p.R, "ball radius, mm")->capture_default_str();
  if (withZ3)
    sub.add_option("--z3", p.z3, "height of the fixed back fingertip, mm")->capture_default_str();
}

namespace {

// A parent command's options after one of its subcommands reach the parent: people type
// `imu --imu-port P bias --seconds 3 --json`. CLI11 tries the subcommand's own options first, so
// a name both had would go to the subcommand; tests/app/cli/cli_test.cpp checks that none is
// shared.
void passParentOptionsThrough(CLI::App& command) {
  for (CLI::App* sub : command.get_subcommands([](CLI::App*) { return true; })) {
    sub->fallthrough();
    passParentOptionsThrough(*sub);
  }
}

}  // namespace

std::unique_ptr<CLI::App> makeCliApp(Action& action) {
  auto app = std::make_unique<CLI::App>(
      "ballcloth-cli: the ball-on-cloth model and hand runs, without a screen");
  app->set_version_flag("--version", std::string("ballcloth-cli ") + kVersion);
  app->require_subcommand(1);
  addEquilibriumCommand(*app, action);
  addFitCommand(*app, action);
  addInverseCommand(*app, action);
  addPlanRotationCommand(*app, action);
  addOrbitCommand(*app, action);
  addRunCommand(*app, action);
  addReplayCommand(*app, action);
  addIdentifyCommand(*app, action);
  addPortsCommand(*app, action);
  addImuCommand(*app, action);
  addCalibrateCommand(*app, action);
  addSweepCommand(*app, action);
  addScanCommand(*app, action);
  addServoCommand(*app, action);
  for (CLI::App* command : app->get_subcommands([](CLI::App*) { return true; })) {
    passParentOptionsThrough(*command);
  }
  return app;
}

int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  Action action;
  const std::unique_ptr<CLI::App> made = makeCliApp(action);
  CLI::App& app = *made;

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
