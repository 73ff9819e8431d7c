#include "device/dynamixel/bus_scan.h"

#include <algorithm>
#include <array>
#include <map>

#include "device/dynamixel/packet.h"
#include "device/dynamixel/packet_parser.h"
#include "device/dynamixel/servo_models.h"

namespace ballcloth::device::dxl {
namespace {

constexpr double kStatusBytes = 14.0;  // a PING's status packet
constexpr double kMsPerIdSlot = 3.0;
constexpr double kLatencyTimerMs = 16.0;

// What came back after one broadcast PING.
struct Heard {
  std::vector<ScannedServo> servos;     // by ID, each once
  std::map<std::uint8_t, int> answers;  // packets per ID
  std::uint64_t garbled = 0;            // packets failing their CRC or stuffing
  int garbledId = -1;
  std::uint64_t noise = 0;  // bytes outside any packet
  bool late = false;        // bytes came in the grace after the window
  std::string readError;    // the port failed while listening
};

class Listener {
 public:
  Listener(Transport& transport, Clock& clock, int baud)
      : transport_(transport), clock_(clock), baud_(baud) {}

  // Reads until deadlineS; returns whether any byte came.
  bool readUntil(double deadlineS) {
    bool any = false;
    while (heard_.readError.empty()) {
      const std::chrono::milliseconds left = clock_.msUntil(deadlineS);
      if (left.count() <= 0) break;
      const IoResult r = transport_.read(buffer_, left);
      if (!r.ok()) {
        heard_.readError = transport_.lastError().message.empty() ? std::string(toString(r.error))
                                                                  : transport_.lastError().message;
        break;
      }
      if (r.bytes == 0) continue;
      any = true;
      parsed_.clear();
      parser_.feed(std::span<const std::uint8_t>(buffer_.data(), r.bytes), parsed_);
      for (const ParseResult& p : parsed_) add(p);
    }
    return any;
  }

  Heard finish() {
    heard_.noise = parser_.stats().discardedBytes + (parser_.midPacket() ? 1 : 0);
    std::sort(heard_.servos.begin(), heard_.servos.end(),
              [](const ScannedServo& a, const ScannedServo& b) { return a.id < b.id; });
    return std::move(heard_);
  }

  Heard& heard() { return heard_; }

 private:
  void add(const ParseResult& p) {
    if (!p.ok()) {
      ++heard_.garbled;
      if (p.packet.id <= kMaxId) heard_.garbledId = p.packet.id;
      return;
    }
    if (++heard_.answers[p.packet.id] > 1) return;
    ScannedServo s;
    s.id = p.packet.id;
    s.baud = baud_;
    if (p.packet.params.size() >= 3) {
      s.modelNumber = static_cast<std::uint16_t>(readLe(std::span(p.packet.params).first(2)));
      s.firmware = p.packet.params[2];
    }
    s.model = modelName(s.modelNumber);
    heard_.servos.push_back(std::move(s));
  }

  Transport& transport_;
  Clock& clock_;
  int baud_;
  PacketParser parser_{PacketParser::Direction::kStatus};
  std::vector<ParseResult> parsed_;
  std::array<std::uint8_t, 512> buffer_{};
  Heard heard_;
};

// Listens for the answers to one broadcast PING for `window`, then kLateReplyGrace more: bytes in
// the grace are late answers (counted as the PING's, and marked late).
Heard listen(Transport& transport, Clock& clock, int baud, std::chrono::milliseconds window) {
  Listener l(transport, clock, baud);
  const double windowEndS = clock.nowS() + std::chrono::duration<double>(window).count();
  l.readUntil(windowEndS);
  l.heard().late = l.readUntil(windowEndS + std::chrono::duration<double>(kLateReplyGrace).count());
  return l.finish();
}

void addCollisions(int baud, const Heard& h, ScanResult& result) {
  for (const auto& [id, count] : h.answers) {
    if (count > 1) {
      result.collisions.push_back({baud, id,
                                   std::to_string(count) + " status packets for ID " +
                                       std::to_string(id) + " to one broadcast PING"});
    }
  }
  if (h.garbled > 0 || h.noise > 0) {
    std::string evidence = "garbled bytes after the broadcast PING (" + std::to_string(h.garbled) +
                           " packets failing their CRC or stuffing, " + std::to_string(h.noise) +
                           " bytes outside any packet)";
    if (h.garbledId >= 0)
      evidence += ", the last damaged one from ID " + std::to_string(h.garbledId);
    result.collisions.push_back({baud, h.garbled > 0 ? h.garbledId : -1, std::move(evidence)});
  }
}

// The scan's walk over the bauds: sets the port, pings, listens and keeps what it heard.
class Scan {
 public:
  Scan(Transport& transport, const ScanOptions& options, const std::function<bool()>& cancel)
      : transport_(transport), options_(options), clock_(*options.clock), cancel_(cancel) {}

  ScanResult run() {
    const double startS = clock_.nowS();
    for (int baud : options_.bauds) {
      if (ping(baud, broadcastPingWait(baud, options_.maxId), true) == Ping::kStop) break;
    }
    retry();
    for (int id : options_.expectedIds) {
      if (!found(id)) result_.missingIds.push_back(id);
    }
    result_.elapsedS = clock_.nowS() - startS;
    return std::move(result_);
  }

 private:
  enum class Ping { kDone, kSkipped, kStop };

  // Sets the port to baud, sends a broadcast PING and takes in the answers (first: the first pass,
  // which records the baud as tried or failed). kSkipped: the port cannot take that baud; kStop:
  // the scan must stop (cancelled, or the port failed).
  Ping ping(int baud, std::chrono::milliseconds window, bool first) {
    if (cancel_ && cancel_()) {
      result_.cancelled = true;
      return Ping::kStop;
    }
    if (!transport_.isOpen()) {
      const TransportStatus opened = transport_.open(baud);
      if (!opened.ok()) {
        if (opened.error == TransportError::kBadSettings) {
          result_.baudsFailed.emplace_back(baud, opened.message);
          return Ping::kSkipped;
        }
        result_.failure = opened;
        return Ping::kStop;
      }
    } else if (transport_.baud() != baud) {
      const TransportStatus set = transport_.setBaud(baud);
      if (!set.ok()) {
        if (first) result_.baudsFailed.emplace_back(baud, set.message);
        return Ping::kSkipped;
      }
    }
    if (first) result_.baudsTried.push_back(baud);
    transport_.flushInput();
    const IoResult w = transport_.write(pingPacket(kBroadcastId));
    if (!w.ok()) {
      result_.failure = transport_.lastError();
      if (result_.failure.ok()) result_.failure = {w.error, toString(w.error)};
      return Ping::kStop;
    }
    Heard h = listen(transport_, clock_, baud, window);
    if (!h.readError.empty() && first) result_.baudsFailed.emplace_back(baud, h.readError);
    late_[baud] = h.late;
    window_[baud] = window;
    newIds_.clear();
    for (ScannedServo& s : h.servos) {
      if (found(s.id, baud)) continue;
      newIds_.push_back(s.id);
      result_.servos.push_back(std::move(s));
    }
    // Collisions are judged on the first PING at a baud: a retry's window can also hold the late
    // answers of the PING before it, which are not a second servo.
    if (first) addCollisions(baud, h, result_);
    return Ping::kDone;
  }

  bool found(int id, int baud = 0) const {
    return std::any_of(result_.servos.begin(), result_.servos.end(), [&](const ScannedServo& s) {
      return s.id == id && (baud == 0 || s.baud == baud);
    });
  }

  bool expectedMissing() const {
    return std::any_of(options_.expectedIds.begin(), options_.expectedIds.end(),
                       [&](int id) { return !found(id); });
  }

  bool answeredAt(int baud) const {
    return std::any_of(result_.servos.begin(), result_.servos.end(),
                       [&](const ScannedServo& s) { return s.baud == baud; });
  }

  // Pings again, with a wider window, each baud whose answers came late and, while an expected ID
  // is missing, the bauds where servos answered (a bench's servos share one baud, and a servo that
  // missed the first PING is most likely beside them), or every baud tried when none answered.
  void retry() {
    for (int round = 0; round < options_.retries && !result_.cancelled && result_.failure.ok();
         ++round) {
      const bool anyAnswered = !result_.servos.empty();
      std::vector<int> bauds;
      for (int baud : result_.baudsTried) {
        const bool forExpected = expectedMissing() && (!anyAnswered || answeredAt(baud));
        if (late_[baud] || forExpected) bauds.push_back(baud);
      }
      if (bauds.empty()) return;
      for (int baud : bauds) {
        const bool late = late_[baud];
        if (!late && !expectedMissing()) continue;  // found meanwhile
        const std::chrono::milliseconds window = 2 * window_[baud] + kRetrySlack;
        const Ping done = ping(baud, window, false);
        if (done == Ping::kStop) return;
        if (done == Ping::kSkipped) continue;
        ScanRetry r;
        r.baud = baud;
        r.reason = late ? ScanRetryReason::kLateReply : ScanRetryReason::kExpectedIds;
        r.window = window;
        r.foundIds.assign(newIds_.begin(), newIds_.end());
        result_.retries.push_back(std::move(r));
      }
    }
  }

  Transport& transport_;
  const ScanOptions& options_;
  Clock& clock_;
  const std::function<bool()>& cancel_;
  ScanResult result_;
  std::map<int, bool> late_;                         // by baud: the last ping's answers came late
  std::map<int, std::chrono::milliseconds> window_;  // by baud: the last ping's window
  std::vector<std::uint8_t> newIds_;  // what the last ping found that no earlier one had
};

}  // namespace

std::chrono::milliseconds broadcastPingWait(int baud, int maxId) {
  const double ids = std::clamp(maxId, 0, int{kMaxId}) + 1.0;
  const double byteMs = baud > 0 ? 10000.0 / baud : 0.0;
  const double ms = byteMs * kStatusBytes * ids + kMsPerIdSlot * ids + kLatencyTimerMs;
  return std::chrono::milliseconds(static_cast<long long>(ms + 0.999));
}

ScanResult scanBus(Transport& transport, const ScanOptions& options,
                   const std::function<bool()>& cancel) {
  return Scan(transport, options, cancel).run();
}

}  // namespace ballcloth::device::dxl
