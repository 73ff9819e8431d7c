// Numbers on the command lines of ballcloth-cli, ballcloth-sim and ballcloth. CLI11 reads "nan"
// and "inf" into a double like any other number, so an option left to itself takes them and the
// program runs something else than was meant (a NaN spin rate reads as "not given", an infinite
// one fails a range check whose bound prints as 300 digits). Every numeric option refuses them,
// in words that name the option: "--spin-deg-s: needs a finite number, not nan".
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace ballcloth::app {

// Puts a check in front of the other checks of every numeric option (integer or floating point,
// named or positional) of app and of its subcommands at every level: it refuses a value that reads
// as a number but not a finite one (nan, inf, -infinity, 1e999). Call it after the last option is
// added.
void refuseNonFiniteNumbers(CLI::App& app);

// Range checks worded for people ("--seconds: needs a positive number, not -1"), where CLI11's own
// print the largest double; each refuses nan and inf as well.
CLI::Validator atLeastZero();
CLI::Validator positive();
CLI::Validator inRange(double lo, double hi);

struct NumericOption {
  std::vector<std::string> path;  // the subcommands that lead to it, outermost first
  std::string name;               // "--spin-deg-s", or a positional's name ("MM")
  bool positional = false;
  int values = 1;  // how many it takes at once (2 for --imu-mount-deg ROLL,PITCH)
};

// Every numeric option of app and of its subcommands: what refuseNonFiniteNumbers() checks.
std::vector<NumericOption> numericOptions(const CLI::App& app);

}  // namespace ballcloth::app
