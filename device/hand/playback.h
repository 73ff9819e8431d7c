// Playback: what a hand that plays a recorded session offers beyond the Hand seam, for the GUI's
// replay timeline. A caller asks Hand::playback() for it instead of asking which hand it has: live
// hands return nullptr, a replay returns itself. Positions are the recording's own time stamps, s.
#pragma once

#include <cstddef>
#include <vector>

#include "device/recording/session_manifest.h"
#include "device/recording/session_row.h"

namespace ballcloth::device {

class Playback {
 public:
  virtual ~Playback() = default;

  virtual void play() = 0;
  virtual void pause() = 0;
  // Pauses and emits the next sample at the next take.
  virtual void step() = 0;
  // Pauses and emits, at the next take, the sample before the last one at or before shownTimeS
  // (the one a view shows now): one sample back. Starts a new run of samples, like seek().
  virtual void stepBack(double shownTimeS) = 0;
  // Moves to the first sample at or after tS (clamped to the recording) without emitting those
  // before.
  virtual void seek(double tS) = 0;
  // 0.1 .. 10; values outside are clamped.
  virtual void setSpeed(double speed) = 0;
  virtual double speed() const = 0;
  virtual bool playing() const = 0;
  virtual double positionS() const = 0;
  // Time stamp of the last sample (recordings start near 0).
  virtual double durationS() const = 0;
  // How many samples the recording holds.
  virtual long sampleCount() const = 0;
  // Counts the runs of samples: a seek starts a new one, so a consumer knows to clear its plots.
  virtual long generation() const = 0;
  // The recording's session.json: its plan, and the summary written when the run closed (empty
  // for a session whose run never closed it).
  virtual const SessionManifest& manifest() const = 0;

  // Hand::takeSamples() for a recording: moves the recorded rows due since the last take (with the
  // reference Xcr and the estimate Xce recorded with them) to the end of out; returns how many.
  // Use one of the two per hand: both advance the same playback head.
  virtual std::size_t takeRows(std::vector<SessionRow>& out) = 0;
};

}  // namespace ballcloth::device
