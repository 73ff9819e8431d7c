# ballcloth_app_common: what more than one program parses the same way (the simulated bench's
# options, the checks of numbers), so that ballcloth-cli, ballcloth-sim and ballcloth accept the same
# flags and refuse the same values in the same words.
ballcloth_add_layer(app_common FOLDERS app/common
  PUBLIC_DEPS ballcloth::simulation CLI11::CLI11
  PRECOMPILE <Eigen/Dense> <CLI/CLI.hpp>)
