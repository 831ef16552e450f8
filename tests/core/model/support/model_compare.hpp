// Test support: bit-for-bit comparison of two models (−0.0 differs from 0.0,
// as it would after a lossy round trip), reporting the first difference.
#pragma once

#include <string>

#include "core/model/model.hpp"

namespace lamina::test {

// "" when identical, else e.g. "body 0 face 2 control point 7 x: 1.5 vs 1.5000000000000002".
std::string first_difference(const Model& a, const Model& b);

}  // namespace lamina::test
