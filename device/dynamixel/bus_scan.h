// Finding the servos on a Dynamixel bus whatever ID and baud they have: one broadcast PING per baud
// (docs/hardware.md 3.9), every servo that hears it answering in ID order, so one request per baud
// finds them all. Two servos with one ID are a fault that shows on the wire either as two status
// packets for that ID or as garbled bytes (CRC or stuffing failures, noise between packets) when
// their answers overlap; both are reported as collisions.
//
// A reply can come late: a servo whose Return Delay Time was set long, a USB adapter's latency, or
// a starved emulator on a busy PC (ballcloth-sim). After each window the scan listens a moment
// longer; bytes that come then are late answers, and that baud is pinged again with a wider
// window. The same happens where the servos answered when an ID the caller expects (the bench's
// fingertip servos) has not. The result says what each retry found.
//
// Blocks for the whole scan (seconds); run it off a UI thread. cancel, when given, is checked
// between pings. Every wait runs on options.clock.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "device/common/clock.h"
#include "device/transport/transport.h"

namespace ballcloth::device::dxl {

struct ScannedServo {
  std::uint8_t id = 0;
  std::uint16_t modelNumber = 0;
  std::string model;  // dxl::modelName()
  std::uint8_t firmware = 0;
  int baud = 0;
};

struct ScanCollision {
  int baud = 0;
  int id = -1;           // -1 when the garbled bytes do not tell which ID
  std::string evidence;  // what was seen on the wire
};

struct ScanOptions {
  // 57600 (the XM430's factory default) first, then the rates a previous project is likely to
  // have chosen.
  std::vector<int> bauds{57600, 1000000, 115200, 2000000, 3000000, 4000000, 9600};
  // The highest ID that may answer: the wait after each PING covers the answers up to it.
  int maxId = 252;
  // IDs that should answer (the wizard: its calibration's fingertip servos); while one has not,
  // the bauds where servos answered are pinged again (every baud, when none answered). Empty: only
  // a late reply brings a retry.
  std::vector<int> expectedIds;
  // How often a baud may be pinged again; each retry waits twice as long as the ping before it,
  // plus kRetrySlack. 0: never.
  int retries = 2;
  std::shared_ptr<Clock> clock = steadyClock();
};

// Why a baud was pinged again.
enum class ScanRetryReason {
  kLateReply,    // bytes came after the last window at this baud
  kExpectedIds,  // an expected ID had not answered at any baud
};

struct ScanRetry {
  int baud = 0;
  ScanRetryReason reason = ScanRetryReason::kLateReply;
  std::chrono::milliseconds window{0};
  std::vector<std::uint8_t> foundIds;  // IDs this retry found that no earlier ping had
};

struct ScanResult {
  std::vector<ScannedServo> servos;  // by baud in the order tried, then by ID
  std::vector<int> baudsTried;
  std::vector<ScanCollision> collisions;
  // Bauds the port could not be set to, each with the transport's message.
  std::vector<std::pair<int, std::string>> baudsFailed;
  TransportStatus failure;  // the port could not be opened at all; nothing was tried
  bool cancelled = false;
  double elapsedS = 0.0;
  std::vector<ScanRetry> retries;  // in the order they were made; empty when none was needed
  std::vector<int> missingIds;     // expected IDs that did not answer even after the retries
};

// How long the scan listens on after each window for late answers, and what each retry adds to
// twice the window before it.
inline constexpr std::chrono::milliseconds kLateReplyGrace{20};
inline constexpr std::chrono::milliseconds kRetrySlack{250};

// How long the replies to one broadcast PING may take at baud for IDs up to maxId: the wait
// ROBOTIS' DynamixelSDK uses (14-byte status per ID at the line rate, 3 ms per ID, 16 ms for the
// USB adapter's latency timer).
std::chrono::milliseconds broadcastPingWait(int baud, int maxId);

// Opens transport when it is closed (at the first baud), scans, and leaves it open at the last
// baud it pinged.
ScanResult scanBus(Transport& transport, const ScanOptions& options,
                   const std::function<bool()>& cancel = {});

}  // namespace ballcloth::device::dxl
