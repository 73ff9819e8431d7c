#include "device/hand/imu_sample_clock.h"

#include <algorithm>

namespace ballcloth::device {

double ImuSampleClock::periodS() const {
  return arrivalCount_ >= kMinArrivals
             ? (lastArrivalS_ - firstArrivalS_) / static_cast<double>(arrivalCount_ - 1)
             : 0.0;
}

double ImuSampleClock::date(double arrivalS) {
  const double periodNowS = periodS();
  double dateS = arrivalS;
  bool resync = lastDateS_ < 0.0;
  if (!resync && periodNowS > 0.0) {
    const double predictedS = lastDateS_ + periodNowS;
    const double lateS = arrivalS - predictedS;
    if (lateS <= kResyncS) {
      dateS = std::min(arrivalS, predictedS + kPull * lateS);
    } else {
      resync = true;
    }
  }
  if (resync) {
    firstArrivalS_ = arrivalS;
    arrivalCount_ = 0;
  }
  lastArrivalS_ = arrivalS;
  ++arrivalCount_;
  if (lastDateS_ >= 0.0) dateS = std::max(dateS, lastDateS_ + kMinSpacingS);
  lastDateS_ = dateS;
  return dateS;
}

void ImuSampleClock::reset() {
  arrivalCount_ = 0;
  lastDateS_ = -1.0;
}

}  // namespace ballcloth::device
