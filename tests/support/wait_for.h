// waitFor: polls a condition until it holds or a bound passes, for tests of code that runs its own
// threads on the steady clock (a hand on pseudo-terminals, the GUI) and so is not given an
// injected clock. The bound
// is a ceiling for an event that must happen, never a stretch of time to sit out: a test passes as
// soon as the condition holds.
#pragma once

#include <chrono>
#include <functional>
#include <thread>

namespace ballcloth::testing {

inline bool waitFor(const std::function<bool()>& condition, std::chrono::milliseconds bound) {
  const auto deadline = std::chrono::steady_clock::now() + bound;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return condition();
}

}  // namespace ballcloth::testing
