#include "tests/support/bench_thread.h"

#include <unistd.h>

#include "device/dynamixel/bus_client.h"
#include "device/dynamixel/fingertip_servos.h"
#include "device/transport/open_transport.h"

namespace ballcloth::testing {

BenchThread::BenchThread(const std::string& name, device::BenchOptions options)
    : dir_(std::filesystem::temp_directory_path() /
           ("ballcloth-bench-" + name + "-" + std::to_string(::getpid()))) {
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
  options.servoLink = servoLink();
  options.imuLink = imuLink();
  server_ = device::BenchServer::create(options, &error_);
  if (server_) thread_ = std::thread([this] { server_->run(stop_); });
}

void BenchThread::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  server_.reset();
}

BenchThread::~BenchThread() {
  stop();
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

LaterFingertipMove::LaterFingertipMove(const std::string& servoLink, std::chrono::milliseconds delay,
                                       const Eigen::Vector2d& zMm) {
  auto line = device::makeTransport(servoLink);
  if (const device::TransportStatus s = line->open(57600); !s.ok()) {
    error_ = s.message;
    return;
  }
  auto bus = std::make_shared<device::dxl::BusClient>(std::move(line));
  auto servos = std::make_shared<device::dxl::FingertipServos>(*bus, device::dxl::FingertipCalibration{});
  if (const device::dxl::BusStatus s = servos->setTorque(true); !s.ok()) {
    error_ = s.message;
    return;
  }
  thread_ = std::thread([bus, servos, delay, zMm] {
    std::this_thread::sleep_for(delay);
    servos->setGoalsMm(zMm);
  });
}

LaterFingertipMove::~LaterFingertipMove() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace ballcloth::testing
