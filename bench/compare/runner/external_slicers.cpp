// Running PrusaSlicer and CuraEngine on STL files of the tessellation (see external_slicers.hpp).
#include "bench/compare/runner/external_slicers.hpp"

#include <fcntl.h>
#include <sched.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/compare/lib/gcode_walls.hpp"
#include "core/geometry/box.hpp"

extern char** environ;

namespace lamina::compare {
namespace {

constexpr double kLayerHeight = 0.2;    // first layer too
constexpr double kHalfLineWidth = 0.2;  // 0.4 mm walls: the outer wall's centre is 0.2 mm inside
constexpr int kMaxScoredLayers = 12;    // per run, evenly spread (the first layer is never scored)

std::string find_on_path(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        const std::filesystem::path candidate = std::filesystem::path(dir) / program;
        if (!dir.empty() && std::filesystem::exists(candidate)) return candidate.string();
    }
    return {};
}

void put_float(std::ofstream& out, double v) {
    const float x = static_cast<float>(v);
    char b[4];
    std::memcpy(b, &x, 4);
    out.write(b, 4);
}

void write_binary_stl(const std::string& path, const std::vector<Triangle>& mesh) {
    std::ofstream out(path, std::ios::binary);
    char header[80] = "lamina comparison: tessellation";
    out.write(header, 80);
    const auto count = static_cast<std::uint32_t>(mesh.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const Triangle& t : mesh) {
        const Vec3 n = cross(t.b - t.a, t.c - t.a);
        const double len = norm(n) > 0 ? norm(n) : 1;
        for (double v : {n.x / len, n.y / len, n.z / len, t.a.x, t.a.y, t.a.z, t.b.x, t.b.y, t.b.z, t.c.x, t.c.y, t.c.z})
            put_float(out, v);
        out.write("\0\0", 2);
    }
    if (!out) throw std::runtime_error("cannot write " + path);
}

struct ProcessTime {
    int exit_code = -1;
    double wall_s = 0, cpu_s = 0;
};

// Runs the program with its output sent to /dev/null, on one CPU (the one
// this thread is on: a child inherits the affinity of the thread that
// spawns it, and PrusaSlicer's thread pool sizes itself by it); the CPU time
// is the child's own (user + system), from wait4.
ProcessTime run_process(const std::vector<std::string>& argv) {
    cpu_set_t before, one;
    const int cpu = sched_getcpu();
    const bool pinned = cpu >= 0 && sched_getaffinity(0, sizeof before, &before) == 0;
    if (pinned) {
        CPU_ZERO(&one);
        CPU_SET(static_cast<std::size_t>(cpu), &one);
        sched_setaffinity(0, sizeof one, &one);
    }
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    ProcessTime out;
    const auto t0 = std::chrono::steady_clock::now();
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (pinned) sched_setaffinity(0, sizeof before, &before);
    if (rc != 0) return out;
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid) return out;
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    auto seconds = [](timeval t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
    out.cpu_s = seconds(usage.ru_utime) + seconds(usage.ru_stime);
    out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    return out;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> prusa_command(const std::string& program, const std::string& stl, const std::string& gcode) {
    return {program, "--export-gcode", "--layer-height", "0.2", "--first-layer-height", "0.2", "--perimeters", "1",
            "--fill-density", "0", "--top-solid-layers", "0", "--bottom-solid-layers", "0", "--skirts", "0",
            "--extrusion-width", "0.4", "--first-layer-extrusion-width", "0.4",
            "--external-perimeter-extrusion-width", "0.4", "--bed-shape", "0x0,400x0,400x400,0x400",
            "--max-print-height", "400", "--center", "200,200", "--output", gcode, stl};
}

std::vector<std::string> cura_command(const std::string& program, const std::string& definition,
                                      const std::string& stl, const std::string& gcode) {
    std::vector<std::string> cmd{program, "slice", "-m1", "-j", definition};
    for (const char* s : {"layer_height=0.2", "layer_height_0=0.2", "line_width=0.4", "wall_line_width_0=0.4",
                          "wall_line_count=1", "infill_sparse_density=0", "top_layers=0", "bottom_layers=0",
                          "adhesion_type=none", "support_enable=false", "machine_width=400", "machine_depth=400",
                          "machine_height=400", "machine_center_is_zero=true", "center_object=true"}) {
        cmd.push_back("-s");
        cmd.push_back(s);
    }
    for (const std::string& s : {std::string("-l"), stl, std::string("-o"), gcode}) cmd.push_back(s);
    return cmd;
}

struct MeshFrame {
    Vec2 centre;  // of the xy bounding box
    double zmin = 0;
};

MeshFrame frame_of(const std::vector<Triangle>& mesh) {
    Box3 b;
    for (const Triangle& t : mesh) b.add(t.a), b.add(t.b), b.add(t.c);
    return {{(b.min.x + b.max.x) / 2, (b.min.y + b.max.y) / 2}, b.min.z};
}

void run_one(Method method, const ExternalSlicers& found, const std::string& model, double chord,
             const std::vector<Triangle>& mesh, const std::string& stl, const LayerScorer& score, RunResult& out) {
    const bool prusa = method == Method::prusa_slicer;
    char tag[64];
    std::snprintf(tag, sizeof tag, "_t%g_%s.gcode", chord, prusa ? "prusa" : "cura");
    const std::string gcode = found.work_dir + "/" + model + tag;
    std::filesystem::remove(gcode);
    ExternalRun run{model, method, chord, mesh.size(), false, "", 0, 0, 0, 0};
    const ProcessTime p = run_process(prusa ? prusa_command(found.prusa, stl, gcode)
                                            : cura_command(found.cura, found.cura_definition, stl, gcode));
    run.wall_s = p.wall_s, run.cpu_s = p.cpu_s;
    if (p.exit_code != 0 || !std::filesystem::exists(gcode)) {
        run.failure = p.exit_code < 0 ? "could not be started" : "exit code " + std::to_string(p.exit_code);
        out.external.push_back(run);
        return;
    }
    const std::vector<WallLayer> walls = read_outer_walls(read_text(gcode), prusa ? std::vector<std::string>{"External perimeter", "Overhang perimeter"}
                                                                           : std::vector<std::string>{"WALL-OUTER"});
    run.ok = true;
    run.layers = static_cast<int>(walls.size());
    const MeshFrame frame = frame_of(mesh);
    // PrusaSlicer centres the model's box on (200, 200), CuraEngine on (0, 0);
    // both put its bottom on the bed and slice in the middle of each layer.
    const Vec2 shift = prusa ? frame.centre - Vec2{200, 200} : frame.centre;
    const std::size_t scorable = walls.size() > 1 ? walls.size() - 1 : 0;
    const std::size_t step = std::max<std::size_t>(1, (scorable + kMaxScoredLayers - 1) / kMaxScoredLayers);
    const double ms_per_layer = walls.empty() ? 0 : 1e3 * p.cpu_s / static_cast<double>(walls.size());
    for (std::size_t k = 1; k < walls.size(); k += step) {
        const double z = frame.zmin + walls[k].print_z - kLayerHeight / 2;
        const Layer layer = contour_from_walls(walls[k], kHalfLineWidth, shift, z);
        const LayerScore s = score(layer, chord);
        Row row;
        row.model = model;
        row.method = method;
        row.tolerance = chord;
        row.z = z;
        row.kind = HeightKind::slicer_layer;
        row.topology_errors = s.topology_errors;
        row.hausdorff = s.hausdorff;
        row.area_error = s.area_error;
        row.exact_area = s.exact_area;
        row.layer_ms = ms_per_layer;
        out.rows.push_back(std::move(row));
        ++run.scored_layers;
    }
    out.external.push_back(run);
}

}  // namespace

ExternalSlicers find_external_slicers(const std::string& work_dir) {
    ExternalSlicers found;
    found.prusa = find_on_path("prusa-slicer");
    found.cura = find_on_path("CuraEngine");
    const char* resources = std::getenv("CURA_RESOURCES");
    for (const std::string& dir : {std::string(resources ? resources : ""), std::string("/usr/share/cura/resources")}) {
        const std::string candidate = dir + "/definitions/fdmprinter.def.json";
        if (!dir.empty() && std::filesystem::exists(candidate)) {
            found.cura_definition = candidate;
            break;
        }
    }
    found.work_dir = work_dir;
    return found;
}

std::string describe(const ExternalSlicers& found) {
    std::string md = "- prusa-slicer: " + (found.prusa.empty() ? std::string("not installed — skipped") : "present (" + found.prusa + ")") + "\n";
    md += "- CuraEngine: ";
    if (found.cura.empty()) md += "not installed — skipped\n";
    else if (found.cura_definition.empty())
        md += "present (" + found.cura + ") but skipped: Cura's fdmprinter.def.json (package `cura`, or $CURA_RESOURCES) is missing\n";
    else md += "present (" + found.cura + ", definitions " + found.cura_definition + ")\n";
    return md;
}

std::string external_settings_description() {
    return "one thread (CuraEngine -m1; PrusaSlicer started on one CPU, so its thread pool has one worker), "
           "layer height 0.2 mm (first layer too), one outer wall of 0.4 mm, no infill, no top/bottom skins, "
           "no skirt/brim/support, 400 mm bed; everything else at the program's defaults";
}

MeshHook external_slicer_hook(const ExternalSlicers& found) {
    if (!found.any()) return {};
    return [found](const std::string& model, double chord, const std::vector<Triangle>& mesh, const LayerScorer& score,
                   RunResult& out) {
        std::filesystem::create_directories(found.work_dir);
        char name[64];
        std::snprintf(name, sizeof name, "_t%g.stl", chord);
        const std::string stl = found.work_dir + "/" + model + name;
        write_binary_stl(stl, mesh);
        if (!found.prusa.empty()) run_one(Method::prusa_slicer, found, model, chord, mesh, stl, score, out);
        if (!found.cura.empty() && !found.cura_definition.empty())
            run_one(Method::cura_engine, found, model, chord, mesh, stl, score, out);
    };
}

}  // namespace lamina::compare
