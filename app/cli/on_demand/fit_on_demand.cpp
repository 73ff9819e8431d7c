// ballcloth-cli's model::fitLinearMap and model::fitLinearMapToPoints: the model's functions,
// reached through the fitting part (fit_part.h) so that Ceres and its libraries load only when a
// command fits. Only the program links this file: one of its own object files defines the
// functions, so the linker takes no linear_map.o from the model's library and, linking --as-needed,
// drops Ceres. The libraries (and the in-process tests that link them) keep model/linear_map.cpp.
#include <stdexcept>

#include "app/cli/on_demand/fit_part.h"

namespace ballcloth::model {

// A missing part is a broken installation, not an answer of the model: it throws, and the command
// ends with the loader's reason (runCli() prints it, exit status 1).
LinearFit fitLinearMap(const Params& p, const Grid& g, const FitProgressCallback& progress) {
  const cli::Part<cli::FitPartTable> fit = cli::part<cli::FitPartTable>(cli::kFitPartName);
  if (fit.table == nullptr) throw std::runtime_error(fit.error);
  return fit.table->fitLinearMap(p, g, progress);
}

LinearFit fitLinearMapToPoints(const std::vector<Eigen::Vector2d>& u,
                               const std::vector<Eigen::Vector2d>& Xc, int inputs,
                               const FitProgressCallback& progress) {
  const cli::Part<cli::FitPartTable> fit = cli::part<cli::FitPartTable>(cli::kFitPartName);
  if (fit.table == nullptr) throw std::runtime_error(fit.error);
  return fit.table->fitLinearMapToPoints(u, Xc, inputs, progress);
}

}  // namespace ballcloth::model
