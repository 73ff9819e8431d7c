// The command line as a whole (app/cli/cli.cpp), walked from the CLI11 app itself so that a new
// command is covered without a new test: every subcommand of a command takes its parent's options
// after it, and no option name is shared with a parent, where it would be ambiguous.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/cli/command.h"
#include "ballcloth_version.h"
#include "tests/app/cli/run_cli_support.h"

namespace ballcloth::cli {
namespace {

std::vector<std::string> optionNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options()) {
    for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : o->get_snames()) names.push_back("-" + n);
  }
  return names;
}

// Every subcommand below the top level, with the path that leads to it.
void collect(CLI::App* app, const std::string& path,
             std::vector<std::pair<std::string, CLI::App*>>& out, bool top) {
  for (CLI::App* sub : app->get_subcommands([](CLI::App*) { return true; })) {
    const std::string subPath = path.empty() ? sub->get_name() : path + " " + sub->get_name();
    if (!top) out.emplace_back(subPath, sub);
    collect(sub, subPath, out, false);
  }
}

TEST(Cli, EverySubcommandOfACommandTakesItsParentsOptions) {
  Action action;
  const auto app = makeCliApp(action);
  std::vector<std::pair<std::string, CLI::App*>> nested;
  collect(app.get(), "", nested, true);
  // imu, calibrate and servo have subcommands today; a command that gains some is walked too.
  ASSERT_GE(nested.size(), 3u + 3u + 6u);
  for (const auto& [path, sub] : nested) {
    EXPECT_TRUE(sub->get_fallthrough()) << path;
    for (const CLI::App* parent = sub->get_parent(); parent != nullptr && parent != app.get();
         parent = parent->get_parent()) {
      for (const std::string& mine : optionNames(*sub)) {
        if (mine == "--help" || mine == "-h") continue;
        for (const std::string& theirs : optionNames(*parent)) {
          EXPECT_NE(mine, theirs) << path << " and " << parent->get_name()
                                  << " both have it: after the subcommand it would be ambiguous";
        }
      }
    }
  }
}

// --version answers without building the commands; after a command it is that command's usage
// error, as it always was.
TEST(Cli, VersionPrintsTheProgramAndItsVersion) {
  const CliResult r = runCliCapture({"--version"});
  EXPECT_EQ(r.status, kExitOk);
  EXPECT_EQ(r.out, std::string("ballcloth-cli ") + kVersion + "\n");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(runCliCapture({"--version", "--help"}).status, kExitOk);
  EXPECT_EQ(runCliCapture({"fit", "--version"}).status, kExitUsage);
}

}  // namespace
}  // namespace ballcloth::cli
