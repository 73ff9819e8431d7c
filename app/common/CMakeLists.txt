# ballcloth_app_common: what more than one program parses the same way (the simulated bench's
# options), so that ballcloth-cli and ballcloth-sim accept the same flags.
file(GLOB BALLCLOTH_APP_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ballcloth_add_layer(app_common
  SOURCES ${BALLCLOTH_APP_COMMON_SOURCES}
  PUBLIC_DEPS ballcloth::device CLI11::CLI11
  PRECOMPILE <Eigen/Dense> <CLI/CLI.hpp>)
