# ballcloth_app_common: what more than one program parses the same way (the simulated bench's
# options), so that ballcloth-cli and ballcloth-sim accept the same flags.
ballcloth_add_layer(app_common FOLDERS app/common
  PUBLIC_DEPS ballcloth::simulation CLI11::CLI11
  PRECOMPILE <Eigen/Dense> <CLI/CLI.hpp>)
