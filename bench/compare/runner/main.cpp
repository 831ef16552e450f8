// bench_compare: slices every example model and every shared STEP model with
// the tessellation baseline and the point-based slicer at the touch heights
// and ordinary heights, scores each layer against the exact section (the
// analytic oracle, or OpenCASCADE's section for STEP models), runs
// PrusaSlicer and CuraEngine on the same STL files where installed, and
// writes docs/comparison.md with its SVG plots and pictures (issue 8).
// Models run on `--jobs` worker threads (all STEP models on one of them:
// OpenCASCADE is used from one thread); every per-layer time is the CPU
// time of the thread that sliced it.
//
//   bench_compare --markdown FILE --svg-dir DIR --svg-link REL [--models a,b]
//                 [--chord 0.5,0.1] [--tau 0.05,0.02] [--step-dir DIR]
//                 [--jobs N] [--no-external] [--command TEXT] [--work-dir DIR] [--quiet]
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/compare/lib/comparison_run.hpp"
#include "bench/compare/runner/external_slicers.hpp"
#include "bench/compare/runner/report.hpp"
#include "core/model/examples.hpp"
#ifdef LAMINA_COMPARE_WITH_CAD
#include "bench/compare/cad/cad_run.hpp"
#endif

namespace {

using namespace lamina::compare;

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ',')) if (!item.empty()) out.push_back(item);
    return out;
}

double positive_number(const std::string& item, const std::string& option) {
    std::size_t used = 0;
    double v = 0;
    try {
        v = std::stod(item, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != item.size() || !(v > 0)) throw std::invalid_argument(option + ": not a positive number: " + item);
    return v;
}

std::vector<double> numbers(const std::string& s, const std::string& option) {
    std::vector<double> out;
    for (const std::string& item : split(s)) out.push_back(positive_number(item, option));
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

std::string load_average() {
    std::ifstream loadavg("/proc/loadavg");
    double l1 = 0, l5 = 0;
    loadavg >> l1 >> l5;
    char b[64];
    std::snprintf(b, sizeof b, "%.1f (1 min) / %.1f (5 min)", l1, l5);
    return b;
}

double cpu_seconds(int who) {
    rusage usage{};
    getrusage(who, &usage);
    auto s = [](timeval t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
    return s(usage.ru_utime) + s(usage.ru_stime);
}

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    char b[64];
    std::strftime(b, sizeof b, "%Y-%m-%d %H:%M:%S", std::gmtime(&now));
    return b;
}

struct Options {
    Plan plan;
    std::vector<std::string> only;  // --models: example names and STEP file names
    std::string markdown, svg_dir, svg_link = "comparison", work_dir = "/tmp/lamina_compare", command, step_dir;
    bool verbose = true, external = true;
    int jobs = 2;
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
            return argv[++i];
        };
        if (a == "--markdown") o.markdown = value();
        else if (a == "--svg-dir") o.svg_dir = value();
        else if (a == "--svg-link") o.svg_link = value();
        else if (a == "--work-dir") o.work_dir = value();
        else if (a == "--models") o.only = split(value());
        else if (a == "--chord") o.plan.chord_tolerances = numbers(value(), a);
        else if (a == "--tau") o.plan.point_tolerances = numbers(value(), a);
        else if (a == "--step-dir") o.step_dir = value();
        else if (a == "--jobs") o.jobs = static_cast<int>(positive_number(value(), a));
        else if (a == "--no-external") o.external = false;
        else if (a == "--command") o.command = value();
        else if (a == "--quiet") o.verbose = false;
        else throw std::invalid_argument("unknown option " + a);
    }
    if (o.markdown.empty() || o.svg_dir.empty()) throw std::invalid_argument("--markdown and --svg-dir are required");
    return o;
}

bool wanted(const Options& o, const std::string& name) {
    return o.only.empty() || std::find(o.only.begin(), o.only.end(), name) != o.only.end();
}

// Runs the tasks on `jobs` threads; the results keep the tasks' order.
std::vector<RunResult> run_tasks(const std::vector<std::function<RunResult()>>& tasks, int jobs) {
    std::vector<RunResult> results(tasks.size());
    std::vector<std::exception_ptr> errors(tasks.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t k = next++; k < tasks.size(); k = next++) {
            try {
                results[k] = tasks[k]();
            } catch (...) {
                errors[k] = std::current_exception();
            }
        }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
    return results;
}

// The largest entries of where the time went (per model × stage × method × tolerance), for profiling.
void print_largest_costs(const RunResult& result, std::size_t how_many) {
    std::vector<Cost> costs = result.costs;
    for (const ExternalRun& e : result.external)
        costs.push_back({e.model, std::string(method_name(e.method)) + " process", e.method, e.tolerance, 1e3 * e.cpu_s});
    std::sort(costs.begin(), costs.end(), [](const Cost& a, const Cost& b) { return a.cpu_ms > b.cpu_ms; });
    std::fprintf(stderr, "largest CPU costs:\n");
    for (std::size_t k = 0; k < std::min(how_many, costs.size()); ++k)
        std::fprintf(stderr, "  %8.2f s  %s %s %s %g\n", costs[k].cpu_ms / 1e3, costs[k].model.c_str(),
                     costs[k].stage.c_str(), method_name(costs[k].method), costs[k].tolerance);
}

int run(int argc, char** argv) {
    Options o = parse(argc, argv);
    RunContext context;
    context.command = o.command.empty() ? std::string(argv[0]) : o.command;
    context.date_utc = utc_now();
    context.machine = machine_description();
    context.jobs = o.jobs;
    for (const char* m : {"sphere", "torus", "cone", "cylinder", "box", "stepped", "two_spheres", "hollow_sphere"})
        if (wanted(o, m)) o.plan.models.push_back(m);
    for (const std::string& m : o.only)
        if (oracle_solid(m) && std::find(o.plan.models.begin(), o.plan.models.end(), m) == o.plan.models.end())
            o.plan.models.push_back(m);
    context.example_models = o.plan.models;
    const ExternalSlicers found = find_external_slicers(o.work_dir);
    context.external_slicers = describe(found);
    context.external_settings = external_settings_description();
    if (o.external) o.plan.external = external_slicer_hook(found);
    else context.external_slicers += "- not run (--no-external)\n";

    std::vector<std::function<RunResult()>> tasks;
    std::mutex failures_mutex;
#ifdef LAMINA_COMPARE_WITH_CAD
    std::vector<CadModelFile> step_files;
    if (!o.step_dir.empty())
        for (const CadModelFile& file : shared_step_models(o.step_dir))
            if (wanted(o, file.name)) step_files.push_back(file), context.step_models.push_back(file.name);
    context.step_note = o.step_dir.empty()
        ? "No STEP models in this run (no --step-dir)."
        : "From " + o.step_dir + ": every *.step and *.stp file. The IGES files there (occt_hammer.iges, "
          "occt_bearing.iges) are left out: they are surface models without a solid (no exact regions to compare "
          "with), the bearing's declared units make it 0.1 mm wide, and importing the hammer alone took over 200 s "
          "and 3.6 GB here.";
    if (!step_files.empty())  // first: the longest task
        tasks.push_back([&] {
            RunResult all;
            std::vector<std::string> failures;
            for (const CadModelFile& file : step_files) all.append(run_cad_model(o.plan, file, o.verbose, failures));
            const std::lock_guard<std::mutex> lock(failures_mutex);
            context.failures.insert(context.failures.end(), failures.begin(), failures.end());
            return all;
        });
#else
    context.step_note = "No STEP models in this run: this build has no OpenCASCADE (the STEP importer is not built).";
#endif
    for (const std::string& name : o.plan.models) tasks.push_back([&o, name] { return run_model(o.plan, name, o.verbose); });
    for (const std::string& m : o.only)
        if (!oracle_solid(m) && std::find(context.step_models.begin(), context.step_models.end(), m) == context.step_models.end())
            throw std::invalid_argument("model '" + m + "' is neither an example model nor a STEP file of --step-dir");

    const auto t0 = std::chrono::steady_clock::now();
    RunResult result;
    for (RunResult& r : run_tasks(tasks, o.jobs)) result.append(std::move(r));
    context.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    context.cpu_seconds = cpu_seconds(RUSAGE_SELF);
    context.child_cpu_seconds = cpu_seconds(RUSAGE_CHILDREN);
    context.load_at_end = load_average();
    write_report(result, o.plan, context, o.markdown, o.svg_dir, o.svg_link);
    print_largest_costs(result, 20);
    std::size_t point_errors = 0;
    for (const Row& r : result.rows)
        if (r.method == Method::point_based && !r.topology_errors.empty()) ++point_errors;
    std::fprintf(stderr, "wrote %s (%zu rows, %.1f s; point-based layers with topology errors: %zu)\n",
                 o.markdown.c_str(), result.rows.size(), context.total_seconds, point_errors);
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
