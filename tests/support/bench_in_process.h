// ballcloth-sim's bench (BenchServer) served on a thread of the test process, on pty links in a
// private temporary folder, so the CLI's bus commands and the GUI's set-up pages run in-process
// against the real emulator.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "device/emulators/bench_server.h"

namespace ballcloth::testing {

class BenchInProcess {
 public:
  // Servos with ids, listening at baud; check ok() / error().
  explicit BenchInProcess(std::vector<std::uint8_t> ids = {1, 2}, int baud = 57600);
  ~BenchInProcess();  // stops the thread, removes the folder
  BenchInProcess(const BenchInProcess&) = delete;
  BenchInProcess& operator=(const BenchInProcess&) = delete;

  bool ok() const { return server_ != nullptr; }
  const std::string& error() const { return error_; }
  std::string servoLink() const { return (dir_ / "servo").string(); }

 private:
  std::filesystem::path dir_;
  std::string error_;
  std::unique_ptr<device::BenchServer> server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace ballcloth::testing
