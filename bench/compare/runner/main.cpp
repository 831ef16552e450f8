// bench_compare: slices every example model with the tessellation baseline
// and the point-based slicer at the touch heights and ordinary heights,
// scores each layer against the exact analytic section, and writes
// docs/comparison.md with its SVG plots and pictures (issue 8). Single
// threaded: the timings are of one core.
//
//   bench_compare --markdown FILE --svg-dir DIR --svg-link REL [--models a,b]
//                 [--chord 0.5,0.1] [--tau 0.05,0.02] [--full] [--command TEXT]
//                 [--work-dir DIR] [--quiet]
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/compare/lib/comparison_run.hpp"
#include "bench/compare/runner/external_slicers.hpp"
#include "bench/compare/runner/report.hpp"

namespace {

using namespace lamina::compare;

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ',')) if (!item.empty()) out.push_back(item);
    return out;
}

std::vector<double> numbers(const std::string& s, const std::string& option) {
    std::vector<double> out;
    for (const std::string& item : split(s)) {
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != item.size() || !(v > 0)) throw std::invalid_argument(option + ": not a positive number: " + item);
        out.push_back(v);
    }
    return out;
}

std::string machine_description() {
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line, model = "unknown CPU";
    while (std::getline(cpuinfo, line))
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    std::ifstream loadavg("/proc/loadavg");
    double l1 = 0, l5 = 0;
    loadavg >> l1 >> l5;
    char b[256];
    std::snprintf(b, sizeof b, "%u cores (nproc), %s; load average %.1f (1 min) / %.1f (5 min) at the start — the machine was shared",
                  std::thread::hardware_concurrency(), model.c_str(), l1, l5);
    return b;
}

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    char b[64];
    std::strftime(b, sizeof b, "%Y-%m-%d %H:%M:%S", std::gmtime(&now));
    return b;
}

int run(int argc, char** argv) {
    Plan plan;
    plan.models = {"sphere", "torus", "cone", "cylinder", "box", "stepped", "two_spheres", "hollow_sphere"};
    std::string markdown, svg_dir, svg_link = "comparison", work_dir = "/tmp/lamina_compare", command;
    bool verbose = true;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
            return argv[++i];
        };
        if (a == "--markdown") markdown = value();
        else if (a == "--svg-dir") svg_dir = value();
        else if (a == "--svg-link") svg_link = value();
        else if (a == "--work-dir") work_dir = value();
        else if (a == "--models") plan.models = split(value());
        else if (a == "--chord") plan.chord_tolerances = numbers(value(), a);
        else if (a == "--tau") plan.point_tolerances = numbers(value(), a);
        else if (a == "--command") command = value();
        else if (a == "--full") plan.full = true;
        else if (a == "--quiet") verbose = false;
        else throw std::invalid_argument("unknown option " + a);
    }
    if (markdown.empty() || svg_dir.empty()) throw std::invalid_argument("--markdown and --svg-dir are required");
    for (const std::string& m : plan.models)
        if (!oracle_solid(m)) throw std::invalid_argument("model '" + m + "' has no exact oracle");
    RunContext context;
    context.command = command.empty() ? std::string(argv[0]) : command;
    context.date_utc = utc_now();
    context.machine = machine_description();
    const auto t0 = std::chrono::steady_clock::now();
    const RunResult result = run_comparison(plan, verbose);
    context.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    context.external_slicers = run_external_slicers(plan.models, work_dir);
    write_report(result, plan, context, markdown, svg_dir, svg_link);
    std::size_t point_errors = 0;
    for (const Row& r : result.rows)
        if (r.method == Method::point_based && !r.topology_errors.empty()) ++point_errors;
    std::fprintf(stderr, "wrote %s (%zu rows, %.1f s; point-based layers with topology errors: %zu)\n",
                 markdown.c_str(), result.rows.size(), context.total_seconds, point_errors);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "bench_compare: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_compare: %s\n", e.what());
        return 1;
    }
}
