// The slicer's own setting among a job's overrides: `tolerance` is split out
// before the rest go to the profiles (daemon/common/profile_loader.hpp).
// Event-loop thread (job.start).
#pragma once

#include <map>
#include <string>

namespace lamina {

// Removes "tolerance" / "tolerance_mm" from `overrides` and returns it (or
// `fallback`); InputError when it is not a number in [0.001, 1] mm.
double take_tolerance(std::map<std::string, std::string>& overrides, double fallback);

}  // namespace lamina
