// The look-ahead bounds memory (ARCHITECTURE.md, "The look-ahead window"): a
// job's peak memory must not grow with the model's height. Two fresh daemons
// print a column and the same column 4× taller (4× the layers, the same
// cross-section, so the same work per layer) and the peak resident memory
// (VmHWM) of the laminad process is read once the model is loaded and again
// at the end of the print.
//
// Both must hold: the whole peak within 10%, and the taller model's peak once
// loaded no higher than the shorter one's whole peak. The patch index
// subdivides lazily as the slicing plane moves up, so it holds the tiny
// patches of the band near the plane, not of the whole model.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/model/model_json.hpp"
#include "core/nurbs/builders.hpp"
#include "tests/e2e/support/stack.hpp"

namespace lamina::e2e {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

struct PrintMemory {
    long long loaded_kib = 0;  // the peak once the model is loaded and indexed
    long long peak_kib = 0;    // the peak at the end of the print
    long long layers = 0;
    long long lines = 0;
};

// Prints a cylinder of radius 12 mm and `height` mm (its axis on z) on a
// fresh stack and reads laminad's peak memory once the job is done.
PrintMemory print_column(double height) {
    StackOptions options;
    options.mock_speed = 2000;
    options.mock_baud = 4000000;
    Stack stack(options);
    Model model;
    model.bodies.push_back(make_cylinder(Vec3{0, 0, 0}, Vec3{0, 0, height}, 12, "column"));
    stack.add_model("column.json", write_model_json(model));
    stack.start_daemon();
    json started = stack.call("job.start", {{"file", "column.json"}});
    EXPECT_TRUE(started.contains("result")) << started.dump();
    PrintMemory m;
    stack.wait_for_job([](const json& s) { return !s.value("loading", true); }, 60s);
    m.loaded_kib = peak_memory_kib(stack.daemon_pid());
    json status = stack.wait_for_job([](const json& s) {
        std::string state = s.value("state", "");
        return state == "done" || state == "failed" || state == "cancelled";
    }, 300s);
    EXPECT_EQ(status.value("state", ""), "done") << status.dump() << stack.daemon_log();
    m.peak_kib = peak_memory_kib(stack.daemon_pid());
    m.layers = status.value("total_layers", 0LL);
    m.lines = status.value("lines_acknowledged", 0LL);
    return m;
}

void report(const PrintMemory& normal, const PrintMemory& tall) {
    std::cout << "laminad peak memory: " << normal.peak_kib << " KiB (" << normal.loaded_kib << " KiB once loaded) for "
              << normal.layers << " layers (" << normal.lines << " lines), " << tall.peak_kib << " KiB ("
              << tall.loaded_kib << " KiB once loaded) for " << tall.layers << " layers (" << tall.lines << " lines)\n";
    ASSERT_EQ(tall.layers, 4 * normal.layers);
    EXPECT_GT(tall.lines, 3 * normal.lines);
}

// The patch index holds only the band near the plane and the look-ahead queue
// only its layers, so neither what loading costs nor what printing adds may
// grow with the model's height.
TEST(LookaheadMemory, APrintFourTimesTallerPeaksWithinTenPercentOfTheMemory) {
    PrintMemory normal = print_column(10);
    PrintMemory tall = print_column(40);
    report(normal, tall);
    double difference = std::abs(static_cast<double>(tall.peak_kib - normal.peak_kib)) / static_cast<double>(normal.peak_kib);
    EXPECT_LT(difference, 0.10) << "peak memory grew with the model's height: " << normal.peak_kib << " KiB → "
                                << tall.peak_kib << " KiB";
    // "Once loaded" is read when the status first says the model is loaded;
    // by then the worker may already have sliced part of the look-ahead, more
    // or less of it from run to run (29,896 and 25,976 KiB once loaded, for
    // peaks of 30,968 and 30,992 KiB), so what printing adds after that moment
    // is not compared. What loading the taller model costs is bounded instead.
    EXPECT_LT(static_cast<double>(tall.loaded_kib), 1.10 * static_cast<double>(normal.peak_kib))
        << "loading the taller model took " << tall.loaded_kib << " KiB, the whole print of the normal one "
        << normal.peak_kib << " KiB";
}

}  // namespace
}  // namespace lamina::e2e
