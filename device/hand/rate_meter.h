// RateMeter: how often something happens, over a sliding window of the caller's own time (hand
// time, s), the same for every hand's HandStatus::sampleRateHz and lastSampleAgeS. Clock-free: the
// caller passes the time of each event and of each question, so tests drive it with made-up
// times. Not thread-safe: a hand keeps it under its own lock.
#pragma once

#include <deque>

namespace ballcloth::device {

class RateMeter {
 public:
  // Throws std::invalid_argument unless windowS is positive and finite.
  explicit RateMeter(double windowS = 1.0);

  // One event at tS; times are expected not to decrease (an earlier one only shortens the window).
  void note(double tS);
  void reset();

  // Events in (nowS - window, nowS]: the rate in Hz for the default 1 s window.
  double rateHz(double nowS) const;
  // The mean interval between the events of the last window, 0 while fewer than two; right from the
  // second event on, unlike a count.
  double intervalS() const;
  // Time of the latest event, or a negative value before the first.
  double lastS() const { return lastS_; }
  // nowS - lastS(), or nowS before the first event (the age of "never" is the time since start).
  double ageS(double nowS) const { return lastS_ < 0.0 ? nowS : nowS - lastS_; }

 private:
  double windowS_;
  std::deque<double> recentS_;  // events within one window of the latest
  double lastS_ = -1.0;
};

}  // namespace ballcloth::device
