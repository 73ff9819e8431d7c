#include "device/run/run_summary_record.h"

namespace ballcloth::device {

SessionSummary toSessionSummary(const RunSummary& s, const std::string& error) {
  SessionSummary r;
  r.samples = s.samples;
  r.durationS = s.durationS;
  r.trackingErrorMm = s.trackingErrorMm;
  r.meanSpinDegPerS = s.meanSpinDegPerS;
  r.netRotationDeg = s.netRotationDeg;
  r.netAxis = s.netAxis;
  r.cycles = s.cycles;
  r.spinRateFinalDegPerS = s.spinRateFinalDegPerS;
  r.trackingErrorFinalMm = s.trackingErrorFinalMm;
  r.controller = s.controller;
  r.truth = s.truth;
  r.droppedFrames = s.droppedFrames;
  r.session = s.session;
  r.error = error;
  return r;
}

}  // namespace ballcloth::device
