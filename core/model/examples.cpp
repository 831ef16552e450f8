// The example models (see examples.hpp): one small builder call per name.
#include "core/model/examples.hpp"

#include <functional>
#include <utility>

#include "core/error.hpp"
#include "core/nurbs/builders.hpp"

namespace lamina {
namespace {

Model of(std::vector<Body> bodies) {
    Model model;
    model.units = "mm";
    model.bodies = std::move(bodies);
    return model;
}

using Maker = std::function<Model()>;

const std::vector<std::pair<std::string, Maker>>& makers() {
    static const std::vector<std::pair<std::string, Maker>> list = {
        {"sphere",
         [] {
             return of({make_sphere({0, 0, 20}, 20)});
         }},
        {"torus",
         [] {
             return of({make_torus({0, 0, 5}, 20, 5)});
         }},
        {"cone",
         [] {
             return of({make_cone({0, 0, 0}, 20, 30)});
         }},
        {"cylinder",
         [] {
             return of({make_cylinder({-30, 0, 10}, {30, 0, 10}, 10)});
         }},
        {"box",
         [] {
             return of({make_box({-20, -15, 0}, {20, 15, 20})});
         }},
        {"stepped",
         [] {
             return of({make_box({-20, -20, 0}, {20, 20, 10}, "base"),
                        make_box({-10, -10, 10}, {10, 10, 20}, "top")});
         }},
        {"stepped_one_body",
         [] {
             return of({make_stepped_block({-20, -20, 0}, {40, 40, 10}, {20, 20, 10})});
         }},
        {"two_spheres",
         [] {
             return of(
                 {make_sphere({-10, 0, 15}, 15, "left"), make_sphere({10, 0, 15}, 15, "right")});
         }},
        {"hollow_sphere",
         [] {
             return of({make_hollow_sphere({0, 0, 20}, 20, 15)});
         }},
    };
    return list;
}

}  // namespace

Model example_model(const std::string& name) {
    for (const auto& [known, make] : makers()) {
        if (known == name) return make();
    }
    std::string names;
    for (const std::string& n : example_model_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("unknown example '" + name + "' (known: " + names + ")");
}

std::vector<std::string> example_model_names() {
    std::vector<std::string> names;
    for (const auto& entry : makers()) names.push_back(entry.first);
    return names;
}

}  // namespace lamina
