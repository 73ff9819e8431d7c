// ImuSampleClock: dates the IMU's frame sets on the sensor's own clock. The WitMotion sensor sends
// one frame set per output period, timed by its own oscillator; the host sees each set late by a
// delay that varies (USB latency timers, the kernel's tty work queue, the reader thread waiting
// for a core). The gyro rate of a set holds for one output period, and the ball estimator
// integrates it over the time between two samples' dates (device/run/ball_estimator.h), so dating
// on arrival turns every late set into a rotation error that dead reckoning keeps for the rest of
// the run: a set 60 ms late followed by three that arrive at once integrates the first over four
// periods and the others over almost nothing.
//
// The rule (clock-free: the caller passes every arrival time, in hand time):
//   period    = (last arrival - first arrival) / (arrivals - 1), over every set since the link
//               came up or since the last silence: a long baseline that no stall or burst moves
//               (a stall delays sets, it does not remove them), and that follows the sensor's
//               oscillator rather than the nominal rate;
//   predicted = previous date + period;
//   date      = min(arrival, predicted + kPull * (arrival - predicted)).
// A set is never dated after it arrived, so the dates follow the lower envelope of the arrivals,
// the least delayed ones; the small pull keeps the dates from drifting away from the arrivals (at
// 50 Hz it closes a gap with a time constant of 2 s). A set that arrives more than kResyncS after
// its predicted time ends a silence (lost frames, a link that came back), not a delay: it is dated
// on arrival and starts a new baseline. So are the sets before the period is known. Dates always
// increase, by at least kMinSpacingS. Not thread-safe: the serial hand keeps it under its lock.
#pragma once

namespace ballcloth::device {

class ImuSampleClock {
 public:
  static constexpr double kPull = 0.01;
  static constexpr double kResyncS = 0.25;
  static constexpr double kMinSpacingS = 1e-4;
  // Sets that arrive on time before the period counts as known.
  static constexpr int kMinArrivals = 5;

  // The date of one frame set that arrived at arrivalS.
  double date(double arrivalS);
  // Forgets the past (a reconnected link).
  void reset();
  // The output period in use, 0 while unknown.
  double periodS() const;

 private:
  double firstArrivalS_ = 0.0;
  double lastArrivalS_ = 0.0;
  long arrivalCount_ = 0;  // since the baseline started
  double lastDateS_ = -1.0;
};

}  // namespace ballcloth::device
