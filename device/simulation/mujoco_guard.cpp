#include "device/simulation/mujoco_guard.h"

#include <mujoco/mujoco.h>

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace ballcloth::device {
namespace {

constexpr std::size_t kMessageSize = 1024;

// Per thread: where the running guarded call resumes on an error, and the texts. Plain arrays, so
// the handlers never allocate (an error may mean memory is exhausted).
thread_local std::jmp_buf* tlsResume = nullptr;
thread_local char tlsError[kMessageSize];
thread_local char tlsWarning[kMessageSize];
thread_local bool tlsHasWarning = false;

void copyMessage(char (&to)[kMessageSize], const char* msg) {
  std::strncpy(to, msg ? msg : "", kMessageSize - 1);
  to[kMessageSize - 1] = '\0';
}

[[noreturn]] void onError(const char* msg) {
  copyMessage(tlsError, msg);
  if (tlsResume) std::longjmp(*tlsResume, 1);
  std::fprintf(stderr, "MuJoCo error outside a guarded call: %s\n", tlsError);
  std::abort();
}

void onWarning(const char* msg) {
  copyMessage(tlsWarning, msg);
  tlsHasWarning = true;
}

// The setjmp frame: nothing here has a destructor, so longjmp back to it is well defined.
bool runGuarded(void (*call)(void*), void* context) {
  std::jmp_buf resume;
  std::jmp_buf* const outer = tlsResume;
  if (setjmp(resume) != 0) {
    tlsResume = outer;
    return false;
  }
  tlsResume = &resume;
  call(context);
  tlsResume = outer;
  return true;
}

}  // namespace

void installMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = &onError;
    mju_user_warning = &onWarning;
  });
}

std::optional<std::string> guardedMujocoCall(void (*call)(void*), void* context) {
  installMujocoHandlers();
  if (runGuarded(call, context)) return std::nullopt;
  return std::string(tlsError);
}

std::optional<std::string> takeMujocoWarning() {
  if (!tlsHasWarning) return std::nullopt;
  tlsHasWarning = false;
  return std::string(tlsWarning);
}

}  // namespace ballcloth::device
