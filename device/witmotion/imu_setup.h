// Bench bring-up of the WitMotion IMU in the ball (docs/hardware.md sections 6.4 and 6.6) through the Transport
// seam: what arrives (baud, output rate, frame types, parser counters), changing the output rate and
// the baud rate the way the sensor takes them (unlock, write, save, then check what it does), and
// the rest measurements of gyro_bias.h. The commands are what `ballcloth-cli imu` and the GUI's IMU
// page run; every failure comes back as a message that says what was tried and what to check.
//
// Time: the listening windows are timed on the Clock passed in (device/common/clock.h: the steady
// clock, or a test's), which also stamps the readings; the transport's own read timeouts bound each
// wait.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "device/common/clock.h"
#include "device/transport/transport.h"
#include "device/witmotion/frame_parser.h"
#include "device/witmotion/gyro_bias.h"

namespace ballcloth::device::wit {

struct ImuListen {
  double seconds = 0.0;                          // how long it listened
  std::map<std::uint8_t, std::uint64_t> frames;  // checksum-valid frames by type
  FrameParserStats parser;
  double rateHz = 0.0;       // gyro frames per second over the window; 0 with fewer than 2
  int nearestRateHz = 0;     // the supported output rate (10, 50, 100, 200) closest to rateHz
  std::vector<RestReading> readings;  // one per gyro frame, with the last acceleration before it
};

// Listens for `seconds` on an open transport (discarding what arrived before).
ImuListen listenImu(Transport& transport, double seconds, const Clock& clock);

// Opens transport at baud, or at the detected rate when baud is 0 (listening on clock). Returns the
// error, empty on success; *usedBaud gets the rate in use.
std::string openImu(Transport& transport, int baud, int* usedBaud,
                    const Clock& clock = *steadyClock());

struct ImuCommandResult {
  std::string error;  // empty on success
  int baud = 0;       // the rate the link is at afterwards
  ImuListen listen;   // what arrived after the change
  bool ok() const { return error.empty(); }
};

// Unlock, output rate, save; then listens for listenS and checks the rate the IMU now sends at.
// An unsupported hz is refused before anything is sent.
ImuCommandResult setImuOutputRate(Transport& transport, int hz, const Clock& clock,
                                  double listenS = 1.0);
// Unlock, baud, save (the sensor switches its UART at the save); then moves the transport to baud
// and detects the rate again, which must be baud. An unsupported baud is refused before anything
// is sent. When the IMU did not follow, the transport is left at whatever rate it still answers at.
ImuCommandResult setImuBaud(Transport& transport, int baud, const Clock& clock,
                            double listenS = 1.0);

// Listens for seconds and judges the readings as a rest measurement (gyro bias and tilt).
RestResult measureRest(Transport& transport, double seconds, const Clock& clock,
                       const RestLimits& limits = {});

}  // namespace ballcloth::device::wit
