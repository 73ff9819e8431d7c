// The servo side of SerialHand (serial_hand.h): the Dynamixel bus's transport, its client
// (dxl::BusClient) and the fingertip driver (dxl::FingertipServos), built on every (re)connect by
// open() and torn down by close(). Used by SerialHand's connect() and its servo thread, one at a
// time.
#pragma once

#include <memory>
#include <string>

#include "device/dynamixel/bus_client.h"
#include "device/dynamixel/fingertip_servos.h"

namespace ballcloth::device {

struct SerialHandOptions;

class SerialServoLink {
 public:
  // options must outlive the link (SerialHand owns both).
  explicit SerialServoLink(const SerialHandOptions& options);
  ~SerialServoLink();
  SerialServoLink(const SerialServoLink&) = delete;
  SerialServoLink& operator=(const SerialServoLink&) = delete;

  // Opens the port, pings both servos and writes their position limits to the travel limits
  // (torque is off after). Returns the error, empty on success; on failure nothing stays open.
  std::string open();
  void close();
  bool isOpen() const { return servos_ != nullptr; }
  // Only while open.
  dxl::FingertipServos& servos() { return *servos_; }

 private:
  const SerialHandOptions& options_;
  std::unique_ptr<dxl::BusClient> bus_;
  std::unique_ptr<dxl::FingertipServos> servos_;
};

}  // namespace ballcloth::device
