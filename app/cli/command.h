// The pieces every ballcloth-cli subcommand shares: where output goes, exit statuses, and the
// registration functions, one per *_command.cpp.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <ostream>

#include "model/params.h"

namespace ballcloth::cli {

// Exit statuses are part of the CLI's contract with scripts.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;        // the command ran and failed (I/O, device)
inline constexpr int kExitUsage = 2;          // bad arguments
inline constexpr int kExitNoEquilibrium = 3;  // the model has no answer for this input
inline constexpr int kExitStopped = 130;      // SIGINT or SIGTERM stopped it (128 + SIGINT)

struct Io {
  std::ostream& out;
  std::ostream& err;
};

// What a parsed subcommand will do; returns the exit status.
using Action = std::function<int(Io&)>;

// Adds --a, --A, --R (and --z3 when withZ3) bound to p.
void addParamsOptions(CLI::App& sub, model::Params& p, bool withZ3 = false);

void addEquilibriumCommand(CLI::App& app, Action& action);
void addFitCommand(CLI::App& app, Action& action);
void addInverseCommand(CLI::App& app, Action& action);
void addPlanRotationCommand(CLI::App& app, Action& action);
void addOrbitCommand(CLI::App& app, Action& action);
void addRunCommand(CLI::App& app, Action& action);
void addReplayCommand(CLI::App& app, Action& action);
void addIdentifyCommand(CLI::App& app, Action& action);
void addPortsCommand(CLI::App& app, Action& action);
void addImuCommand(CLI::App& app, Action& action);
void addCalibrateCommand(CLI::App& app, Action& action);
void addSweepCommand(CLI::App& app, Action& action);
void addScanCommand(CLI::App& app, Action& action);
void addServoCommand(CLI::App& app, Action& action);

// The whole command line: every subcommand with its options; the chosen subcommand's callback sets
// action. For runCli() and for tests that walk the options.
std::unique_ptr<CLI::App> makeCliApp(Action& action);

// Parses argv, runs the chosen subcommand and returns the exit status. Never throws.
int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace ballcloth::cli
