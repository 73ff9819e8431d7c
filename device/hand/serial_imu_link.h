// The IMU side of SerialHand (serial_hand.h): the WitMotion link's transport, its frame parser
// (wit::FrameParser) and the set assembler (ImuFrameAssembler). open() (re)opens the transport,
// detecting the baud rate when asked; the parser and the assembler are kept across reconnects so
// their loss counters accumulate. Used by SerialHand's connect() and its IMU thread, one at a time.
#pragma once

#include <memory>
#include <string>

#include "device/hand/connect_failure.h"
#include "device/hand/imu_frame_assembler.h"
#include "device/transport/transport.h"
#include "device/witmotion/frame_parser.h"

namespace ballcloth::device {

struct SerialHandOptions;

class SerialImuLink {
 public:
  // options must outlive the link (SerialHand owns both).
  explicit SerialImuLink(const SerialHandOptions& options);
  ~SerialImuLink();
  SerialImuLink(const SerialImuLink&) = delete;
  SerialImuLink& operator=(const SerialImuLink&) = delete;

  // Opens the port at baud, or auto-detects the rate when baud is 0. Returns why it failed, ok() on
  // success; *usedBaud gets the rate in use.
  ConnectFailure open(int baud, int* usedBaud);
  void close() { transport_.reset(); }
  bool isOpen() const { return transport_ != nullptr; }
  // Only while open.
  Transport& transport() { return *transport_; }
  wit::FrameParser& parser() { return parser_; }
  ImuFrameAssembler& assembler() { return assembler_; }
  // Frames lost so far: resyncs, incomplete and dropped sets.
  long dropped() const;

 private:
  const SerialHandOptions& options_;
  std::unique_ptr<Transport> transport_;
  wit::FrameParser parser_;
  ImuFrameAssembler assembler_;
};

}  // namespace ballcloth::device
