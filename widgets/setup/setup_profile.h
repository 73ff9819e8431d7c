// Between the set-up pages' shared BenchSetupContext and a bench profile file
// (device/hand/bench_profile.h): what the pages found replaces the profile's ports, bauds,
// calibration and IMU fields; the rest of the profile (geometry, bench model) is kept.
#pragma once

#include "device/hand/bench_profile.h"
#include "widgets/setup/bench_setup_context.h"

namespace ballcloth::widgets {

device::BenchProfile profileFromContext(const BenchSetupContext& c, device::BenchProfile base = {});
BenchSetupContext contextFromProfile(const device::BenchProfile& p);

}  // namespace ballcloth::widgets
