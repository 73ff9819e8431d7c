// Runs the built ballcloth-sim (BALLCLOTH_SIM_PATH) as a child process on pseudo-terminal links in
// a private temporary folder, for the integration tests: start, wait for the links, stop ("pull the
// plug"), restart on the same links.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tests/support/pty_stall_probe.h"

namespace ballcloth::device {
class RunController;
}  // namespace ballcloth::device

namespace ballcloth::testing {

class SimProcess {
 public:
  // Makes a fresh folder; nothing runs yet.
  explicit SimProcess(std::vector<std::string> extraArgs = {});
  ~SimProcess();  // stops the simulator, removes the folder
  SimProcess(const SimProcess&) = delete;
  SimProcess& operator=(const SimProcess&) = delete;

  // Starts ballcloth-sim and waits (up to 5 s) until both links exist. False with a message in
  // error() when it does not come up.
  bool start();
  // SIGTERM, then waits for the exit; returns the exit status (-1 when it had to be killed).
  int stop();
  // Freezes / thaws the simulator (SIGSTOP / SIGCONT): its ports stay open but fall silent, as a
  // hung USB adapter or a Bluetooth link out of range does.
  void freeze();
  void thaw();
  // True while the child has not exited.
  bool running();

  std::string servoLink() const { return (dir_ / "servo").string(); }
  std::string imuLink() const { return (dir_ / "imu").string(); }
  const std::filesystem::path& dir() const { return dir_; }
  const std::string& error() const { return error_; }
  // What the simulator printed so far.
  std::string output() const;

 private:
  std::filesystem::path dir_;
  std::vector<std::string> extraArgs_;
  pid_t pid_ = -1;
  int runs_ = 0;
  std::string error_;
};

// What the built ballcloth-cli (BALLCLOTH_CLI_PATH) printed and its exit status (-1 when it did not
// exit normally), run with args through the shell; stderr joins stdout when mergeStderr, else it is
// dropped (for output parsed as JSON).
struct CliOutput {
  int status = -1;
  std::string out;
};
CliOutput runCliProgram(const std::string& args, bool mergeStderr = true);

// The serial hand's shortest link limit, s: the IMU's timeout or the servos' bus watchdog
// (SerialHandOptions' defaults), the longest pty hold a run at those defaults is sure to ride out.
double shortestLinkLimitS();

// For a run that failed because its torque went off (a lost link cuts it): the reason to skip
// with when `probe` saw the machine hold the ptys at least as long as the serial hand's shortest
// link limit (shortestLinkLimitS()); nullopt for any other failure
// or when the ptys were not held that long, so the test goes on to fail on it. For a
// `ballcloth-cli run --json` child, from the failure it printed (device/run/run_failure.h).
std::optional<std::string> machineTookTheLink(const CliOutput& run, const PtyStallProbe& probe);
std::optional<std::string> machineTookTheLink(const device::RunController& run,
                                              const PtyStallProbe& probe);

// A folder under the system temp dir, unique to this process and name; removed by the caller.
std::filesystem::path makeTempDir(const std::string& name);

}  // namespace ballcloth::testing
