// session.json of a recorded session folder (session_writer.h) as one typed struct with its JSON
// form and a schema version, so that the writer, the reader, the replay and the summary read the
// same fields instead of string keys spread over the code.
//
// Schema versions:
//   1  the sessions recorded before the manifest: no schema_version (format_version 1); ports as
//      {"hand": description, time_scale.. | servo_port, imu_port} as each program wrote them
//   2  schema_version 2; ports with "kind" and "description" beside the same keys
//   3  a simulated hand's ports hold time_scale, seed and "bench_model" (BenchModel's JSON,
//      device/simulation/bench_model.h) in place of imu_rate_hz, rolling_efficiency and
//      gyro_noise_dps; read from 1 and 2, those become the ideal bench with that IMU rate, spin
//      efficiency and gyro noise
//      and hold an optional "imu_correction" {"gyro_bias_dps": [x, y, z], "mount_roll_deg",
//      "mount_pitch_deg"}: the correction the serial hand applied to the IMU (imu_correction.h),
//      whose raw readings samples.csv then carries beside the corrected ones
// A reader accepts 1 to 3; a newer version, a wrong type or a missing required field is refused
// with a message that names the field.
//
// samples.csv's optional column groups (session_row.h) are told by its header line and listed in
// `columns`; adding one needs no new schema when session.json itself does not change. So the
// command columns (Xcc_mm, Ycc_mm) of a run with a feedback loop came in schema 3: sessions
// without them read as before, and a program older than them refuses such a samples.csv at its
// header line while still reading every session that has none.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "device/dynamixel/fingertip_calibration.h"
#include "device/recording/contact_estimate.h"
#include "device/recording/hand_kind.h"
#include "device/recording/imu_correction.h"
#include "device/recording/session_plan.h"
#include "device/simulation/bench_model.h"
#include "model/linear_map.h"
#include "model/params.h"

namespace ballcloth::device {

inline constexpr int kSessionSchemaVersion = 3;
inline constexpr std::string_view kSessionFormat = "ballcloth-session";

// The geometry, the fitted map the plan was made with and the run's limits.
struct SessionParameters {
  model::Params params;
  model::LinearMap map;
  double durationS = 0.0;
  double zLimitMm = 0.0;

  friend bool operator==(const SessionParameters&, const SessionParameters&) = default;
};

// The plan and what resolving it gave: the reference's period and amplitude; the contact estimate
// the run was tracked by and, with orbit learning, the one it learned from (docs/model.md section
// 5.7: "tracking_estimate", "learn_from"). A session recorded before they existed has neither: it
// was tracked, and learned, by the gyro's estimate.
struct SessionPlan {
  RunPlan plan;
  double periodS = 0.0;
  double referenceAmplitudeMm = 0.0;
  std::optional<ContactEstimate> trackingEstimate;
  std::optional<ContactEstimate> learnFrom;

  // The estimate the tracking figures use: as recorded, else the gyro's.
  ContactEstimate trackedBy() const { return trackingEstimate.value_or(ContactEstimate::kGyro); }

  friend bool operator==(const SessionPlan&, const SessionPlan&) = default;
};

// The simulated hand's options that change what it measures.
struct SimulatedHandRecord {
  double timeScale = 1.0;
  std::uint64_t seed = 1;
  BenchModel bench;  // how the simulated bench departs from the planner's model

  friend bool operator==(const SimulatedHandRecord&, const SimulatedHandRecord&) = default;
};

// Which hand ran and where it was connected.
struct SessionPorts {
  HandKind kind = HandKind::kSimulated;
  std::string description;  // the hand's own English description at the time, for a person
  std::string servoPort;    // serial
  std::string imuPort;      // serial
  int servoBaud = 0;        // serial; 0: not recorded (schema 1)
  int imuBaud = 0;          // serial; 0: auto-detected or not recorded
  std::optional<SimulatedHandRecord> simulated;  // simulated (schema 1: only from the CLI)
  std::string replayDir;                         // replay

  friend bool operator==(const SessionPorts&, const SessionPorts&) = default;
};

// Where a feedback loop of the run control ended (device/run/feedback_loop.h): the spin-rate
// loop's circle and frequency and its estimate of the spin efficiency, or the orbit learning's
// gain and largest correction; whether it was held at a limit, and what it said in plain words.
struct SessionController {
  std::string kind;           // "spin_rate" | "orbit_learning"
  double CMm = 0.0;           // spin_rate: the circle radius
  double fHz = 0.0;           // the contact point's frequency
  double efficiency = 0.0;    // spin_rate: measured rotation / the model's, filtered
  double gain = 0.0;          // orbit_learning: the learning gain
  double correctionMm = 0.0;  // orbit_learning: the largest |correction| of the commanded path
  // orbit_learning: the estimate it learned from, the lead of its learning filter (s) and the
  // convergence bound max |Q(1 - L P)| on the plant the planner believed (docs/model.md 12.3).
  std::optional<ContactEstimate> learnFrom;
  double leadS = 0.0;
  double convergence = 0.0;
  int updates = 0;  // cycles the loop learned from
  bool saturated = false;
  std::string message;
  // spin_rate: the cycles it did not count (ramps, inside the noise band, the wrong way), the
  // spin a cycle must exceed to count (the gyro's noise band over a cycle, as a rate; 0 while the
  // noise is not measured), the gyro noise it measured, and whether the target lies below that
  // floor (the loop then holds its circle).
  int skipped = 0;
  double noiseFloorDegPerS = 0.0;
  double gyroNoiseDps = 0.0;
  bool belowNoiseFloor = false;

  friend bool operator==(const SessionController&, const SessionController&) = default;
};

// How the run went for the ball itself, by a simulated plant's truth (the *_true columns; the run
// control's truth_figures.h): what a report or a test judges a controller by. Simulation only; a
// bench session has none.
struct SessionTruthSummary {
  double trackingErrorMm = 0.0;       // mean |Xcr - Xc_true| over the samples
  double trackingErrorFinalMm = 0.0;  // the same over the last 5 completed cycles
  // The true ball's rotation (needs the plant's pose; 0 for a truth without one).
  double netRotationDeg = 0.0;
  Eigen::Vector3d netAxis{0, 0, 1};
  double meanSpinDegPerS = 0.0;
  double spinRateFinalDegPerS = 0.0;  // over the last 5 completed cycles
  bool hasPose = true;

  friend bool operator==(const SessionTruthSummary&, const SessionTruthSummary&) = default;
};

// The run's figures at close (device/run/run_evaluator.h), and why it failed if it did.
struct SessionSummary {
  long samples = 0;
  double durationS = 0.0;
  double trackingErrorMm = 0.0;
  double meanSpinDegPerS = 0.0;
  double netRotationDeg = 0.0;
  Eigen::Vector3d netAxis{0, 0, 1};
  int cycles = 0;
  // Means over the last 5 completed cycles (all of them when fewer; device/run/cycle_figures.h).
  double spinRateFinalDegPerS = 0.0;
  double trackingErrorFinalMm = 0.0;
  // The estimate the tracking figures use (absent in older sessions: the gyro's), and the slip
  // indicator over the same last cycles (absent: no kinematic path, or an older session).
  std::optional<ContactEstimate> trackingEstimate;
  std::optional<double> slipIndicator;
  std::optional<SessionController> controller;  // feedback runs only
  std::optional<SessionTruthSummary> truth;     // simulated plants only
  long droppedFrames = 0;
  std::string session;  // the session folder as the run knew it
  std::string error;    // empty: the run finished
  // Why the torque went off during the run, as the hand named it (which watchdog or fault, how
  // long the silence was); empty when it did not.
  std::string torqueOffCause;

  friend bool operator==(const SessionSummary&, const SessionSummary&) = default;
};

struct SessionManifest {
  int schemaVersion = kSessionSchemaVersion;  // as read; always written as kSessionSchemaVersion
  std::string programVersion;
  std::string startTime;               // ISO 8601, UTC
  std::optional<std::string> endTime;  // set at close
  std::optional<SessionParameters> parameters;
  std::optional<SessionPlan> plan;
  std::optional<SessionPorts> ports;
  std::optional<dxl::FingertipCalibration> calibration;
  std::optional<ImuCorrection> imuCorrection;  // schema 3; absent: the readings are raw
  std::string samplesFile = "samples.csv";
  std::vector<std::string> columns;
  std::optional<long> rows;  // rows on the disk at close
  std::optional<SessionSummary> summary;

  // Every field, in order: a field added later is compared without anyone remembering to.
  friend bool operator==(const SessionManifest&, const SessionManifest&) = default;
};

std::string_view toString(HandKind k);  // "serial", "simulated", "replay"

nlohmann::json toJson(const SessionController& c);
nlohmann::json toJson(const SessionTruthSummary& t);
nlohmann::json toJson(const SessionSummary& s);
nlohmann::json toJson(const SessionManifest& m);

struct ManifestRead {
  std::optional<SessionManifest> manifest;
  std::string error;  // set when manifest is empty; names the field, e.g. "plan.f_hz: ..."
};

ManifestRead manifestFromJson(const nlohmann::json& j);
// JSON text in; a syntax error is refused with nlohmann's position.
ManifestRead parseManifest(std::string_view text);

}  // namespace ballcloth::device
