#include "device/hand/serial_imu_link.h"

#include "device/hand/serial_hand.h"
#include "device/witmotion/baud_detect.h"
#include "device/witmotion/commands.h"

namespace ballcloth::device {

SerialImuLink::SerialImuLink(const SerialHandOptions& options) : options_(options) {}

SerialImuLink::~SerialImuLink() = default;

std::string SerialImuLink::open(int baud, int* usedBaud) {
  close();
  transport_ = options_.transportFactory(options_.ports.imuPort);
  const TransportStatus opened = transport_->open(baud != 0 ? baud : wit::commonBauds()[0]);
  if (!opened.ok()) {
    transport_.reset();
    return opened.message;
  }
  if (baud == 0) {
    const wit::BaudDetectResult detected = wit::detectBaud(*transport_);
    if (!detected.ok()) {
      transport_.reset();
      return detected.error;
    }
    baud = detected.baud;
  }
  *usedBaud = baud;
  parser_.reset();
  assembler_.reset();
  return {};
}

long SerialImuLink::dropped() const {
  return static_cast<long>(parser_.stats().resyncs + assembler_.incompleteSets() +
                           assembler_.droppedSets());
}

}  // namespace ballcloth::device
