// Why a sweep (sweep_plan.h) stopped at one of its runs, as data: which run, what went wrong and,
// when the run itself failed, its RunFailure (run_failure.h), which the `ballcloth-cli run` child
// reports in its --json output. The sweep prints its English message and, with --json, this
// struct; the GUI's Experiments tab, which runs the sweep as a child process, reads it back and
// words it in its own language (widgets/common/device_text.h) instead of showing the CLI's English.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "device/run/run_failure.h"

namespace ballcloth::device {

enum class SweepFailureCode {
  kRunFailed,   // the run ran and failed: run holds why
  kRunExited,   // the run ended with exitStatus and no failure of its own (a crash, a refusal)
  kNotStarted,  // the run's process could not be started (detail: the system's reason)
  kBadSummary,  // the run succeeded but its summary is not what the sweep reads (detail)
  kUnscored,    // the run's recorded session could not be scored (session; detail)
};

struct SweepFailure {
  SweepFailureCode code = SweepFailureCode::kRunExited;
  double targetDegPerS = 0.0;  // the run: its target, repeat and loop
  int repeat = 0;
  bool closedLoop = false;
  int exitStatus = 0;             // kRunFailed, kRunExited
  std::optional<RunFailure> run;  // kRunFailed
  std::string session;            // kUnscored
  std::string detail;             // English: the lower layer's own report, as RunFailure's
  std::string message;            // English and whole, for the CLI
};

// {"code": "run_failed", "target_deg_s", "repeat", "closed_loop", "exit_status", "run": {...},
// "session", "detail", "message"}.
nlohmann::json toJson(const SweepFailure& f);
// The failure toJson() wrote; nullopt for anything else.
std::optional<SweepFailure> sweepFailureFromJson(const nlohmann::json& j);

}  // namespace ballcloth::device
