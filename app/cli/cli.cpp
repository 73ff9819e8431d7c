#include <exception>
#include <memory>
#include <string>
#include <string_view>

#include "app/cli/command.h"
#include "app/common/numeric_options.h"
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

std::string versionText() { return std::string("ballcloth-cli ") + kVersion; }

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
  auto cli = std::make_unique<CLI::App>(
      "ballcloth-cli: the ball-on-cloth model and hand runs, without a screen");
  cli->set_version_flag("--version", versionText());
  cli->require_subcommand(1);
  addEquilibriumCommand(*cli, action);
  addFitCommand(*cli, action);
  addInverseCommand(*cli, action);
  addPlanRotationCommand(*cli, action);
  addOrbitCommand(*cli, action);
  addRunCommand(*cli, action);
  addReplayCommand(*cli, action);
  addIdentifyCommand(*cli, action);
  addPortsCommand(*cli, action);
  addImuCommand(*cli, action);
  addCalibrateCommand(*cli, action);
  addSweepCommand(*cli, action);
  addScanCommand(*cli, action);
  addServoCommand(*cli, action);
  for (CLI::App* command : cli->get_subcommands([](CLI::App*) { return true; })) {
    passParentOptionsThrough(*command);
  }
  app::refuseNonFiniteNumbers(*cli);
  return cli;
}

int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  // `--version` alone (scripts, package checks) needs none of the commands: building every
  // command's options first would be half of its start (docs/architecture.md section 1.1).
  if (argc == 2 && std::string_view(argv[1]) == "--version") {
    out << versionText() << "\n";
    return kExitOk;
  }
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
