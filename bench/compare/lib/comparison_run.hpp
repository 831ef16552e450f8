// What the comparison runner measures (issue 8): the plan (models, heights,
// tolerances of both methods) and the rows it produces, one per model ×
// method × tolerance × height, each scored against the exact section.
// run_model runs on the calling thread, one layer at a time; the times are
// the thread's CPU time, so models may run on several threads at once.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench/compare/lib/layer_score.hpp"
#include "core/geometry/triangle.hpp"
#include "core/slice/layer.hpp"
#include "tests/core/slice/support/exact_sections.hpp"

namespace lamina::compare {

enum class Method { tessellation, point_based, prusa_slicer, cura_engine };
enum class HeightKind { touch, below, above, ordinary, slicer_layer };

const char* method_name(Method m);
const char* height_kind_name(HeightKind k);

struct Row {
    std::string model;
    Method method = Method::tessellation;
    double tolerance = 0;
    double z = 0;
    HeightKind kind = HeightKind::ordinary;
    std::vector<std::string> topology_errors;
    double hausdorff = 0;  // < 0: one side empty
    double area_error = 0;
    double exact_area = 0;
    double layer_ms = 0;   // CPU time of the slice (other slicers: the process's CPU time / its layers)
};

// The model size and preparation time for one method and tolerance.
struct Preparation {
    std::string model;
    Method method = Method::tessellation;
    double tolerance = 0;
    std::size_t elements = 0;  // triangles, or tiny patches
    std::size_t bezier_patches = 0;
    double prepare_ms = 0;     // CPU time: tessellation + welding, or the patch index build
};

// One run of another slicer on an STL file of the tessellation.
struct ExternalRun {
    std::string model;
    Method method = Method::prusa_slicer;
    double tolerance = 0;  // chord tolerance t of the STL
    std::size_t triangles = 0;
    bool ok = false;
    std::string failure;   // why not, when !ok
    double wall_s = 0, cpu_s = 0;
    int layers = 0, scored_layers = 0;
};

// Where the runner's own CPU time went: one entry per model × stage ×
// method × tolerance (stage: "exact sections", "prepare", "slice", "score",
// "other slicers" — writing their STL, reading and scoring their G-code; the
// other slicers' processes are in ExternalRun::cpu_s).
struct Cost {
    std::string model;
    std::string stage;
    Method method = Method::tessellation;
    double tolerance = 0;
    double cpu_ms = 0;  // CPU time of the thread that did it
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
    std::vector<ExternalRun> external;
    std::vector<Cost> costs;
    std::vector<KeptLayer> kept;  // touch heights, at the picture tolerances
    std::vector<std::pair<std::string, testing::ExactSection>> exact_kept;
    void append(RunResult other);
};

// Scores a layer (at its own z) against the exact section, at a tolerance.
using LayerScorer = std::function<LayerScore(const Layer& layer, double tolerance)>;

// Runs other slicers on the mesh of `model` at chord tolerance `chord`,
// adding their runs and rows to `out` (see runner/external_slicers.hpp).
using MeshHook = std::function<void(const std::string& model, double chord, const std::vector<Triangle>& mesh,
                                    const LayerScorer& score, RunResult& out)>;

struct Plan {
    std::vector<std::string> models;  // example model names
    std::vector<double> chord_tolerances{0.5, 0.1, 0.02, 0.005};
    std::vector<double> point_tolerances{0.05, 0.02, 0.005};
    MeshHook external;                // empty: no other slicers
};

// The tolerances whose layers are kept for pictures.
constexpr double kPictureChord = 0.1;
constexpr double kPicturePoint = 0.02;

std::optional<testing::SolidKind> oracle_solid(const std::string& example_name);

// One example model, every height, every tolerance of both methods.
RunResult run_model(const Plan& plan, const std::string& name, bool verbose);
// Every model of the plan, one after the other.
RunResult run_comparison(const Plan& plan, bool verbose);

}  // namespace lamina::compare
