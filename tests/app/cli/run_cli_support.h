// Runs ballcloth-cli in-process for the CLI tests and captures what it prints.
#pragma once

#include <string>
#include <vector>

namespace ballcloth::cli {

struct CliResult {
  int status = -1;
  std::string out;
  std::string err;
};

// args without the program name, e.g. {"orbit", "--type", "circle"}.
CliResult runCliCapture(const std::vector<std::string>& args);

}  // namespace ballcloth::cli
