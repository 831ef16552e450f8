// Google Benchmark program for real CAD models (issue 7): for every STEP and
// IGES file in ../shared/models (found at start-up, sorted by name),
//   Import/<file>      import_cad_file with trims within τ/10 (τ = 0.02):
//                      read, transfer, face conversion and the volume checks
//                      (counters: bodies, faces, warnings)
//   BuildIndex/<file>  the patch index at τ = 0.02, h = 0.2 (counter: tiny patches)
//   Layers/<file>      layers sliced one after another with a LayerSlicer at
//                      τ = 0.02: every layer z = zmin + (i + ½)·0.2, or 40 of
//                      them evenly spread when the model has more (counters:
//                      layers in the model, layers sliced, median, 90th
//                      percentile and max wall time per layer in ms, the
//                      median thread CPU time per layer, regions)
// Models taller than 1 m (beyond any build volume) get no index or layers,
// and a model with no layer says so. Every benchmark reports the process's
// peak resident memory (ru_maxrss).
// Run: build/<dir>/bench/import/bench_import [--benchmark_filter=Layers/occt_screw]
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "daemon/cad_import/cad_import.hpp"

namespace lamina {
namespace {

constexpr double kTolerance = 0.02;
constexpr double kLayerHeight = 0.2;
constexpr std::size_t kMaxLayers = 40;
// Taller than any printer's build volume: the index at τ = 0.02 would need
// millions of tiny patches per face (occt_hammer.iges is 38 m tall in its
// own "MM" units), so such a model is skipped with the reason.
constexpr double kMaxHeightMm = 1000;

// CPU time of this thread in ms: on a shared machine the wall clock also
// counts other programs' turns, this does not.
double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

double peak_rss_mb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
}

std::vector<std::filesystem::path> shared_cad_models() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(LAMINA_SHARED_DIR "/models"))
        if (entry.is_regular_file() && is_cad_file(entry.path().string())) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

const CadImport& cached_import(const std::string& path) {
    static std::map<std::string, std::unique_ptr<CadImport>> cache;
    auto& slot = cache[path];
    if (!slot) slot = std::make_unique<CadImport>(import_cad_file(path, {kTolerance / 10}));
    return *slot;
}

const PatchIndex& cached_index(const std::string& path) {
    static std::map<std::string, std::unique_ptr<PatchIndex>> cache;
    auto& slot = cache[path];
    if (!slot)
        slot = std::make_unique<PatchIndex>(PatchIndex::build(cached_import(path).model, {kTolerance, kLayerHeight}));
    return *slot;
}

// The model's z-extent from its control nets (they contain the surfaces).
double model_height(const Model& model) {
    double lo = 1e300, hi = -1e300;
    for (const Body& body : model.bodies)
        for (const Face& face : body.faces)
            for (const WeightedPoint& p : face.surface.control_points) lo = std::min(lo, p.point.z), hi = std::max(hi, p.point.z);
    return hi - lo;
}

// False (and the benchmark skipped with the reason) for a model too tall to print.
bool printable_height(benchmark::State& state, const std::string& path) {
    const double height = model_height(cached_import(path).model);
    if (height <= kMaxHeightMm) return true;
    state.SkipWithError(("the model is " + std::to_string(static_cast<long long>(height)) +
                         " mm tall, beyond any build volume: no patch index at tau 0.02")
                            .c_str());
    return false;
}

double percentile(std::vector<double> values, double q) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const auto at = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
    return values[std::min(at, values.size() - 1)];
}

void import_model(benchmark::State& state, const std::string& path) {
    std::size_t bodies = 0, faces = 0, warnings = 0;
    for (auto _ : state) {
        CadImport imported = import_cad_file(path, {kTolerance / 10});
        bodies = imported.model.bodies.size();
        faces = 0;
        for (const Body& body : imported.model.bodies) faces += body.faces.size();
        warnings = imported.warnings.size();
        benchmark::DoNotOptimize(imported);
    }
    state.counters["bodies"] = static_cast<double>(bodies);
    state.counters["faces"] = static_cast<double>(faces);
    state.counters["warnings"] = static_cast<double>(warnings);
    state.counters["peak_rss_MB"] = peak_rss_mb();
}

void build_index(benchmark::State& state, const std::string& path) {
    if (!printable_height(state, path)) return;
    const Model& model = cached_import(path).model;
    std::size_t tiny = 0;
    for (auto _ : state) {
        PatchIndex index = PatchIndex::build(model, {kTolerance, kLayerHeight});
        tiny = index.tiny_patch_count();
        benchmark::DoNotOptimize(tiny);
    }
    state.counters["tiny_patches"] = static_cast<double>(tiny);
    state.counters["peak_rss_MB"] = peak_rss_mb();
}

// The model's layer heights, or kMaxLayers of them evenly spread (in
// increasing order, so the slicer's sweep moves up as in a print).
std::vector<double> sampled_heights(const std::vector<double>& all) {
    if (all.size() <= kMaxLayers) return all;
    std::vector<double> out;
    for (std::size_t k = 0; k < kMaxLayers; ++k) out.push_back(all[k * (all.size() - 1) / (kMaxLayers - 1)]);
    return out;
}

void slice_layers(benchmark::State& state, const std::string& path) {
    if (!printable_height(state, path)) return;
    const PatchIndex& index = cached_index(path);
    const SliceSettings settings{kTolerance, kLayerHeight};
    const std::vector<double> all = layer_heights(index.bounds(), settings);
    const std::vector<double> heights = sampled_heights(all);
    if (heights.empty()) {
        state.SkipWithError(("no layer: the model is " + std::to_string(index.bounds().max.z - index.bounds().min.z) +
                             " mm tall, less than half a layer")
                                .c_str());
        return;
    }
    std::vector<double> layer_ms, layer_cpu_ms;
    std::size_t regions = 0;
    for (auto _ : state) {
        layer_ms.clear();
        layer_cpu_ms.clear();
        regions = 0;
        LayerSlicer slicer(index, settings);
        for (double z : heights) {
            const auto start = std::chrono::steady_clock::now();
            const double cpu_start = thread_cpu_ms();
            Layer layer = slicer.slice(z);
            layer_cpu_ms.push_back(thread_cpu_ms() - cpu_start);
            layer_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            regions += layer.regions.size();
            benchmark::DoNotOptimize(layer);
        }
    }
    state.counters["model_layers"] = static_cast<double>(all.size());
    state.counters["layers_sliced"] = static_cast<double>(heights.size());
    state.counters["regions"] = static_cast<double>(regions);
    state.counters["median_layer_ms"] = percentile(layer_ms, 0.5);
    state.counters["median_layer_cpu_ms"] = percentile(layer_cpu_ms, 0.5);
    state.counters["p90_layer_ms"] = percentile(layer_ms, 0.9);
    state.counters["max_layer_ms"] = percentile(layer_ms, 1.0);
    state.counters["peak_rss_MB"] = peak_rss_mb();
}

void register_all() {
    for (const std::filesystem::path& file : shared_cad_models()) {
        const std::string path = file.string(), name = file.filename().string();
        benchmark::RegisterBenchmark(("Import/" + name).c_str(), import_model, path)
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1);
        benchmark::RegisterBenchmark(("BuildIndex/" + name).c_str(), build_index, path)
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1);
        benchmark::RegisterBenchmark(("Layers/" + name).c_str(), slice_layers, path)
            ->Unit(benchmark::kMillisecond)
            ->Iterations(1);
    }
}

}  // namespace
}  // namespace lamina

int main(int argc, char** argv) {
    lamina::register_all();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
