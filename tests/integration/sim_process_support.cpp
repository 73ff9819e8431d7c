#include "sim_process_support.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "device/hand/serial_hand.h"
#include "device/run/run_controller.h"

namespace ballcloth::testing {

namespace fs = std::filesystem;

fs::path makeTempDir(const std::string& name) {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::temp_directory_path() / ("ballcloth_it_" + std::to_string(getpid()) +
                                                    "_" + name + "_" + std::to_string(counter++));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

SimProcess::SimProcess(std::vector<std::string> extraArgs)
    : dir_(makeTempDir("sim")), extraArgs_(std::move(extraArgs)) {}

SimProcess::~SimProcess() {
  stop();
  std::error_code ignored;
  fs::remove_all(dir_, ignored);
}

bool SimProcess::start() {
  if (running()) return true;
  std::vector<std::string> args{BALLCLOTH_SIM_PATH, "--servo-link", servoLink(), "--imu-link",
                                imuLink()};
  args.insert(args.end(), extraArgs_.begin(), extraArgs_.end());
  const std::string log = (dir_ / ("sim_" + std::to_string(runs_++) + ".log")).string();
  const pid_t pid = fork();
  if (pid < 0) {
    error_ = "fork failed";
    return false;
  }
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  pid_ = pid;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::is_symlink(servoLink()) && fs::is_symlink(imuLink())) return true;
    if (!running()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  error_ = "ballcloth-sim did not create its links; it printed: " + output();
  stop();
  return false;
}

void SimProcess::freeze() {
  if (pid_ > 0) kill(pid_, SIGSTOP);
}

void SimProcess::thaw() {
  if (pid_ > 0) kill(pid_, SIGCONT);
}

bool SimProcess::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    pid_ = -1;
    return false;
  }
  return true;
}

int SimProcess::stop() {
  if (pid_ <= 0) return 0;
  kill(pid_, SIGCONT);  // a frozen simulator cannot act on SIGTERM
  kill(pid_, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid_, SIGKILL);
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return -1;
}

std::string SimProcess::output() const {
  std::ostringstream all;
  for (int i = 0; i < runs_; ++i) {
    std::ifstream in(dir_ / ("sim_" + std::to_string(i) + ".log"));
    all << in.rdbuf();
  }
  return all.str();
}

CliOutput runCliProgram(const std::string& args, bool mergeStderr) {
  CliOutput o;
  std::string command = BALLCLOTH_CLI_PATH;
  command += " ";
  command += args;
  command += mergeStderr ? " 2>&1" : " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return o;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) o.out.append(buf.data(), n);
  const int raw = pclose(pipe);
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return o;
}

double shortestLinkLimitS() {
  const device::SerialHandOptions o;
  return std::min(o.imuTimeoutS, o.busWatchdogS);
}

std::optional<std::string> machineTookTheLink(const CliOutput& run, const PtyStallProbe& probe) {
  if (run.status == 0) return std::nullopt;
  // The JSON is the last thing printed, after any stderr that was merged in.
  const std::size_t at = run.out.find("\n{");
  const std::string json = run.out.rfind('{', 0) == 0 ? run.out
                           : at != std::string::npos  ? run.out.substr(at + 1)
                                                      : std::string();
  const nlohmann::json j = nlohmann::json::parse(json, nullptr, false);
  if (!j.is_object() || !j.contains("failure")) return std::nullopt;
  const auto failure = device::runFailureFromJson(j.at("failure"));
  if (!failure || failure->code != device::RunFailureCode::kTorqueOff) return std::nullopt;
  const auto why = probe.explainLoss(shortestLinkLimitS());
  if (!why) return std::nullopt;
  return *why + " (the run: " + failure->detail + ")";
}

std::optional<std::string> machineTookTheLink(const device::RunController& run,
                                              const PtyStallProbe& probe) {
  if (run.failure().code != device::RunFailureCode::kTorqueOff) return std::nullopt;
  const auto why = probe.explainLoss(shortestLinkLimitS());
  if (!why) return std::nullopt;
  return *why + " (the run: " + run.failure().detail + ")";
}

}  // namespace ballcloth::testing
