#include "device/hand/serial_imu_link.h"

#include "device/hand/serial_hand.h"
#include "device/witmotion/baud_detect.h"
#include "device/witmotion/commands.h"

namespace ballcloth::device {

SerialImuLink::SerialImuLink(const SerialHandOptions& options) : options_(options) {}

SerialImuLink::~SerialImuLink() = default;

ConnectFailure SerialImuLink::open(int baud, int* usedBaud) {
  close();
  const std::string& port = options_.ports.imuPort;
  transport_ = options_.transportFactory(port);
  const TransportStatus opened = transport_->open(baud != 0 ? baud : wit::commonBauds()[0]);
  if (!opened.ok()) {
    transport_.reset();
    return portOpenFailure(HandLink::kImu, port, opened);
  }
  if (baud == 0) {
    const wit::BaudDetectResult detected = wit::detectBaud(*transport_);
    if (!detected.ok()) {
      transport_.reset();
      ConnectFailure f = connectFailure(ConnectFailureCode::kImuSilent, port,
                                        portMessage(HandLink::kImu, port, detected.error));
      f.link = HandLink::kImu;
      return f;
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
