// The example models every test, benchmark and demo uses, built exactly from
// the NURBS builders with the dimensions of PEERS.md (millimetres, all
// centred on x = y = 0, resting on z = 0):
//   sphere            r 20, centre (0, 0, 20)
//   torus             R 20, r 5, axis z, lying flat on z = 0
//   cone              base r 20 on z = 0, height 30, apex up
//   cylinder          r 10 × 60 along x, lying on its side on z = 0
//   box               40 × 30 × 20
//   stepped           40 × 40 × 10 base with a 20 × 20 × 10 block centred on
//                     top, as two touching bodies ("base", "top")
//   stepped_one_body  the same part as one closed body
//   two_spheres       two overlapping spheres r 15, centres (±10, 0, 15)
//   hollow_sphere     outer r 20, inner void r 15, centre (0, 0, 20)
// examples/models/<name>.json are these models as written by
// `lamina example NAME -o FILE`. Pure functions; any thread.
#pragma once

#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace lamina {

// Throws InputError naming the known names for an unknown one.
Model example_model(const std::string& name);

// In the order listed above.
std::vector<std::string> example_model_names();

}  // namespace lamina
