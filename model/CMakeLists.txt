# model: the ball-on-cloth static model and planning (docs/model.md). Eigen + Ceres; no Qt, no I/O.
# Ceres is private: no model header includes it, so nothing above the model sees it.
ballcloth_add_layer(model FOLDERS model
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Ceres::ceres
  PRECOMPILE <Eigen/Dense>)
