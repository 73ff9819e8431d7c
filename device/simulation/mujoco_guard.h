// MuJoCo 2.2.2's errors as failures the caller recovers from.
//
// MuJoCo reports a fatal error (out of memory, its stack exhausted, an invalid argument) through
// mju_error(), whose default handler prints, waits for Enter and calls exit(); its warnings
// through mju_warning(), whose default handler prints and appends to MUJOCO_LOG.TXT in the working
// directory. The handlers installed here, once per process and the same for every thread, instead
// hand the error back to the guardedMujocoCall() running on that thread and keep the newest
// warning of each thread for it to read.
//
// An error unwinds by longjmp (MuJoCo is C: an exception must not cross its frames), so the
// function run under the guard must not own objects with destructors between the guard and the
// MuJoCo call: it should be a plain call of MuJoCo's API. After an error the mjData it worked on is
// in an unknown state and must not be stepped again.
#pragma once

#include <optional>
#include <string>

namespace ballcloth::device {

// Installs the handlers (idempotent, thread-safe). guardedMujocoCall() does it as well.
void installMujocoHandlers();

// Runs call(context) with MuJoCo's errors caught; returns the error's text, or nothing when the
// call returned normally. An error raised by MuJoCo outside any guarded call on its thread ends
// the process with the message (there is nothing to return to).
std::optional<std::string> guardedMujocoCall(void (*call)(void*), void* context);

// The newest warning MuJoCo printed on this thread since the last call, and clears it.
std::optional<std::string> takeMujocoWarning();

}  // namespace ballcloth::device
