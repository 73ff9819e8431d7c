// Runs programs as child processes, at most `parallel` at a time, and hands each one's exit status
// and output back as it ends: the simulated sweep runs its sessions this way, one process per core,
// which also keeps the runs from sharing any state. posix_spawn, stdout and stderr through pipes
// read with poll(), so a child that writes a lot never blocks on a full pipe.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace ballcloth::cli {

struct ChildJob {
  std::vector<std::string> argv;  // argv[0] is the program's path
};

struct ChildResult {
  bool spawned = false;  // false: posix_spawn failed, `err` says why
  int exitStatus = -1;   // the exit status, or 128 + the signal that ended it
  std::string out;
  std::string err;
  bool succeeded() const { return spawned && exitStatus == 0; }
};

// Called on the calling thread as each child ends, in the order they end. Returning false stops
// the pool: no further job starts, and the children still running get SIGTERM and are reaped.
using ChildDone = std::function<bool(std::size_t job, const ChildResult& result)>;
// Called before each wait; returning true stops the pool as a false from ChildDone does.
using ChildCancel = std::function<bool()>;

// Returns when every job has ended or the pool was stopped. parallel < 1 counts as 1.
void runChildProcesses(const std::vector<ChildJob>& jobs, int parallel, const ChildDone& done,
                       const ChildCancel& cancelled = {});

}  // namespace ballcloth::cli
