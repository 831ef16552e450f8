// Print settings for a job from profile names or files: the printer profile
// (config/printers/NAME.json), the material (config/materials/NAME.json) and
// the job's overrides, merged by core/gcode. Profiles are looked for in
// $LAMINA_CONFIG_DIR, the installed share/lamina, then the source tree's
// config/. Also splits the slicer's own `tolerance` out of the overrides.
// Event-loop thread (job.start).
#pragma once

#include <map>
#include <string>

#include "core/gcode/print_settings.hpp"

namespace lamina {

// Throws InputError naming the profile and the key.
PrintSettings load_job_settings(const std::string& printer, const std::string& material,
                                const std::map<std::string, std::string>& overrides);

// The path of a profile: `name_or_path` itself when it names a file (has a '/'
// or ends in .json), else <dir>/<kind>/<name>.json from the search folders.
std::string find_profile(const std::string& kind, const std::string& name_or_path);

// Removes "tolerance" / "tolerance_mm" from `overrides` and returns it (or
// `fallback`); InputError when it is not a number in [0.001, 1] mm.
double take_tolerance(std::map<std::string, std::string>& overrides, double fallback);

}  // namespace lamina
