#include "tests/support/bench_in_process.h"

#include <unistd.h>

namespace ballcloth::testing {

BenchInProcess::BenchInProcess(std::vector<std::uint8_t> ids, int baud) {
  dir_ = std::filesystem::temp_directory_path() /
         ("ballcloth-bench-" + std::to_string(::getpid()) + "-" +
          std::to_string(reinterpret_cast<std::uintptr_t>(this)));
  std::filesystem::create_directories(dir_);
  device::BenchOptions options;
  options.servoLink = servoLink();
  options.imuLink = (dir_ / "imu").string();
  options.servoIds = std::move(ids);
  options.servoBaud = baud;
  server_ = device::BenchServer::create(options, &error_);
  if (server_) thread_ = std::thread([this] { server_->run(stop_); });
}

BenchInProcess::~BenchInProcess() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  server_.reset();
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

}  // namespace ballcloth::testing
