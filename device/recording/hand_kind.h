// Which kind of hand a session ran on: a hand's kind() (device/hand/hand.h) and session.json's
// ports.kind (session_manifest.h) name it the same way.
#pragma once

namespace ballcloth::device {

enum class HandKind { kSerial, kSimulated, kReplay };

}  // namespace ballcloth::device
