// Specification of load_model_file for the native format: .json files load
// through the lamina-nurbs reader (its messages keep the path), inside-out
// bodies are turned outward with a warning, unknown file types are refused
// naming the known ones. (STEP/IGES/STL import is tested
// with the importers.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "daemon/common/model_loader.hpp"

namespace lamina {
namespace {

class ModelLoader : public ::testing::Test {
  protected:
    void SetUp() override {
        directory_ = std::filesystem::temp_directory_path() /
                     ("lamina_model_loader_" +
                      std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(directory_);
    }
    void TearDown() override { std::filesystem::remove_all(directory_); }

    std::string write(const std::string& name, const std::string& text) {
        const std::string path = (directory_ / name).string();
        std::ofstream(path) << text;
        return path;
    }

    static std::string error_of(const std::string& path) {
        try {
            load_model_file(path);
        } catch (const InputError& e) {
            return e.what();
        }
        return "(loaded)";
    }

    std::filesystem::path directory_;
};

TEST_F(ModelLoader, LoadsTheCommittedExampleJson) {
    const Model model =
        load_model_file(std::string(LAMINA_SOURCE_DIR) + "/examples/models/two_spheres.json");
    ASSERT_EQ(model.bodies.size(), 2u);
    EXPECT_EQ(model.bodies[1].name, "right");
}

// ../shared/models/torus.json says "reversed": false, but its Su × Sv points
// into the tube: loaded, it is turned outward and the user is told.
TEST_F(ModelLoader, AnInsideOutJsonBodyIsTurnedOutwardWithAWarning) {
    std::vector<std::string> warnings;
    const Model model = load_model_file(std::string(LAMINA_SHARED_DIR) + "/models/torus.json", &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("'torus' is inside out"), std::string::npos) << warnings[0];
    EXPECT_TRUE(model.bodies.at(0).faces.at(0).reversed);
    warnings.clear();
    load_model_file(std::string(LAMINA_SOURCE_DIR) + "/examples/models/torus.json", &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
}

TEST_F(ModelLoader, ExtensionIsCaseInsensitive) {
    const std::string text =
        "{\"format\": \"lamina-nurbs\", \"version\": 1, \"units\": \"mm\", \"bodies\": []}";
    const std::string path = write("part.JSON", text);
    EXPECT_NE(error_of(path).find(path + ": bodies: is empty"), std::string::npos)
        << error_of(path);
}

TEST_F(ModelLoader, ReaderErrorsStartWithThePath) {
    const std::string path = write("broken.json", "{\"format\": \"lamina-nurbs\", \"version\": 1,");
    EXPECT_EQ(error_of(path).rfind(path + ": not valid JSON (the file is truncated)", 0), 0u)
        << error_of(path);
}

TEST_F(ModelLoader, MissingFileNamesThePathAndReason) {
    const std::string path = (directory_ / "absent.json").string();
    EXPECT_EQ(error_of(path), "cannot read '" + path + "': No such file or directory");
}

#ifndef LAMINA_HAVE_CAD_IMPORT
TEST_F(ModelLoader, StepAndIgesSayTheImporterIsNotBuilt) {
    for (const char* name : {"part.step", "part.stp", "part.iges", "part.IGS"}) {
        const std::string path = write(name, "ISO-10303-21;");
        EXPECT_EQ(error_of(path).rfind(path + ": STEP support not built", 0), 0u) << error_of(path);
    }
}
#endif

TEST_F(ModelLoader, KnowsWhichFilesAreModels) {
    for (const char* name : {"a.json", "b.STEP", "c.stp", "d.iges", "e.igs", "f.stl"})
        EXPECT_TRUE(is_model_file(name)) << name;
    for (const char* name : {"a.gcode", "b.obj", "json", "c.json.bak"})
        EXPECT_FALSE(is_model_file(name)) << name;
}

TEST_F(ModelLoader, UnknownExtensionListsTheKnownOnes) {
    const std::string path = write("part.obj", "v 0 0 0\n");
    EXPECT_NE(error_of(path).find("unknown model file type '.obj' (expected .json"),
              std::string::npos)
        << error_of(path);
}

}  // namespace
}  // namespace lamina
