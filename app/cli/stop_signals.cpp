#include "app/cli/stop_signals.h"

#include <atomic>

namespace ballcloth::cli {
namespace {

// Lock-free, so the handler may set it.
std::atomic<bool> stopFlag{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onStopSignal(int) { stopFlag.store(true); }

}  // namespace

StopSignals::StopSignals() {
  stopFlag.store(false);
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking wait returns early and the flag is seen
  ::sigaction(SIGINT, &action, &previousInt_);
  ::sigaction(SIGTERM, &action, &previousTerm_);
}

StopSignals::~StopSignals() {
  ::sigaction(SIGINT, &previousInt_, nullptr);
  ::sigaction(SIGTERM, &previousTerm_, nullptr);
}

bool StopSignals::stopRequested() const { return stopFlag.load(); }

}  // namespace ballcloth::cli
