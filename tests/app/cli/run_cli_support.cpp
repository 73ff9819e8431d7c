#include "tests/app/cli/run_cli_support.h"

#include <sstream>

#include "app/cli/command.h"

namespace ballcloth::cli {

CliResult runCliCapture(const std::vector<std::string>& args) {
  std::vector<const char*> argv{"ballcloth-cli"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  CliResult r;
  r.status = runCli(static_cast<int>(argv.size()), argv.data(), out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

}  // namespace ballcloth::cli
