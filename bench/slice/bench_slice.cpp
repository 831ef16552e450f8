// Google Benchmark program for the point-based slicer (issue 3's speed
// targets), on every example model of core/model/examples.hpp:
//   BuildIndex/<model>/tol_<τ>   patch index build at h = 0.2 and τ = 0.02, 0.005
//                                (counters: tiny and Bezier patch counts)
//   Layers/<model>/tol_<τ>       one pass over all layers z = (i + ½)·0.2 with a
//                                LayerSlicer, τ = 0.02 and 0.01 (counters: median,
//                                90th percentile and max CPU time per layer in ms)
//   MiddleLayer/<model>/tol_0.02 the layer nearest mid-height, sliced over and
//                                over by one warm LayerSlicer: a steady ordinary
//                                layer to profile (perf, callgrind) or compare
//   PlanarLayer/<model>/tol_0.02 a layer exactly on a face lying in the plane,
//                                against an ordinary layer of the same model
// Every benchmark reports the process's peak resident memory (ru_maxrss) so far.
// Per-layer times are the thread's CPU time (CLOCK_THREAD_CPUTIME_ID): on a
// shared, loaded machine wall time mostly measures the other processes.
// Run: build/<dir>/bench/slice/bench_slice [--benchmark_filter=Layers/sphere]
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <map>
#include <memory>
#include <tuple>
#include <string>
#include <vector>

#include "core/model/examples.hpp"
#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"

namespace lamina {
namespace {

constexpr double kLayerHeight = 0.2;

// CPU time of the calling thread, in ms.
double thread_cpu_ms() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) / 1e6;
}

double peak_rss_mb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

const PatchIndex& cached_index(const std::string& model, double tolerance) {
    static std::map<std::pair<std::string, double>, std::unique_ptr<PatchIndex>> cache;
    auto& slot = cache[{model, tolerance}];
    if (!slot)
        slot = std::make_unique<PatchIndex>(PatchIndex::build(example_model(model), {tolerance, kLayerHeight}));
    return *slot;
}

double percentile(std::vector<double> values, double q) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const auto at = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
    return values[std::min(at, values.size() - 1)];
}

void build_index(benchmark::State& state, const std::string& model_name, double tolerance) {
    const Model model = example_model(model_name);
    std::size_t tiny = 0, bezier = 0;
    for (auto _ : state) {
        PatchIndex index = PatchIndex::build(model, {tolerance, kLayerHeight});
        tiny = index.tiny_patch_count();
        bezier = index.bezier_patch_count();
        benchmark::DoNotOptimize(tiny);
    }
    state.counters["tiny_patches"] = static_cast<double>(tiny);
    state.counters["bezier_patches"] = static_cast<double>(bezier);
    state.counters["peak_rss_MB"] = peak_rss_mb();
}

// Slices every layer of the model once per iteration and reports the
// distribution of the per-layer times.
void all_layers(benchmark::State& state, const std::string& model_name, double tolerance) {
    const PatchIndex& index = cached_index(model_name, tolerance);
    const SliceSettings settings{tolerance, kLayerHeight};
    const std::vector<double> heights = layer_heights(index.bounds(), settings);
    std::vector<double> layer_ms;
    std::size_t regions = 0;
    for (auto _ : state) {
        layer_ms.clear();
        regions = 0;
        LayerSlicer slicer(index, settings);
        for (double z : heights) {
            const double start = thread_cpu_ms();
            Layer layer = slicer.slice(z);
            layer_ms.push_back(thread_cpu_ms() - start);
            regions += layer.regions.size();
            benchmark::DoNotOptimize(layer);
        }
    }
    state.counters["layers"] = static_cast<double>(heights.size());
    state.counters["regions"] = static_cast<double>(regions);
    state.counters["median_layer_ms"] = percentile(layer_ms, 0.5);
    state.counters["p90_layer_ms"] = percentile(layer_ms, 0.9);
    state.counters["max_layer_ms"] = percentile(layer_ms, 1.0);
    state.counters["peak_rss_MB"] = peak_rss_mb();
}

// The layer height nearest the middle of the model, again and again.
void middle_layer(benchmark::State& state, const std::string& model_name) {
    constexpr double kTolerance = 0.02;
    const PatchIndex& index = cached_index(model_name, kTolerance);
    const SliceSettings settings{kTolerance, kLayerHeight};
    const std::vector<double> heights = layer_heights(index.bounds(), settings);
    if (heights.empty()) {
        state.SkipWithError("the model has no layers");
        return;
    }
    const double z = heights[heights.size() / 2];
    LayerSlicer slicer(index, settings);
    for (auto _ : state) benchmark::DoNotOptimize(slicer.slice(z));
    state.counters["z"] = z;
    state.counters["peak_rss_MB"] = peak_rss_mb();
}

// A face in the plane (box top z = 20, stepped part's step z = 10, cone base
// z = 0) against the ordinary layer 5 mm below or above it.
void planar_layer(benchmark::State& state, const std::string& model_name, double planar_z, double ordinary_z) {
    constexpr double kTolerance = 0.02;
    const PatchIndex& index = cached_index(model_name, kTolerance);
    const SliceSettings settings{kTolerance, kLayerHeight};
    double ordinary_ms = 0;
    {
        const double start = thread_cpu_ms();
        benchmark::DoNotOptimize(slice_layer(index, ordinary_z, settings));
        ordinary_ms = thread_cpu_ms() - start;
    }
    double planar_ms = 0;
    for (auto _ : state) {
        const double start = thread_cpu_ms();
        Layer layer = slice_layer(index, planar_z, settings);
        planar_ms = thread_cpu_ms() - start;
        benchmark::DoNotOptimize(layer);
    }
    state.counters["planar_layer_ms"] = planar_ms;
    state.counters["ordinary_layer_ms"] = ordinary_ms;
    state.counters["planar_over_ordinary"] = ordinary_ms > 0 ? planar_ms / ordinary_ms : 0;
    state.counters["peak_rss_MB"] = peak_rss_mb();
}

void register_all() {
    for (const std::string& name : example_model_names()) {
        for (double tolerance : {0.02, 0.005})
            benchmark::RegisterBenchmark(("BuildIndex/" + name + "/tol_" + std::to_string(tolerance).substr(0, 5)).c_str(),
                                         build_index, name, tolerance)
                ->Unit(benchmark::kMillisecond);
        for (double tolerance : {0.02, 0.01})
            benchmark::RegisterBenchmark(("Layers/" + name + "/tol_" + std::to_string(tolerance).substr(0, 4)).c_str(),
                                         all_layers, name, tolerance)
                ->Unit(benchmark::kMillisecond)
                ->Iterations(1);
    }
    for (const std::string& name : example_model_names())
        benchmark::RegisterBenchmark(("MiddleLayer/" + name + "/tol_0.02").c_str(), middle_layer, name)
            ->Unit(benchmark::kMillisecond)
            ->MeasureProcessCPUTime();
    const std::vector<std::tuple<std::string, double, double>> planar{
        {"box", 20, 15.1}, {"stepped", 10, 5.1}, {"cone", 0, 5.1}};
    for (const auto& [name, planar_z, ordinary_z] : planar)
        benchmark::RegisterBenchmark(("PlanarLayer/" + name + "/tol_0.02").c_str(), planar_layer, name, planar_z,
                                     ordinary_z)
            ->Unit(benchmark::kMillisecond)
            ->Iterations(3);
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
