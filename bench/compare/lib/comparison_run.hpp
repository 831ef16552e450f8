// What the comparison runner measures (issue 8): the plan (models, heights,
// tolerances of both methods) and the rows it produces, one per model ×
// method × tolerance × height, each scored against the exact section.
// Runs on the calling thread, one layer at a time, so the timings are of one core.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/slice/layer.hpp"
#include "tests/core/slice/support/exact_sections.hpp"

namespace lamina::compare {

enum class Method { tessellation, point_based };
enum class HeightKind { touch, below, above, ordinary };

const char* method_name(Method m);
const char* height_kind_name(HeightKind k);

struct Plan {
    std::vector<std::string> models;  // example model names
    std::vector<double> chord_tolerances{0.5, 0.1, 0.02, 0.005};
    std::vector<double> point_tolerances{0.05, 0.02, 0.005};
    // Point-based layers on or within 2 µm of a planar face cost area/τ²;
    // the default run slices them only at the coarsest τ.
    bool full = false;
};

struct Row {
    std::string model;
    Method method = Method::tessellation;
    double tolerance = 0;
    double z = 0;
    HeightKind kind = HeightKind::ordinary;
    bool skipped = false;  // not sliced (cost); see Plan::full
    std::vector<std::string> topology_errors;
    double hausdorff = 0;  // < 0: one side empty
    double area_error = 0;
    double exact_area = 0;
    double layer_ms = 0;
};

// The model size and preparation time for one method and tolerance.
struct Preparation {
    std::string model;
    Method method = Method::tessellation;
    double tolerance = 0;
    std::size_t elements = 0;  // triangles, or tiny patches
    std::size_t bezier_patches = 0;
    double prepare_ms = 0;     // tessellation + welding, or the patch index build
};

// A layer kept for the side-by-side pictures.
struct KeptLayer {
    std::string model;
    double z = 0;
    Method method = Method::tessellation;
    double tolerance = 0;
    Layer layer;
};

struct RunResult {
    std::vector<Row> rows;
    std::vector<Preparation> preparations;
    std::vector<KeptLayer> kept;  // touch heights, at the picture tolerances
    std::vector<std::pair<std::string, testing::ExactSection>> exact_kept;
};

// The tolerances whose layers are kept for pictures.
constexpr double kPictureChord = 0.1;
constexpr double kPicturePoint = 0.02;

std::optional<testing::SolidKind> oracle_solid(const std::string& example_name);
RunResult run_comparison(const Plan& plan, bool verbose);

}  // namespace lamina::compare
