// The checks of numbers on the command lines (app/common/numeric_options.h): first on a small app
// of our own, then on every numeric option of every program, enumerated from the programs' CLI11
// apps so that an option added tomorrow is fed nan and inf too.
#include "app/common/numeric_options.h"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/sim/sim_command_line.h"
#ifdef BALLCLOTH_HAVE_GUI_OPTIONS
#include "app/gui/gui_options.h"
#endif

namespace ballcloth::app {
namespace {

// What a parse said: its exit status (0: it went on) and the message.
struct Refusal {
  int status = 0;
  std::string message;
};

struct Small {
  CLI::App app{"small"};
  double x = 0.0;
  int n = 0;
  std::vector<double> v;
  double mm = 0.0;
  std::string text;

  Small() {
    app.add_option("--x", x)->check(atLeastZero());
    app.add_option("--n", n)->check(inRange(1, 5));
    app.add_option("--v", v)->delimiter(',');
    app.add_option("--text", text);
    CLI::App* sub = app.add_subcommand("sub");
    sub->add_option("MM", mm)->check(positive());
    refuseNonFiniteNumbers(app);
  }

  Refusal parse(std::vector<std::string> args) {
    std::reverse(args.begin(), args.end());  // CLI11 takes them last first
    try {
      app.parse(args);
    } catch (const CLI::ParseError& e) {
      return {2, e.what()};
    }
    return {};
  }
};

TEST(NumericOptions, RefuseEveryNonFiniteSpellingNamingTheOption) {
  for (const std::string bad : {"nan", "NaN", "-nan", "inf", "-inf", "INF", "Infinity", "1e999"}) {
    EXPECT_EQ(Small().parse({"--x", bad}).message, "--x: needs a finite number, not " + bad);
    EXPECT_EQ(Small().parse({"--n", bad}).message, "--n: needs a finite number, not " + bad);
    EXPECT_EQ(Small().parse({"--v", "1," + bad}).message, "--v: needs a finite number, not " + bad);
    // A positional that starts with '-' is read as an option and refused as unexpected by CLI11
    // before any check; it never becomes a number either way.
    if (bad[0] != '-') {
      EXPECT_EQ(Small().parse({"sub", bad}).message, "MM: needs a finite number, not " + bad);
    } else {
      EXPECT_EQ(Small().parse({"sub", bad}).status, 2);
    }
  }
  EXPECT_EQ(Small().parse({"--text", "nan"}).status, 0) << "text is not a number";
}

TEST(NumericOptions, TakeFiniteNumbersAndWordTheirRanges) {
  Small ok;
  EXPECT_EQ(ok.parse({"--x", "0", "--n", "5", "--v", "-1,2.5e3", "sub", "0.25"}).status, 0);
  EXPECT_EQ(ok.x, 0.0);
  EXPECT_EQ(ok.v, (std::vector<double>{-1.0, 2500.0}));
  EXPECT_EQ(ok.mm, 0.25);
  EXPECT_EQ(Small().parse({"--x", "-1"}).message, "--x: needs a number of zero or more, not -1");
  EXPECT_EQ(Small().parse({"--n", "6"}).message, "--n: needs a number from 1 to 5, not 6");
  EXPECT_EQ(Small().parse({"sub", "0"}).message, "MM: needs a positive number, not 0");
  // Not a number at all: the option's conversion says so, as it always did.
  EXPECT_NE(Small().parse({"--x", "abc"}).message.find("--x"), std::string::npos);
}

// One program's command line: its numeric options, from its own CLI11 app, and its parse.
struct Program {
  std::string name;
  std::vector<NumericOption> options;
  std::function<Refusal(const std::vector<std::string>&)> parse;
};

Refusal parseCli(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"ballcloth-cli"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int status = cli::runCli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, err.str()};
}

Refusal parseSim(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"ballcloth-sim"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  device::BenchOptions bench;
  std::vector<int> ids;
  const auto status =
      sim::parseSimCommandLine(static_cast<int>(argv.size()), argv.data(), bench, ids, out, err);
  return {status.value_or(0), err.str()};
}

std::vector<Program> programs() {
  std::vector<Program> all;
  cli::Action action;
  all.push_back({"ballcloth-cli", numericOptions(*cli::makeCliApp(action)), parseCli});
  sim::SimArguments simArguments;
  all.push_back(
      {"ballcloth-sim", numericOptions(*sim::makeSimCommandLine(simArguments)), parseSim});
#ifdef BALLCLOTH_HAVE_GUI_OPTIONS
  all.push_back({"ballcloth", gui::guiNumericOptions(), [](const std::vector<std::string>& args) {
                   std::vector<std::string> argv{"ballcloth"};
                   argv.insert(argv.end(), args.begin(), args.end());
                   const gui::GuiOptionsParse p = gui::parseGuiOptions(argv);
                   return Refusal{p.exitStatus, p.error};
                 }});
#endif
  return all;
}

// The arguments that give `option` the value: its subcommands, then the option and the value; a
// positional after the positionals before it in its subcommand (given a valid 1).
std::vector<std::string> argumentsFor(const NumericOption& option,
                                      const std::vector<NumericOption>& all,
                                      const std::string& value) {
  std::vector<std::string> args = option.path;
  if (!option.positional) {
    args.push_back(option.name);
    for (int i = 0; i < option.values; ++i) args.push_back(value);  // e.g. ROLL PITCH
    return args;
  }
  for (const NumericOption& o : all) {
    if (!o.positional || o.path != option.path) continue;
    if (o.name == option.name) break;
    args.push_back("1");
  }
  args.push_back(value);
  return args;
}

TEST(NumericOptions, EveryProgramRefusesNanAndInfInEveryNumericOption) {
  // Enough options that the walk cannot have missed a command's: run and sweep alone have dozens.
  const std::map<std::string, std::size_t> atLeast = {
      {"ballcloth-cli", 80}, {"ballcloth-sim", 15}, {"ballcloth", 2}};
  for (const Program& program : programs()) {
    EXPECT_GE(program.options.size(), atLeast.at(program.name)) << program.name;
    std::printf("[ figure ] %s: %zu numeric options, each fed nan and inf\n", program.name.c_str(),
                program.options.size());
    for (const NumericOption& option : program.options) {
      for (const std::string bad : {"nan", "inf", "-inf", "NaN", "Infinity"}) {
        if (option.positional && bad[0] == '-') continue;  // an option to CLI11 (test above)
        const std::vector<std::string> args = argumentsFor(option, program.options, bad);
        std::string line = program.name;
        for (const std::string& a : args) line += " " + a;
        const Refusal r = program.parse(args);
        EXPECT_EQ(r.status, 2) << line << "\n" << r.message;
        EXPECT_NE(r.message.find(option.name + ": needs a finite number, not " + bad),
                  std::string::npos)
            << line << "\n"
            << r.message;
      }
    }
  }
}

}  // namespace
}  // namespace ballcloth::app
