// A periodic cubic spline through N equally spaced samples of a closed curve in the plane: the
// C2 interpolant of y_0..y_{N-1} at t_i = i h, h = T / N, with y_N = y_0. Its second derivatives
// M_i solve the cyclic tridiagonal system
//     M_{i-1} + 4 M_i + M_{i+1} = 6 (y_{i+1} - 2 y_i + y_{i-1}) / h^2,
// here by the Thomas algorithm with the Sherman-Morrison correction for the two corner entries
// (O(N)). On [t_i, t_i + h], with s = t - t_i,
//     y(t) = M_i (h - s)^3 / (6h) + M_{i+1} s^3 / (6h) + (y_i / h - M_i h / 6) (h - s)
//            + (y_{i+1} / h - M_{i+1} h / 6) s.
// For a smooth periodic f the error is at most (5/384) h^4 max |f''''| (Hall and Meyer, 1976).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ballcloth::model {

class PeriodicSpline {
 public:
  // Throws std::invalid_argument for fewer than 3 samples, non-finite samples or a period that is
  // not positive and finite.
  PeriodicSpline(std::vector<Eigen::Vector2d> samples, double periodS);

  // Any t: the curve repeats with the period.
  Eigen::Vector2d at(double tS) const;
  // dy/dt, per second.
  Eigen::Vector2d derivativeAt(double tS) const;
  int size() const { return static_cast<int>(y_.size()); }
  double periodS() const { return periodS_; }
  const std::vector<Eigen::Vector2d>& samples() const { return y_; }

 private:
  // The interval i of t and the offset s in it.
  void locate(double tS, int& i, double& s) const;

  std::vector<Eigen::Vector2d> y_;
  std::vector<Eigen::Vector2d> m_;  // second derivatives at the samples
  double periodS_;
  double h_;
};

}  // namespace ballcloth::model
