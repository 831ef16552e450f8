// Specification of `lamina example`: it writes exactly the committed example
// files (to stdout, or atomically to -o FILE), and an unknown name exits 2
// listing the names.
#include <gtest/gtest.h>

#include "tests/daemon/cli/support/run_lamina.hpp"

namespace lamina {
namespace {

using test::quoted;
using test::run_lamina;

std::string committed(const std::string& name) {
    return test::read_text_file(std::string(LAMINA_SOURCE_DIR) + "/examples/models/" + name +
                                ".json");
}

TEST(CommandExample, WritesTheCommittedFileToStandardOutput) {
    const test::RunResult r = run_lamina("example torus");
    EXPECT_EQ(r.exit_status, 0) << r.err;
    EXPECT_TRUE(r.out == committed("torus"))
        << "lamina example torus differs from examples/models/torus.json";
}

TEST(CommandExample, WritesEveryExampleToAFileWithDashO) {
    const test::TemporaryDirectory dir;
    for (const char* name : {"sphere", "torus", "cone", "cylinder", "box", "stepped",
                             "stepped_one_body", "two_spheres", "hollow_sphere"}) {
        const std::string path = (dir.path() / (std::string(name) + ".json")).string();
        const test::RunResult r =
            run_lamina(std::string("example ") + name + " -o " + quoted(path));
        EXPECT_EQ(r.exit_status, 0) << r.err;
        EXPECT_EQ(r.out, "");
        EXPECT_TRUE(test::read_text_file(path) == committed(name)) << name;
    }
}

TEST(CommandExample, UnknownNameExitsTwoListingTheNames) {
    const test::RunResult r = run_lamina("example teapot");
    EXPECT_EQ(r.exit_status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(
        r.err.find("unknown example 'teapot' (known: sphere, torus, cone, cylinder, box, stepped, "
                   "stepped_one_body, two_spheres, hollow_sphere)"),
        std::string::npos)
        << r.err;
}

TEST(CommandExample, MissingNameIsAUsageError) {
    const test::RunResult r = run_lamina("example");
    EXPECT_EQ(r.exit_status, 2);
    EXPECT_NE(r.err.find("usage: lamina example NAME [-o FILE]"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace lamina
