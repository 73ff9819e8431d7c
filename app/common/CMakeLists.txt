# ballcloth_app_common: what more than one program parses the same way (the simulated bench's
# options, the checks of numbers), so that ballcloth-cli, ballcloth-sim and ballcloth accept the same
# flags and refuse the same values in the same words.
file(GLOB BALLCLOTH_APP_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
ballcloth_add_layer(app_common
  SOURCES ${BALLCLOTH_APP_COMMON_SOURCES}
  PUBLIC_DEPS ballcloth::device CLI11::CLI11
  PRECOMPILE <Eigen/Dense> <CLI/CLI.hpp>)
