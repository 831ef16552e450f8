// Time per layer of toolpath planning + G-code generation (PrintJob, the
// same code the daemon streams from), for the layers of every example solid
// with both shipped printer profiles. Counters: layers, G-code bytes and
// lines per layer, CPU microseconds per layer. The layers are exact analytic
// sections (tests/core/gcode/support/analytic_solids.hpp), built before
// timing, so only the toolpath and G-code stages are measured.
//
//   build/gcode/bench/toolpath/bench_toolpath [--benchmark_filter=sphere]
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/gcode/print_job.hpp"
#include "core/gcode/profile.hpp"
#include "tests/core/gcode/support/analytic_solids.hpp"

namespace {

using namespace lamina;

std::string read_config(const std::string& relative) {
    std::ifstream in(std::string(LAMINA_SOURCE_DIR) + "/config/" + relative);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

PrintSettings settings_for(const std::string& printer, const std::string& material) {
    return merge_settings(parse_printer_profile(read_config("printers/" + printer + ".json"), printer),
                          parse_material_profile(read_config("materials/" + material + ".json"), material),
                          {});
}

void run(benchmark::State& state, testing::Solid solid, const std::string& printer,
         const std::string& material) {
    const PrintSettings settings = settings_for(printer, material);
    const Box3 bounds = testing::bounds_of(solid);
    const double h = settings.layer_height_mm;
    const int count = static_cast<int>(std::ceil((bounds.max.z - bounds.min.z) / h - 1e-9));
    std::vector<Layer> layers;
    for (int i = 0; i < count; ++i) layers.push_back(testing::section(solid, bounds.min.z + (i + 0.5) * h));
    std::size_t bytes = 0, lines = 0;
    double seconds = 0;
    for (auto _ : state) {
        const std::clock_t start = std::clock();
        PrintJob job(settings, bounds);
        bytes = lines = 0;
        auto take = [&](const std::vector<std::string>& out) {
            lines += out.size();
            for (const std::string& line : out) bytes += line.size() + 1;
        };
        take(job.start_gcode());
        for (const Layer& layer : layers) take(job.push_layer(layer));
        take(job.finish());
        benchmark::DoNotOptimize(bytes);
        seconds += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    }
    const double n = static_cast<double>(count);
    state.counters["layers"] = n;
    state.counters["bytes_per_layer"] = static_cast<double>(bytes) / n;
    state.counters["lines_per_layer"] = static_cast<double>(lines) / n;
    state.counters["cpu_us_per_layer"] = seconds * 1e6 / (n * static_cast<double>(state.iterations()));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * count);
}

void register_all() {
    for (testing::Solid solid : testing::all_solids()) {
        for (auto [printer, material] : {std::pair{"generic-i3", "pla"}, std::pair{"ender3", "petg"}}) {
            const std::string name = "PrintJob/" + testing::name_of(solid) + "/" + printer;
            benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& s) { run(s, solid, printer, material); })
                ->Unit(benchmark::kMillisecond)
                ->Iterations(2);
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
