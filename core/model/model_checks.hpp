// Model-level facts and sanity checks for `lamina inspect` and the daemon:
// conservative bounds from the control nets, and warnings about things that
// are legal in the format but probably not what the user meant (a face whose
// control net has no area, trim loops outside the face's domain or turning
// the wrong way, bodies whose bounds overlap — printed as their union).
// Warnings never stop a print; they are reported. Pure functions; any thread.
#pragma once

#include <string>
#include <vector>

#include "core/geometry/box.hpp"
#include "core/model/model.hpp"

namespace lamina {

// The box of the control points. It contains the surface because every
// weight is positive (convex hull property); for the example solids it is
// exact.
Box3 control_net_bounds(const NurbsSurface& surface);
Box3 body_bounds(const Body& body);
Box3 model_bounds(const Model& model);

struct ModelWarning {
    int body = -1;        // index of the body concerned (-1: the whole model)
    int face = -1;        // index of the face concerned (-1: the whole body or model)
    std::string message;  // complete sentence naming the body (and face)
};

std::vector<ModelWarning> model_warnings(const Model& model);

}  // namespace lamina
