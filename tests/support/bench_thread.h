// The bench of ballcloth-sim (BenchServer, device/emulators) on its pseudo-terminals, served by a
// thread of the test process, so the CLI commands and the GUI pages run in-process against the real
// emulators and the real pty transports. Stopped and its links removed on destruction.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "device/emulators/bench_server.h"

namespace ballcloth::testing {

class BenchThread {
 public:
  // Links in a fresh folder named after name; options' links are replaced.
  BenchThread(const std::string& name, device::BenchOptions options = {});
  ~BenchThread();
  BenchThread(const BenchThread&) = delete;
  BenchThread& operator=(const BenchThread&) = delete;

  bool ok() const { return server_ != nullptr; }
  const std::string& error() const { return error_; }
  std::string servoLink() const { return (dir_ / "servo").string(); }
  std::string imuLink() const { return (dir_ / "imu").string(); }
  const std::filesystem::path& dir() const { return dir_; }
  // Stops serving and closes both ports, as pulling the adapters does.
  void stop();

 private:
  std::filesystem::path dir_;
  std::string error_;
  std::unique_ptr<device::BenchServer> server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// A second client on a bench's servo bus that turns the torque on at once and, after delay, moves
// the fingertips to zMm: the ball moved while something measured it at rest. The destructor waits
// for the move.
class LaterFingertipMove {
 public:
  LaterFingertipMove(const std::string& servoLink, std::chrono::milliseconds delay,
                     const Eigen::Vector2d& zMm);
  ~LaterFingertipMove();
  LaterFingertipMove(const LaterFingertipMove&) = delete;
  LaterFingertipMove& operator=(const LaterFingertipMove&) = delete;

  // Empty when the bus opened and the torque is on.
  const std::string& error() const { return error_; }

 private:
  std::string error_;
  std::thread thread_;
};

}  // namespace ballcloth::testing
