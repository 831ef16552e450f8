// Timing external slicers on STL files of the example models (see external_slicers.hpp).
#include "bench/compare/runner/external_slicers.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/mesh/tessellation.hpp"
#include "core/model/examples.hpp"

namespace lamina::compare {
namespace {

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

void write_binary_stl(const std::string& path, const Tessellation& mesh) {
    std::ofstream out(path, std::ios::binary);
    char header[80] = "lamina comparison: tessellation t=0.1 mm";
    out.write(header, 80);
    const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const Triangle& t : mesh.triangles) {
        const Vec3 n = cross(t.b - t.a, t.c - t.a);
        const double len = norm(n) > 0 ? norm(n) : 1;
        for (double v : {n.x / len, n.y / len, n.z / len, t.a.x, t.a.y, t.a.z, t.b.x, t.b.y, t.b.z, t.c.x, t.c.y, t.c.z})
            put_float(out, v);
        out.write("\0\0", 2);
    }
}

// Runs `command`, returning the wall time in seconds (negative if it failed).
double timed(const std::string& command) {
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = std::system(command.c_str());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rc == 0 ? s : -s;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace

std::string run_external_slicers(const std::vector<std::string>& models, const std::string& work_dir) {
    const std::string prusa = find_on_path("prusa-slicer");
    const std::string cura = find_on_path("CuraEngine");
    const std::string cura_definition = "/usr/share/cura/resources/definitions/fdmprinter.def.json";
    std::ostringstream md;
    md << "- prusa-slicer: " << (prusa.empty() ? "not installed — skipped" : "found at " + prusa) << "\n";
    md << "- CuraEngine: " << (cura.empty() ? "not installed — skipped" : "found at " + cura) << "\n";
    const bool cura_usable = !cura.empty() && std::filesystem::exists(cura_definition);
    if (!cura.empty() && !cura_usable) md << "  (not run: its printer definition " << cura_definition << " is missing)\n";
    if (prusa.empty() && !cura_usable) return md.str();
    std::filesystem::create_directories(work_dir);
    md << "\nWhole-process times (s) on STL files of the tessellation at t=0.1 mm, layer height 0.2 mm "
          "(negative: the program failed):\n\n| model | triangles |"
       << (prusa.empty() ? "" : " prusa-slicer |") << (cura_usable ? " CuraEngine |" : "") << "\n|---|---|"
       << (prusa.empty() ? "" : "---|") << (cura_usable ? "---|" : "") << "\n";
    for (const std::string& name : models) {
        const Tessellation mesh = tessellate(example_model(name), 0.1);
        const std::string stl = work_dir + "/" + name + ".stl", gcode = work_dir + "/" + name + ".gcode";
        write_binary_stl(stl, mesh);
        md << "| " << name << " | " << mesh.triangles.size() << " |";
        char b[32];
        if (!prusa.empty()) {
            std::snprintf(b, sizeof b, "%.2f", timed(quoted(prusa) + " --export-gcode --layer-height 0.2 --output " +
                                                     quoted(gcode) + " " + quoted(stl) + " >/dev/null 2>&1"));
            md << " " << b << " |";
        }
        if (cura_usable) {
            std::snprintf(b, sizeof b, "%.2f", timed(quoted(cura) + " slice -j " + quoted(cura_definition) + " -l " +
                                                     quoted(stl) + " -o " + quoted(gcode) + " >/dev/null 2>&1"));
            md << " " << b << " |";
        }
        md << "\n";
    }
    return md.str();
}

}  // namespace lamina::compare
