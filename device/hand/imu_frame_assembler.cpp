#include "device/hand/imu_frame_assembler.h"

namespace ballcloth::device {

std::optional<ImuFrameSet> ImuFrameAssembler::close() {
  const ImuFrameSet set = current_;
  current_ = {};
  const bool any = set.hasAcc || set.hasGyro || set.hasAngles;
  if (!any) return std::nullopt;
  if (!set.hasGyro) {
    ++dropped_;
    return std::nullopt;
  }
  if (!set.hasAcc || !set.hasAngles) ++incomplete_;
  return set;
}

std::optional<ImuFrameSet> ImuFrameAssembler::add(const wit::Frame& frame) {
  namespace type = wit::frame_type;
  std::optional<ImuFrameSet> done;
  switch (frame.type) {
    case type::kAcceleration:
      // The first frame of a period: whatever is pending belongs to the previous one.
      done = close();
      current_.accG = frame.vector();
      current_.hasAcc = true;
      return done;
    case type::kAngularVelocity:
      if (current_.hasGyro || current_.hasAngles) done = close();
      current_.gyroDps = frame.vector();
      current_.hasGyro = true;
      return done;
    case type::kAngle:
      if (current_.hasAngles) done = close();
      current_.anglesDeg = frame.vector();
      current_.hasAngles = true;
      if (done) return done;  // the new set waits for its own gyro
      return close();
    default:
      return std::nullopt;
  }
}

}  // namespace ballcloth::device
