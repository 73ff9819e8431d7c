// Residual of the linear map fit (docs/model.md section 4) for one grid input u with its solved
// contact point Xc0(u):
//
//   r = k B(theta) u - Xc0,   B(theta) = [[cos theta_1, cos theta_2], [sin theta_1, sin theta_2]]
//
// Parametrising each column of B by its angle keeps the columns unit-norm without constraints.
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <cmath>

namespace ballcloth::model {

class LinearMapResidual {
 public:
  LinearMapResidual(const Eigen::Vector2d& u, const Eigen::Vector2d& Xc) : u_(u), Xc_(Xc) {}

  template <typename T>
  bool operator()(const T* k, const T* theta1, const T* theta2, T* residual) const {
    using std::cos;
    using std::sin;
    Eigen::Map<Eigen::Matrix<T, 2, 1>> r(residual);
    r[0] = k[0] * (cos(theta1[0]) * u_[0] + cos(theta2[0]) * u_[1]) - Xc_[0];
    r[1] = k[0] * (sin(theta1[0]) * u_[0] + sin(theta2[0]) * u_[1]) - Xc_[1];
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector2d& u, const Eigen::Vector2d& Xc) {
    return new ceres::AutoDiffCostFunction<LinearMapResidual, 2, 1, 1, 1>(
        new LinearMapResidual(u, Xc));
  }

 private:
  Eigen::Vector2d u_;
  Eigen::Vector2d Xc_;
};

}  // namespace ballcloth::model
