// Groups the WitMotion frames of one output period into one reading. The sensor sends, every
// period, acceleration (0x51), angular velocity (0x52) and angles (0x53) in that order
// (docs/hardware.md 6), so a set closes on the angle frame. When a frame is lost, or the device is
// configured without some output, a type repeating before the set closed closes it early; a set
// that lacks a type is still delivered when it has the gyro (the one reading the hand cannot do
// without) and is counted as incomplete. Pure; no time.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "device/witmotion/frame.h"

namespace ballcloth::device {

struct ImuFrameSet {
  Eigen::Vector3d accG{0, 0, 0};
  Eigen::Vector3d gyroDps{0, 0, 0};
  Eigen::Vector3d anglesDeg{0, 0, 0};
  bool hasAcc = false;
  bool hasGyro = false;
  bool hasAngles = false;
};

class ImuFrameAssembler {
 public:
  // Adds one checksum-valid frame; returns the set it completes, if any. Frames of other types
  // (time, magnetometer, ...) are ignored.
  std::optional<ImuFrameSet> add(const wit::Frame& frame);
  void reset() { current_ = {}; }

  // Sets delivered without all three types, and sets dropped for lack of a gyro frame.
  std::uint64_t incompleteSets() const { return incomplete_; }
  std::uint64_t droppedSets() const { return dropped_; }

 private:
  std::optional<ImuFrameSet> close();

  ImuFrameSet current_;
  std::uint64_t incomplete_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace ballcloth::device
