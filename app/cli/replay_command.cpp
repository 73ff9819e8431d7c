// ballcloth-cli replay: the summary of a recorded session, computed from its samples exactly as the
// live run computed it (device/run/run_controller.h, summarizeSession).
#include <memory>
#include <stdexcept>
#include <string>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "app/cli/run_summary_output.h"
#include "device/recording/session_reader.h"
#include "device/run/run_controller.h"

namespace ballcloth::cli {
namespace {

struct ReplayOptions {
  std::string sessionDir;
  bool json = false;
};

int runReplay(const ReplayOptions& o, Io& io) {
  const device::RecordedSession session = device::readSession(o.sessionDir);
  if (!session.ok) return reportFailure(io, "replay", session.error, kExitFailure, o.json);
  if (session.samples.tornLastLine) {
    io.err << "ballcloth-cli replay: note: " << session.samples.note << "\n";
  }
  if (session.samples.rows.empty()) {
    return reportFailure(io, "replay", "the session holds no samples", kExitFailure, o.json);
  }
  device::RunSummary s;
  try {
    s = device::summarizeSession(session);
  } catch (const std::invalid_argument& e) {
    return reportFailure(io, "replay", e.what(), kExitFailure, o.json);
  }
  printRunSummary(io.out, s, o.json);
  return kExitOk;
}

}  // namespace

void addReplayCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ReplayOptions>();
  CLI::App* sub = app.add_subcommand(
      "replay", "Summarise a recorded session (the same figures as the live run printed)");
  sub->add_option("SESSION_DIR", opts->sessionDir, "a session folder made by ballcloth-cli run")
      ->required();
  sub->add_flag("--json", opts->json, "print the summary as JSON");
  sub->callback([opts, &action] { action = [opts](Io& io) { return runReplay(*opts, io); }; });
}

}  // namespace ballcloth::cli
