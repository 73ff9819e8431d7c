// ballcloth-cli scan: finds the Dynamixel servos on a bus whatever ID and baud they have, with one
// broadcast PING per baud (device/dynamixel/bus_scan.h), and reports two servos on one ID.
#include <iomanip>
#include <memory>
#include <sstream>

#include "app/cli/command.h"
#include "app/cli/json_output.h"
#include "app/cli/servo_session.h"
#include "app/common/numeric_options.h"
#include "device/dynamixel/bus_scan.h"
#include "device/transport/open_transport.h"

namespace ballcloth::cli {
namespace {

struct ScanOptions {
  std::string port;
  device::dxl::ScanOptions scan;
  bool json = false;
};

std::string joinNumbers(const std::vector<int>& bauds) {
  std::string s;
  for (int b : bauds) {
    if (!s.empty()) s += ", ";
    s += std::to_string(b);
  }
  return s;
}

// Something answered, no two servos share an ID and every expected ID answered.
bool ok(const device::dxl::ScanResult& r) {
  return !r.servos.empty() && r.collisions.empty() && r.missingIds.empty();
}

const char* retryReason(device::dxl::ScanRetryReason reason) {
  return reason == device::dxl::ScanRetryReason::kLateReply ? "late_reply" : "expected_ids";
}

std::string joinIds(const std::vector<std::uint8_t>& ids) {
  std::string s;
  for (std::uint8_t id : ids) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s;
}

nlohmann::json scanJson(const device::dxl::ScanResult& r) {
  nlohmann::json servos = nlohmann::json::array();
  for (const auto& s : r.servos) {
    servos.push_back({{"id", s.id},
                      {"model_number", s.modelNumber},
                      {"model", s.model},
                      {"firmware", s.firmware},
                      {"baud", s.baud}});
  }
  nlohmann::json collisions = nlohmann::json::array();
  for (const auto& c : r.collisions) {
    collisions.push_back({{"baud", c.baud},
                          {"id", c.id >= 0 ? nlohmann::json(c.id) : nlohmann::json()},
                          {"evidence", c.evidence},
                          {"advice", collisionAdvice()}});
  }
  nlohmann::json failed = nlohmann::json::array();
  for (const auto& [baud, message] : r.baudsFailed) {
    failed.push_back({{"baud", baud}, {"error", message}});
  }
  nlohmann::json retries = nlohmann::json::array();
  for (const auto& t : r.retries) {
    retries.push_back({{"baud", t.baud},
                       {"reason", retryReason(t.reason)},
                       {"window_ms", t.window.count()},
                       {"found_ids", t.foundIds}});
  }
  return {{"ok", ok(r)},
          {"servos", servos},
          {"bauds_tried", r.baudsTried},
          {"bauds_failed", failed},
          {"collisions", collisions},
          {"retries", retries},
          {"missing_ids", r.missingIds},
          {"elapsed_s", r.elapsedS}};
}

void printScan(std::ostream& out, const device::dxl::ScanResult& r) {
  if (!r.servos.empty()) {
    out << std::left << std::setw(5) << "ID" << std::setw(22) << "MODEL" << std::setw(8)
        << "NUMBER" << std::setw(10) << "FIRMWARE"
        << "BAUD\n";
    for (const auto& s : r.servos) {
      out << std::left << std::setw(5) << int(s.id) << std::setw(22) << s.model << std::setw(8)
          << s.modelNumber << std::setw(10) << int(s.firmware) << s.baud << "\n";
    }
  }
  for (const auto& c : r.collisions) {
    out << "collision at " << c.baud << " baud: " << c.evidence << "\n";
  }
  if (!r.collisions.empty()) out << collisionAdvice() << "\n";
  for (const auto& [baud, message] : r.baudsFailed) {
    out << "could not set the port to " << baud << " baud: " << message << "\n";
  }
  if (r.servos.empty() && r.collisions.empty()) {
    out << "no servo answered at any baud (tried " << joinNumbers(r.baudsTried)
        << "): check the servos' power (their LEDs flash once when it comes on), the bus cable "
           "and the adapter, and that the servos speak Protocol 2.0\n";
  }
  for (const auto& t : r.retries) {
    out << "pinged " << t.baud << " baud again with a " << t.window.count() << " ms window ("
        << (t.reason == device::dxl::ScanRetryReason::kLateReply ? "answers came late"
                                                                 : "an expected ID was missing")
        << "): " << (t.foundIds.empty() ? "nothing new" : "found ID " + joinIds(t.foundIds))
        << "\n";
  }
  if (!r.missingIds.empty()) {
    out << "expected but not found: ID " << joinNumbers(r.missingIds)
        << " (check its power and cable, or give a servo that ID)\n";
  }
  std::ostringstream took;
  took << std::fixed << std::setprecision(1) << r.elapsedS;
  out << "bauds tried: " << joinNumbers(r.baudsTried) << " (" << took.str() << " s)\n";
}

int runScan(const ScanOptions& o, Io& io) {
  auto transport = device::makeTransport(o.port);
  const device::dxl::ScanResult r = device::dxl::scanBus(*transport, o.scan);
  if (!r.failure.ok()) return reportFailure(io, "scan", r.failure.message, kExitFailure, o.json);
  if (o.json) {
    printJson(io.out, scanJson(r));
  } else {
    printScan(io.out, r);
  }
  return ok(r) ? kExitOk : kExitFailure;
}

}  // namespace

void addScanCommand(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ScanOptions>();
  CLI::App* sub = app.add_subcommand(
      "scan",
      "Find the Dynamixel servos on a bus: one broadcast PING per baud, so any ID at any of the "
      "bauds answers; reports ID, model, firmware and baud, and two servos sharing an ID. A baud "
      "whose answers came late is pinged again with a wider window. Exit status 1 when nothing "
      "answered, IDs collide or an expected ID is missing");
  sub->add_option("--servo-port", opts->port, "the servo bus port (USB adapter or ballcloth-sim link)")
      ->required();
  sub->add_option("--baud", opts->scan.bauds, "bauds to try, comma-separated, in order")
      ->delimiter(',')
      ->capture_default_str()
      ->check(servoBaudCheck());
  sub->add_option("--max-id", opts->scan.maxId,
                  "highest ID to wait for after each PING (a lower one makes the scan quicker)")
      ->capture_default_str()
      ->check(app::inRange(0, 252));
  sub->add_option("--expect-ids", opts->scan.expectedIds,
                  "IDs that should answer, comma-separated (e.g. 1,2, the fingertip servos): "
                  "while one has not, every baud is pinged again with a wider window; one still "
                  "missing makes the exit status 1")
      ->delimiter(',')
      ->check(app::inRange(0, 252));
  sub->add_option("--retries", opts->scan.retries,
                  "how often a baud may be pinged again (for a late reply or an expected ID), "
                  "each time with twice the window plus " +
                      std::to_string(device::dxl::kRetrySlack.count()) + " ms; 0: never")
      ->capture_default_str()
      ->check(app::inRange(0, 5));
  sub->add_flag("--json", opts->json, "print the result as JSON");
  sub->callback([opts, &action] { action = [opts](Io& io) { return runScan(*opts, io); }; });
}

}  // namespace ballcloth::cli
