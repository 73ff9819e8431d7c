# model: the ball-on-cloth static model and planning (docs/model.md). Eigen + Ceres; no Qt, no I/O.
# Ceres is private: no model header includes it, so nothing above the model sees it.
file(GLOB BALLCLOTH_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ballcloth_add_layer(model
  SOURCES ${BALLCLOTH_MODEL_SOURCES}
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Ceres::ceres
  PRECOMPILE <Eigen/Dense>)
