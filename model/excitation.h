// An excitation input for identification (docs/model.md section 11): each finger moves as a sum
// of sinusoids, after a rest and a fade-in,
//
//     u_i(t) = 0                                   t < restS
//     u_i(t) = w(t - restS) sum_j A_ij sin(2 pi f_ij (t - restS) + phi_ij)    after,
//
// with w the raised-cosine fade from 0 to 1 over fadeS. The rest gives the gyro's bias; the two
// fingers' own tones (different frequencies, so their inputs are uncorrelated) give B's columns;
// a tone the fingers share with the phases of the spin plan (docs/model.md section 6.3) rolls
// the contact point round a small circle and builds up spin about the vertical, which the spin
// efficiency needs; the fastest tones give the servo lag. All frequencies are multiples of 0.1 Hz,
// so after the fade the input repeats every 10 s.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ballcloth::model {

struct ExcitationTone {
  double fHz = 0.0;
  double amplitudeMm = 0.0;
  double phaseRad = 0.0;
};

struct Excitation {
  double restS = 4.0;
  double fadeS = 2.0;
  std::array<std::vector<ExcitationTone>, 2> tones;  // per finger

  Eigen::Vector2d inputAt(double tS) const;     // (z1, z2), mm
  Eigen::Vector2d velocityAt(double tS) const;  // mm/s, closed form
  double periodS() const { return 10.0; }       // of the tones, after the fade
  // Largest |u_i| and |du_i/dt| over the rest, the fade and one period, per finger (dense scan).
  Eigen::Vector2d peakMm() const;
  Eigen::Vector2d peakSpeedMmPerS() const;
};

// The default excitation, scaled so that each finger's peak is `fraction` of the travel limit,
// and slowed down as a whole when that would exceed the speed limit (0: no speed limit).
Excitation defaultExcitation(double zLimitMm, double maxSpeedMmPerS, double fraction = 0.85);

// A message naming the bad value, or nothing: finite, f in (0, 10] Hz, amplitudes >= 0, rest and
// fade >= 0, some tone on each finger.
std::optional<std::string> validate(const Excitation& e);

}  // namespace ballcloth::model
