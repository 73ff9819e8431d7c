#include "app/cli/run_summary_output.h"

#include "app/cli/json_output.h"

namespace ballcloth::cli {

void printRunSummary(std::ostream& out, const device::RunSummary& s, bool json) {
  if (json) {
    printJson(out, device::toJson(s));
    return;
  }
  out << "samples:           " << s.samples << "\n"
      << "duration:          " << s.durationS << " s\n"
      << "tracking error:    " << s.trackingErrorMm << " mm (mean |Xcr - Xce|)\n"
      << "mean spin:         " << s.meanSpinDegPerS << " deg/s over " << s.cycles << " cycles\n"
      << "net rotation:      " << s.netRotationDeg << " deg about " << formatVector(s.netAxis)
      << "\n"
      << "dropped frames:    " << s.droppedFrames << "\n"
      << "session:           " << (s.session.empty() ? "(not recorded)" : s.session) << "\n";
}

}  // namespace ballcloth::cli
