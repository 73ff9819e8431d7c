#include "app/cli/run_summary_output.h"

#include <algorithm>
#include <string>

#include "app/cli/json_output.h"

namespace ballcloth::cli {

namespace {

std::string finalCycles(const device::RunSummary& s) {
  if (s.cycles <= 0) return "run, less than one cycle";
  const int n = std::min(s.cycles, device::CycleFigures::kFinalCycles);
  return n == 1 ? std::string("cycle") : std::to_string(n) + " cycles";
}

// The estimate's symbol and name, e.g. "Xcf (fused)".
std::string trackingEstimateText(device::ContactEstimate e) {
  switch (e) {
    case device::ContactEstimate::kGyro:
      return "Xce (gyro)";
    case device::ContactEstimate::kKinematic:
      return "Xck (kinematic)";
    case device::ContactEstimate::kFused:
      break;
  }
  return "Xcf (fused)";
}

}  // namespace

void printRunSummary(std::ostream& out, const device::RunSummary& s, bool json) {
  if (json) {
    printJson(out, device::toJson(s));
    return;
  }
  const std::string estimate = trackingEstimateText(s.trackedBy);
  out << "samples:           " << s.samples << "\n"
      << "duration:          " << s.durationS << " s\n"
      << "tracking error:    " << s.trackingErrorMm << " mm (mean |Xcr - " << estimate << "|)\n"
      << "mean spin:         " << s.meanSpinDegPerS << " deg/s over " << s.cycles << " cycles\n"
      << "net rotation:      " << s.netRotationDeg << " deg about " << formatVector(s.netAxis)
      << "\n"
      << "final spin:        " << s.spinRateFinalDegPerS << " deg/s (mean over the last "
      << finalCycles(s) << ")\n"
      << "final tracking:    " << s.trackingErrorFinalMm << " mm (mean over the last "
      << finalCycles(s) << ")\n"
      << "slip indicator:    "
      << (s.slipIndicator ? std::to_string(*s.slipIndicator) : std::string("not measured"))
      << " (gyro path / kinematic path over the last " << finalCycles(s) << ")\n";
  if (s.truth) {
    // A simulated plant's own figures: what the ball did, not what the estimate says.
    out << "true tracking:     " << s.truth->trackingErrorMm << " mm, final "
        << s.truth->trackingErrorFinalMm << " mm (mean |Xcr - Xc_true|; a simulation's truth)\n";
  }
  out << "dropped frames:    " << s.droppedFrames << "\n"
      << "session:           " << (s.session.empty() ? "(not recorded)" : s.session) << "\n";
  if (!s.controller) return;
  const device::SessionController& c = *s.controller;
  if (c.kind == "spin_rate") {
    out << "closed loop:       C = " << c.CMm << " mm, f = " << c.fHz
        << " Hz, estimated spin efficiency " << c.efficiency << " after " << c.updates
        << " cycles (" << c.skipped << " not counted)\n";
    if (c.noiseFloorDegPerS > 0.0) {
      out << "noise floor:       " << c.noiseFloorDegPerS << " deg/s in a cycle (gyro noise "
          << c.gyroNoiseDps << " deg/s)" << (c.belowNoiseFloor ? ", ABOVE THE TARGET" : "") << "\n";
    }
  } else {
    out << "orbit learning:    gain " << c.gain << ", largest correction " << c.correctionMm
        << " mm after " << c.updates << " cycles, learning from the "
        << (c.learnFrom ? std::string(device::toString(*c.learnFrom)) : std::string("gyro"))
        << " estimate, lead " << c.leadS << " s, |Q(1 - L P)| <= " << c.convergence << "\n";
  }
  out << "controller:        " << (c.saturated ? "SATURATED: " : "") << c.message << "\n";
}

}  // namespace ballcloth::cli
