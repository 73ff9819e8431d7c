#include "model/identification.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "model/dead_reckoning.h"
#include "model/number_text.h"
#include "model/orientation.h"

namespace ballcloth::model {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// A step longer than this is a pause in the stream, not integrated (as BallEstimator::kMaxStepS).
constexpr double kMaxStepS = 0.5;

double wrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double stdDev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return v.size() < 2 ? 0.0 : std::sqrt(s / static_cast<double>(v.size() - 1));
}

std::vector<double> component(const std::vector<Eigen::Vector2d>& v, int i) {
  std::vector<double> r;
  r.reserve(v.size());
  for (const auto& x : v) r.push_back(x[i]);
  return r;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double ma = mean(a);
  const double mb = mean(b);
  double sab = 0.0;
  double saa = 0.0;
  double sbb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : 1.0;
}

Identification refuse(IdentificationRefusal code, double value) {
  Identification r;
  r.refusal = code;
  r.refusalValue = value;
  r.error = describe(code, value);
  return r;
}

// The base-frame rates of the bias-corrected gyro and the contact point they dead-reckon
// (docs/model.md section 5.4), Xce starting at 0. rates[0] is zero: the first sample starts.
struct Reckoned {
  std::vector<Eigen::Vector3d> omegaBase;  // rad/s, held over dt[i]
  std::vector<double> dtS;                 // 0 where the step is not integrated
  std::vector<Eigen::Vector2d> XceMm;
};

Reckoned reckon(const IdentificationInput& in, const Eigen::Vector3d& biasDps) {
  Reckoned r;
  const std::size_t n = in.tS.size();
  r.omegaBase.assign(n, Eigen::Vector3d::Zero());
  r.dtS.assign(n, 0.0);
  r.XceMm.assign(n, Eigen::Vector2d::Zero());
  DeadReckoner reckoner(in.R, {}, in.Q0);
  for (std::size_t i = 1; i < n; ++i) {
    const double dt = in.tS[i] - in.tS[i - 1];
    if (dt > 0.0 && dt <= kMaxStepS) {
      const Eigen::Vector3d gyro = (in.gyroDps[i] - biasDps) * kRadPerDeg;
      r.omegaBase[i] = reckoner.orientation() * gyro;
      r.dtS[i] = dt;
      reckoner.update(gyro, dt);
    }
    r.XceMm[i] = reckoner.contactEstimate();
  }
  return r;
}

// Least squares y = X beta with the AR(1)-corrected standard errors. Returns false for a singular X.
struct LinearLs {
  Eigen::VectorXd beta;
  Eigen::VectorXd stdError;
  std::vector<double> residuals;
};

std::optional<LinearLs> leastSquares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) {
  const Eigen::LDLT<Eigen::MatrixXd> normal(X.transpose() * X);
  if (normal.info() != Eigen::Success || !(normal.rcond() > 1e-14)) return std::nullopt;
  LinearLs r;
  r.beta = normal.solve(X.transpose() * y);
  const Eigen::VectorXd res = y - X * r.beta;
  r.residuals.assign(res.data(), res.data() + res.size());
  const double dof = std::max<double>(1.0, static_cast<double>(X.rows() - X.cols()));
  const double sigma2 = res.squaredNorm() / dof;
  const double inflation = autocorrelationInflation(r.residuals);
  const Eigen::MatrixXd cov =
      normal.solve(Eigen::MatrixXd::Identity(X.cols(), X.cols())) * sigma2;
  r.stdError = cov.diagonal().cwiseSqrt() * inflation;
  return r;
}

// Xce = k B(theta1, theta2) z + c + d (t - tMean) by Gauss-Newton from the unconstrained fit.
struct MapFit {
  bool ok = false;
  Eigen::Matrix<double, 7, 1> p;  // k, theta1, theta2, c (2), d (2)
  Eigen::Matrix<double, 7, 1> stdError;
  double rmsMm = 0.0;
};

MapFit fitMap(const std::vector<double>& tS, const std::vector<Eigen::Vector2d>& zMm,
              const std::vector<Eigen::Vector2d>& XceMm) {
  MapFit fit;
  const int n = static_cast<int>(tS.size());
  const double tMean = mean(tS);
  // Unconstrained: Xce = A z + c + d t, one row per axis.
  Eigen::MatrixXd X(n, 5);
  Eigen::MatrixXd Y(n, 2);
  for (int i = 0; i < n; ++i) {
    X.row(i) << zMm[i].x(), zMm[i].y(), 1.0, tS[i] - tMean, 0.0;
    Y.row(i) = XceMm[i].transpose();
  }
  const Eigen::MatrixXd Xl = X.leftCols(4);
  const Eigen::MatrixXd coef = (Xl.transpose() * Xl).ldlt().solve(Xl.transpose() * Y);
  const Eigen::Matrix2d A = coef.topRows(2).transpose();  // rows: axes, columns: fingers
  Eigen::Matrix<double, 7, 1> p;
  p << 0.5 * (A.col(0).norm() + A.col(1).norm()), std::atan2(A(1, 0), A(0, 0)),
      std::atan2(A(1, 1), A(0, 1)), coef(2, 0), coef(2, 1), coef(3, 0), coef(3, 1);
  Eigen::MatrixXd J(2 * n, 7);
  Eigen::VectorXd r(2 * n);
  const auto evaluate = [&](const Eigen::Matrix<double, 7, 1>& q) {
    const double k = q[0];
    const double c1 = std::cos(q[1]);
    const double s1 = std::sin(q[1]);
    const double c2 = std::cos(q[2]);
    const double s2 = std::sin(q[2]);
    for (int i = 0; i < n; ++i) {
      const double z1 = zMm[i].x();
      const double z2 = zMm[i].y();
      const double t = tS[i] - tMean;
      const double gx = c1 * z1 + c2 * z2;
      const double gy = s1 * z1 + s2 * z2;
      r[2 * i] = XceMm[i].x() - (k * gx + q[3] + q[5] * t);
      r[2 * i + 1] = XceMm[i].y() - (k * gy + q[4] + q[6] * t);
      J.row(2 * i) << gx, -k * s1 * z1, -k * s2 * z2, 1.0, 0.0, t, 0.0;
      J.row(2 * i + 1) << gy, k * c1 * z1, k * c2 * z2, 0.0, 1.0, 0.0, t;
    }
  };
  for (int iteration = 0; iteration < 50; ++iteration) {
    evaluate(p);
    const Eigen::LDLT<Eigen::MatrixXd> normal(J.transpose() * J);
    if (normal.info() != Eigen::Success) return fit;
    const Eigen::Matrix<double, 7, 1> step = normal.solve(J.transpose() * r);
    if (!step.allFinite()) return fit;
    p += step;
    if (step.norm() < 1e-12 * (1.0 + p.norm())) break;
  }
  evaluate(p);
  if (p[0] < 0.0) {  // the same map with both columns turned half a turn
    p[0] = -p[0];
    p[1] += std::numbers::pi;
    p[2] += std::numbers::pi;
  }
  p[1] = wrapPi(p[1]);
  p[2] = wrapPi(p[2]);
  const Eigen::LDLT<Eigen::MatrixXd> normal(J.transpose() * J);
  if (normal.info() != Eigen::Success || !(normal.rcond() > 1e-14)) return fit;
  const double dof = std::max(1.0, 2.0 * n - 7.0);
  const double sigma2 = r.squaredNorm() / dof;
  // The x and y residuals each have their own correlation; the larger inflation holds for both.
  std::vector<double> rx(n);
  std::vector<double> ry(n);
  for (int i = 0; i < n; ++i) {
    rx[i] = r[2 * i];
    ry[i] = r[2 * i + 1];
  }
  const double inflation = std::max(autocorrelationInflation(rx), autocorrelationInflation(ry));
  const Eigen::MatrixXd cov = normal.solve(Eigen::MatrixXd::Identity(7, 7)) * sigma2;
  fit.stdError = cov.diagonal().cwiseSqrt() * inflation;
  fit.p = p;
  // Report the offset at t = 0 rather than at the mean time.
  fit.p[3] -= p[5] * tMean;
  fit.p[4] -= p[6] * tMean;
  fit.rmsMm = std::sqrt(r.squaredNorm() / n);
  fit.ok = true;
  return fit;
}

// psi = eta psi_r + c (and a drift in t when no rest gave the vertical bias), with the spread of
// psi_r that says whether there was spin to fit.
struct SpinFit {
  double spreadDeg = 0.0;
  std::optional<LinearLs> fit;
};

SpinFit fitSpin(const IdentificationInput& in, const Reckoned& reckoned, bool withDrift) {
  const std::size_t n = in.tS.size();
  std::vector<double> psi(n, 0.0);
  std::vector<double> psiRolling(n, 0.0);
  Eigen::Quaterniond measured = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond rolling = Eigen::Quaterniond::Identity();
  for (std::size_t i = 1; i < n; ++i) {
    const Eigen::Vector3d w = reckoned.omegaBase[i] * reckoned.dtS[i];
    measured = (quaternionFromRotationVector(w) * measured).normalized();
    rolling = (quaternionFromRotationVector(Eigen::Vector3d(w.x(), w.y(), 0.0)) * rolling)
                  .normalized();
    psi[i] = psi[i - 1] + wrapPi(twistAboutVertical(measured) - psi[i - 1]);
    psiRolling[i] = psiRolling[i - 1] + wrapPi(twistAboutVertical(rolling) - psiRolling[i - 1]);
  }
  SpinFit r;
  const auto [lo, hi] = std::minmax_element(psiRolling.begin(), psiRolling.end());
  r.spreadDeg = (*hi - *lo) * kDegPerRad;
  Eigen::MatrixXd X(static_cast<Eigen::Index>(n), withDrift ? 3 : 2);
  Eigen::VectorXd y(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    X(row, 0) = psiRolling[i];
    X(row, 1) = 1.0;
    if (withDrift) X(row, 2) = in.tS[i] - in.tS.front();
    y[row] = psi[i];
  }
  r.fit = leastSquares(X, y);
  return r;
}

double lagSse(const std::vector<double>& tS, const std::vector<Eigen::Vector2d>& zCmdMm,
              const std::vector<Eigen::Vector2d>& zMm, double tauS) {
  const std::vector<Eigen::Vector2d> y = lagResponse(tS, zCmdMm, zMm.front(), tauS);
  double s = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) s += (y[i] - zMm[i]).squaredNorm();
  return s;
}

}  // namespace

std::string describe(IdentificationRefusal code, double value) {
  switch (code) {
    case IdentificationRefusal::kTooFewSamples:
      return "the session has " + numberText(value) + " IMU samples, too few to identify anything (needs " +
             std::to_string(kMinIdentificationSamples) + ")";
    case IdentificationRefusal::kTooShort:
      return "the session lasts " + numberText(value) + " s, too short to identify anything (needs " +
             numberText(kMinIdentificationS) + " s)";
    case IdentificationRefusal::kZ1Still:
      return "z1 barely moved (standard deviation " + numberText(value) +
             " mm, needs " + numberText(kMinExcitationMm) +
             " mm): cannot identify B's first column";
    case IdentificationRefusal::kZ2Still:
      return "z2 barely moved (standard deviation " + numberText(value) +
             " mm, needs " + numberText(kMinExcitationMm) +
             " mm): cannot identify B's second column";
    case IdentificationRefusal::kFingersTogether:
      return "z1 and z2 moved together (correlation " + numberText(value) +
             "): cannot tell B's two columns apart";
    case IdentificationRefusal::kNoSpin:
      return "the rolling built up too little spin about the vertical (spread " + numberText(value) +
             " deg, needs " + numberText(kMinSpinSpreadDeg) +
             " deg): cannot identify the spin efficiency";
    case IdentificationRefusal::kCommandStill:
      return "the commanded heights barely moved (standard deviation " + numberText(value) +
             " mm): cannot identify the servo lag";
    case IdentificationRefusal::kBadSamples:
      return "sample " + numberText(value) +
             " is not finite or not later than the one before: cannot identify from it";
  }
  return "cannot identify";
}

double twistAboutVertical(const Eigen::Quaterniond& Q) {
  return wrapPi(2.0 * std::atan2(Q.z(), Q.w()));
}

double autocorrelationInflation(const std::vector<double>& residuals) {
  if (residuals.size() < 3) return 1.0;
  const double m = mean(residuals);
  double num = 0.0;
  double den = 0.0;
  for (std::size_t i = 0; i < residuals.size(); ++i) {
    const double e = residuals[i] - m;
    den += e * e;
    if (i > 0) num += e * (residuals[i - 1] - m);
  }
  const double rho = den > 0.0 ? std::clamp(num / den, 0.0, 0.999) : 0.0;
  return std::sqrt((1.0 + rho) / (1.0 - rho));
}

std::vector<Eigen::Vector2d> lagResponse(const std::vector<double>& tS,
                                         const std::vector<Eigen::Vector2d>& zCmdMm,
                                         const Eigen::Vector2d& z0Mm, double tauS) {
  std::vector<Eigen::Vector2d> y(tS.size());
  if (tS.empty()) return y;
  y[0] = z0Mm;
  for (std::size_t i = 1; i < tS.size(); ++i) {
    const double h = tS[i] - tS[i - 1];
    if (tauS <= 0.0 || h <= 0.0) {
      y[i] = zCmdMm[i];
      continue;
    }
    // u(t) = u0 + s (t - t0): y = u - s tau + (y0 - u0 + s tau) exp(-(t - t0) / tau).
    const Eigen::Vector2d s = (zCmdMm[i] - zCmdMm[i - 1]) / h;
    const double a = std::exp(-h / tauS);
    y[i] = zCmdMm[i] - s * tauS + a * (y[i - 1] - zCmdMm[i - 1] + s * tauS);
  }
  return y;
}

Estimate fitServoLag(const std::vector<double>& tS, const std::vector<Eigen::Vector2d>& zCmdMm,
                     const std::vector<Eigen::Vector2d>& zMm, double* residualMm) {
  // Golden-section search for the least-squares tau in [0, kMaxLagS].
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = 0.0;
  double hi = kMaxLagS;
  double x1 = hi - g * (hi - lo);
  double x2 = lo + g * (hi - lo);
  double f1 = lagSse(tS, zCmdMm, zMm, x1);
  double f2 = lagSse(tS, zCmdMm, zMm, x2);
  while (hi - lo > 1e-7) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = lagSse(tS, zCmdMm, zMm, x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = lagSse(tS, zCmdMm, zMm, x2);
    }
  }
  Estimate e;
  e.value = 0.5 * (lo + hi);
  if (lagSse(tS, zCmdMm, zMm, 0.0) <= lagSse(tS, zCmdMm, zMm, e.value)) e.value = 0.0;
  // Standard error from the Gauss-Newton curvature at the optimum (central differences).
  const double h = 1e-4;
  const double tauLo = std::max(0.0, e.value - h);
  const double tauHi = e.value + h;
  const auto yLo = lagResponse(tS, zCmdMm, zMm.front(), tauLo);
  const auto yHi = lagResponse(tS, zCmdMm, zMm.front(), tauHi);
  const auto y = lagResponse(tS, zCmdMm, zMm.front(), e.value);
  double jtj = 0.0;
  double sse = 0.0;
  std::vector<double> r1;
  std::vector<double> r2;
  for (std::size_t i = 0; i < y.size(); ++i) {
    jtj += ((yHi[i] - yLo[i]) / (tauHi - tauLo)).squaredNorm();
    const Eigen::Vector2d r = zMm[i] - y[i];
    sse += r.squaredNorm();
    r1.push_back(r.x());
    r2.push_back(r.y());
  }
  const double dof = std::max(1.0, 2.0 * static_cast<double>(y.size()) - 1.0);
  const double inflation = std::max(autocorrelationInflation(r1), autocorrelationInflation(r2));
  e.stdError = jtj > 0.0 ? std::sqrt(sse / dof / jtj) * inflation : 0.0;
  if (residualMm) *residualMm = std::sqrt(sse / std::max<std::size_t>(1, y.size()));
  return e;
}

std::vector<std::pair<int, int>> restSegments(const IdentificationInput& in) {
  std::vector<std::pair<int, int>> segments;
  const int n = static_cast<int>(in.tS.size());
  int i = 0;
  while (i < n) {
    Eigen::Vector4d lo;
    lo << in.zCmdMm[i], in.zMm[i];
    Eigen::Vector4d hi = lo;
    int j = i;
    while (j + 1 < n) {
      Eigen::Vector4d v;
      v << in.zCmdMm[j + 1], in.zMm[j + 1];
      const Eigen::Vector4d nlo = lo.cwiseMin(v);
      const Eigen::Vector4d nhi = hi.cwiseMax(v);
      if ((nhi - nlo).maxCoeff() > kRestToleranceMm) break;
      lo = nlo;
      hi = nhi;
      ++j;
    }
    if (in.tS[j] - in.tS[i] >= kMinRestS) {
      segments.emplace_back(i, j);
      i = j + 1;
    } else {
      ++i;
    }
  }
  return segments;
}

Identification identify(const IdentificationInput& in) {
  const std::size_t n = in.tS.size();
  if (in.zCmdMm.size() != n || in.zMm.size() != n || in.gyroDps.size() != n) {
    return refuse(IdentificationRefusal::kBadSamples, 0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(in.tS[i]) || !in.zCmdMm[i].allFinite() || !in.zMm[i].allFinite() ||
        !in.gyroDps[i].allFinite() || (i > 0 && !(in.tS[i] > in.tS[i - 1]))) {
      return refuse(IdentificationRefusal::kBadSamples, static_cast<double>(i));
    }
  }
  if (n < static_cast<std::size_t>(kMinIdentificationSamples)) {
    return refuse(IdentificationRefusal::kTooFewSamples, static_cast<double>(n));
  }
  const double duration = in.tS.back() - in.tS.front();
  if (duration < kMinIdentificationS) return refuse(IdentificationRefusal::kTooShort, duration);

  const std::vector<double> z1 = component(in.zMm, 0);
  const std::vector<double> z2 = component(in.zMm, 1);
  if (const double s = stdDev(z1); s < kMinExcitationMm) {
    return refuse(IdentificationRefusal::kZ1Still, s);
  }
  if (const double s = stdDev(z2); s < kMinExcitationMm) {
    return refuse(IdentificationRefusal::kZ2Still, s);
  }
  if (const double c = correlation(z1, z2); std::abs(c) > kMaxFingerCorrelation) {
    return refuse(IdentificationRefusal::kFingersTogether, c);
  }
  const double cmdSpread =
      std::min(stdDev(component(in.zCmdMm, 0)), stdDev(component(in.zCmdMm, 1)));
  if (cmdSpread < kMinExcitationMm) return refuse(IdentificationRefusal::kCommandStill, cmdSpread);

  Identification id;
  id.samples = static_cast<int>(n);
  id.durationS = duration;

  // Gyro bias from the rest segments.
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  std::vector<std::vector<double>> restGyro(3);
  for (const auto& [a, b] : restSegments(in)) {
    id.restS += in.tS[b] - in.tS[a];
    // The edges of a rest band still move a little (the band is 0.02 mm wide; a lagging servo
    // settles): the bias comes from its inner part only.
    for (int i = a + 1; i <= b; ++i) {
      if (in.tS[i] < in.tS[a] + kRestMarginS || in.tS[i] > in.tS[b] - kRestMarginS) continue;
      for (int axis = 0; axis < 3; ++axis) restGyro[axis].push_back(in.gyroDps[i][axis]);
    }
  }
  if (restGyro[0].size() >= 2) {
    for (int axis = 0; axis < 3; ++axis) {
      bias[axis] = mean(restGyro[axis]);
      const std::vector<double>& v = restGyro[axis];
      id.gyroBiasStdErrorDps[axis] = stdDev(v) / std::sqrt(static_cast<double>(v.size())) *
                                     autocorrelationInflation(v);
    }
    id.gyroBiasDps = bias;
  }
  const Reckoned reckoned = reckon(in, bias);

  // Spin: the measured rotation against the one its rolling alone would make.
  const bool withDrift = !id.gyroBiasDps.has_value();
  const SpinFit spin = fitSpin(in, reckoned, withDrift);
  if (spin.spreadDeg < kMinSpinSpreadDeg) {
    return refuse(IdentificationRefusal::kNoSpin, spin.spreadDeg);
  }
  if (!spin.fit) return refuse(IdentificationRefusal::kNoSpin, spin.spreadDeg);
  // The bias's own error turns the measured rotation: carry it into eta's error, one axis at a
  // time (a finite difference of one standard error).
  double etaVariance = spin.fit->stdError[0] * spin.fit->stdError[0];
  for (int axis = 0; axis < 3 && id.gyroBiasDps; ++axis) {
    Eigen::Vector3d shifted = bias;
    shifted[axis] += id.gyroBiasStdErrorDps[axis];
    const SpinFit moved = fitSpin(in, reckon(in, shifted), withDrift);
    if (moved.fit) {
      const double d = moved.fit->beta[0] - spin.fit->beta[0];
      etaVariance += d * d;
    }
  }
  id.spinEfficiency = {spin.fit->beta[0], std::sqrt(etaVariance)};

  const MapFit map = fitMap(in.tS, in.zMm, reckoned.XceMm);
  if (!map.ok) return refuse(IdentificationRefusal::kFingersTogether, correlation(z1, z2));
  id.k = {map.p[0], map.stdError[0]};
  id.column1Deg = {map.p[1] * kDegPerRad, map.stdError[1] * kDegPerRad};
  id.column2Deg = {map.p[2] * kDegPerRad, map.stdError[2] * kDegPerRad};
  id.map.k = map.p[0];
  id.map.B << std::cos(map.p[1]), std::cos(map.p[2]), std::sin(map.p[1]), std::sin(map.p[2]);
  id.offsetMm = map.p.segment<2>(3);
  id.driftMmPerS = map.p.segment<2>(5);
  id.residualMm = map.rmsMm;

  id.lagS = fitServoLag(in.tS, in.zCmdMm, in.zMm, &id.lagResidualMm);
  id.ok = true;
  return id;
}

}  // namespace ballcloth::model
