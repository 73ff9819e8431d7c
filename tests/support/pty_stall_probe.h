// PtyStallProbe: how long the machine holds bytes on a pseudo-terminal, measured beside a test's
// bench and independently of the hand under test. A thread of its own (at the real-time priority
// the serial hand's threads ask for, when granted) writes one byte into the master of a pty pair
// every 10 ms and times how long it takes to come out of the slave: the path ballcloth-sim's
// replies and IMU frames take to the hand. A heavy disk writer delays every pty on the machine at
// once (the kernel's tty work queue waits behind the writeback), so the probe's longest delay is
// what the bench's links went through at the same time.
//
// A pty test whose serial hand lost a link asks explainLoss(limit): when the probe saw the ptys
// held for at least the link's limit, the loss was the machine's and the test says so (and how
// long) instead of failing; otherwise the hand lost a link the machine did not take from it, and
// the test fails.
#pragma once

#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace ballcloth::testing {

class PtyStallProbe {
 public:
  PtyStallProbe();  // starts probing
  ~PtyStallProbe();
  PtyStallProbe(const PtyStallProbe&) = delete;
  PtyStallProbe& operator=(const PtyStallProbe&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  // The longest a probe byte took so far, s (a byte still on its way counts with its age).
  double longestDelayS() const;
  long probes() const { return probes_; }

  // For a link lost with a limit of limitS (the serial hand's imuTimeoutS, servoTimeoutS or the
  // servos' bus watchdog): the reason to give when the probe saw the ptys held at least that long,
  // nullopt when it did not (the loss is then the hand's).
  std::optional<std::string> explainLoss(double limitS) const;

 private:
  void run();

  int master_ = -1;
  int slave_ = -1;
  std::string error_;
  std::atomic<bool> stop_{false};
  std::atomic<long> probes_{0};
  mutable std::mutex mutex_;
  double longestS_ = 0.0;  // guarded by mutex_
  double sentAtS_ = -1.0;  // guarded by mutex_: when the byte on its way was written, -1: none
  std::atomic<bool> realtime_{false};
  std::thread thread_;
};

}  // namespace ballcloth::testing
