// The fitting part itself, ballcloth-cli-fit.so: the model's own fitLinearMap (model/linear_map.cpp
// with Ceres), behind the table that fit_on_demand.cpp calls.
#include "app/cli/on_demand/fit_part.h"

#include "ballcloth_version.h"

namespace {

const ballcloth::cli::FitPartTable kTable = {{ballcloth::kVersion},
                                             &ballcloth::model::fitLinearMap,
                                             &ballcloth::model::fitLinearMapToPoints};

}  // namespace

extern "C" const ballcloth::cli::PartHeader* ballcloth_cli_fit_part() { return &kTable.header; }
