// The fitting part of ballcloth-cli (on_demand_part.h): model::fitLinearMap and
// model::fitLinearMapToPoints (the physics bench's fit), the functions of the model that need Ceres
// and with it SuiteSparse, BLAS, LAPACK, glog and gflags. The commands that fit the linear map
// (fit, inverse, orbit, run, identify, sweep) load it when they fit; the others never do.
#pragma once

#include "app/cli/on_demand/on_demand_part.h"
#include "model/linear_map.h"

namespace ballcloth::cli {

inline constexpr const char* kFitPartName = "fit";

struct FitPartTable {
  PartHeader header;
  model::LinearFit (*fitLinearMap)(const model::Params& p, const model::Grid& g,
                                   const model::FitProgressCallback& progress);
  model::LinearFit (*fitLinearMapToPoints)(const std::vector<Eigen::Vector2d>& u,
                                           const std::vector<Eigen::Vector2d>& Xc, int inputs,
                                           const model::FitProgressCallback& progress);
};

}  // namespace ballcloth::cli
