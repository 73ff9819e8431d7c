// SIGINT and SIGTERM as a request to stop, for a command that has work worth keeping when it is
// interrupted: while a StopSignals lives, either signal only sets a flag that the command polls
// (stopRequested()), and the previous handlers come back when it goes. ballcloth-cli sweep keeps
// the rows of the runs that finished this way when Ctrl-C or the GUI's Cancel stops it.
#pragma once

#include <csignal>

namespace ballcloth::cli {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // True once SIGINT or SIGTERM arrived while this object lived.
  bool stopRequested() const;

 private:
  struct sigaction previousInt_ {};
  struct sigaction previousTerm_ {};
};

}  // namespace ballcloth::cli
