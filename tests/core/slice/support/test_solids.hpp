// The NURBS models of the oracle's test solids (exact_sections.hpp lists
// their dimensions), built with the exact rational builders and placed with
// the rigid transforms of core/nurbs, so the slicer sees real models.
#pragma once

#include "core/model/model.hpp"
#include "tests/core/slice/support/exact_sections.hpp"

namespace lamina::testing {

Model solid_model(SolidKind kind, const Placement& placement = {});

}  // namespace lamina::testing
