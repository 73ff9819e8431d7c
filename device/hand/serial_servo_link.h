// The servo side of SerialHand (serial_hand.h): the Dynamixel bus's transport, its client
// (dxl::BusClient) and the fingertip driver (dxl::FingertipServos), built on every (re)connect by
// open() and torn down by close(). Used by SerialHand's connect() and its servo thread, one at a
// time.
#pragma once

#include <memory>
#include <string>

#include "device/dynamixel/bus_client.h"
#include "device/dynamixel/fingertip_servos.h"
#include "device/hand/connect_failure.h"

namespace ballcloth::device {

struct SerialHandOptions;

class SerialServoLink {
 public:
  // options must outlive the link (SerialHand owns both).
  explicit SerialServoLink(const SerialHandOptions& options);
  ~SerialServoLink();
  SerialServoLink(const SerialServoLink&) = delete;
  SerialServoLink& operator=(const SerialServoLink&) = delete;

  // Opens the port, pings both servos, writes their position limits to the travel limits and arms
  // their Bus Watchdog to SerialHandOptions::busWatchdogS (torque is off after). Returns why it
  // failed, ok() on success; on failure nothing stays open.
  ConnectFailure open();
  void close();
  bool isOpen() const { return servos_ != nullptr; }
  // Only while open.
  dxl::FingertipServos& servos() { return *servos_; }
  // Only while open. Whether either servo's Bus Watchdog has fired (the register reads -1): that
  // servo heard no instruction for longer than busWatchdogS and stopped by itself.
  dxl::BusResult<bool> busWatchdogFired();
  // Only while open. Clears a fired Bus Watchdog and arms it again (0 first, as the e-Manual
  // requires), then reads it back.
  dxl::BusStatus armBusWatchdog();
  // The Bus Watchdog in its 20 ms units, 0 when off.
  int busWatchdogUnits() const;

 private:
  const SerialHandOptions& options_;
  std::unique_ptr<dxl::BusClient> bus_;
  std::unique_ptr<dxl::FingertipServos> servos_;
};

}  // namespace ballcloth::device
