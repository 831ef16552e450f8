// Specification of how `lamina slice` and `lamina inspect` refuse model files
// that are not models (issue 7, FORMATS.md exit statuses): a truncated STEP
// file, a STEP file that holds no solid, an empty STL, STL files with NaN
// coordinates (ASCII and binary), a binary STL cut short and one with no
// facets each exit 2 with one line on stderr that names the file and says
// what is wrong with it, and nothing on stdout.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "tests/daemon/cli/support/run_lamina.hpp"

namespace lamina {
namespace {

using test::quoted;
using test::run_lamina;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::size_t line_count(const std::string& text) {
    std::size_t n = 0;
    for (char c : text) n += c == '\n' ? 1 : 0;
    return n;
}

// A binary STL: 80-byte header, facet count, then per facet a normal, three
// vertices (float32) and a 2-byte attribute.
std::string binary_stl(const std::vector<std::array<float, 9>>& facets, std::uint32_t declared) {
    std::string bytes(80, ' ');
    bytes.append(reinterpret_cast<const char*>(&declared), sizeof declared);
    for (const auto& f : facets) {
        const float normal[3] = {0, 0, 1};
        bytes.append(reinterpret_cast<const char*>(normal), sizeof normal);
        bytes.append(reinterpret_cast<const char*>(f.data()), sizeof(float) * f.size());
        bytes.append(2, '\0');
    }
    return bytes;
}

// A minimal AP214 file whose only entity is a point: valid STEP, no shape.
const char* const kStepWithOnlyAPoint =
    "ISO-10303-21;\n"
    "HEADER;\n"
    "FILE_DESCRIPTION((''),'2;1');\n"
    "FILE_NAME('point','2026-12-14',(''),(''),'','','');\n"
    "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\n"
    "ENDSEC;\n"
    "DATA;\n"
    "#1=CARTESIAN_POINT('',(1.,2.,3.));\n"
    "ENDSEC;\n"
    "END-ISO-10303-21;\n";

// Runs both commands that load a model and checks the shared contract: exit
// 2, one line naming the file, no output; `reasons` are alternatives, one of
// which the line must contain (for STEP: the importer's reason, or "STEP
// support not built" where OpenCASCADE is absent).
void expect_refused(const std::string& path, const std::string& file_name, const std::vector<std::string>& reasons) {
    for (const char* command : {"slice", "inspect"}) {
        SCOPED_TRACE(std::string(command) + " " + file_name);
        const test::RunResult r = run_lamina(std::string(command) + " " + quoted(path));
        EXPECT_EQ(r.exit_status, 2) << r.err;
        EXPECT_EQ(line_count(r.err), 1u) << r.err;
        EXPECT_TRUE(contains(r.err, file_name)) << r.err;
        bool gave_reason = false;
        for (const std::string& reason : reasons) gave_reason |= contains(r.err, reason);
        EXPECT_TRUE(gave_reason) << r.err;
        EXPECT_EQ(r.out, "");
    }
}

TEST(ModelInputErrors, TruncatedStepExitsTwoSayingTruncated) {
    test::TemporaryDirectory dir;
    const std::string whole = test::read_text_file(std::string(LAMINA_SHARED_DIR) + "/models/occt_screw.step");
    ASSERT_GT(whole.size(), 30000u);
    // Cut in the middle of the DATA section: no ENDSEC, no END-ISO-10303-21.
    const std::string path = dir.write("cut.step", whole.substr(0, whole.size() / 3));
    expect_refused(path, "cut.step", {"truncated or malformed", "STEP support not built"});
}

TEST(ModelInputErrors, StepWithNoSolidExitsTwoSayingThereIsNoShape) {
    test::TemporaryDirectory dir;
    const std::string path = dir.write("point.step", kStepWithOnlyAPoint);
    expect_refused(path, "point.step", {"no shape", "no solid", "STEP support not built"});
}

TEST(ModelInputErrors, EmptyStlExitsTwoSayingItIsEmpty) {
    test::TemporaryDirectory dir;
    const std::string path = dir.write("empty.stl", "");
    expect_refused(path, "empty.stl", {"the file is empty"});
}

TEST(ModelInputErrors, AsciiStlWithNanExitsTwoNamingTheFacet) {
    test::TemporaryDirectory dir;
    const std::string path = dir.write("nan.stl",
                                       "solid x\n"
                                       " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                                       "   vertex 0 1 0\n  endloop\n endfacet\n"
                                       " facet normal 0 0 1\n  outer loop\n   vertex 0 0 1\n   vertex 1 nan 1\n"
                                       "   vertex 0 1 1\n  endloop\n endfacet\nendsolid x\n");
    expect_refused(path, "nan.stl", {"facet 1 has a coordinate that is not a finite number"});
}

TEST(ModelInputErrors, BinaryStlWithNanExitsTwoNamingTheFacet) {
    test::TemporaryDirectory dir;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::string bytes = binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 1, 0, 0, 0, 0, nan}}, 2);
    const std::string path = dir.write("nan_binary.stl", bytes);
    expect_refused(path, "nan_binary.stl", {"facet 1 has a coordinate that is not a finite number"});
}

TEST(ModelInputErrors, BinaryStlCutShortOrWithoutFacetsExitsTwo) {
    test::TemporaryDirectory dir;
    // Declares 3 facets, holds 2: the size gives it away.
    const std::string cut = dir.write(
        "short.stl", binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 0, 1, 0, 0, 0, 1}}, 3));
    expect_refused(cut, "short.stl", {"size does not match its facet count"});
    const std::string none = dir.write("no_facets.stl", binary_stl({}, 0));
    expect_refused(none, "no_facets.stl", {"the mesh has no facets"});
}

}  // namespace
}  // namespace lamina
