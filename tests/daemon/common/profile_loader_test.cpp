// Profiles are found by name in the configuration directories (the
// environment's first), or read from a path; a missing one is named with the
// places searched and the names that exist.
#include "daemon/common/profile_loader.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/error.hpp"

namespace lamina {
namespace {

namespace fs = std::filesystem;

class ProfileLoader : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lamina_profiles_" + std::to_string(::getpid()));
        fs::create_directories(dir_ / "printers");
        fs::create_directories(dir_ / "materials");
    }
    void TearDown() override {
        ::unsetenv("LAMINA_CONFIG_DIR");
        fs::remove_all(dir_);
    }
    void write(const std::string& relative, const std::string& text) { std::ofstream(dir_ / relative) << text; }
    fs::path dir_;
};

TEST_F(ProfileLoader, DefaultsAreGenericI3AndPlaFromTheSourceTree) {
    PrintSettings s = load_print_settings("", "", {});
    EXPECT_EQ(s.printer_name, "generic-i3");
    EXPECT_EQ(s.material_name, "pla");
    EXPECT_EQ(s.bed_x_mm, 250);
}

TEST_F(ProfileLoader, ShippedProfilesLoadByNameWithOverrides) {
    PrintSettings s = load_print_settings("ender3", "petg", {{"wall_count", "4"}});
    EXPECT_EQ(s.bed_x_mm, 220);
    EXPECT_EQ(s.max_z_mm, 250);
    EXPECT_EQ(s.hotend_temp_c, 235);
    EXPECT_EQ(s.wall_count, 4);
}

TEST_F(ProfileLoader, EnvironmentDirectoryIsSearchedFirst) {
    write("printers/ender3.json", R"({"name": "my-ender", "bed_x_mm": 235, "bed_y_mm": 235, "max_z_mm": 250,
      "nozzle_diameter_mm": 0.4, "filament_diameter_mm": 1.75, "start_gcode": ["G28"], "end_gcode": ["M84"]})");
    ::setenv("LAMINA_CONFIG_DIR", dir_.c_str(), 1);
    EXPECT_EQ(profile_search_dirs().front(), dir_.string());
    PrintSettings s = load_print_settings("ender3", "pla", {});
    EXPECT_EQ(s.printer_name, "my-ender");
    EXPECT_EQ(s.bed_x_mm, 235);
}

TEST_F(ProfileLoader, PathIsReadDirectlyAndItsErrorsNameTheFile) {
    write("materials/bad.json", R"({"name": "bad", "hotend_temp_c": 999})");
    const std::string path = (dir_ / "materials" / "bad.json").string();
    try {
        load_print_settings("generic-i3", path, {});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "material profile '" + path +
                                             "': key 'hotend_temp_c': hotend_temp_c must be between 0 and 320");
    }
}

TEST_F(ProfileLoader, UnknownNameListsWhereItLookedAndWhatExists) {
    try {
        load_print_settings("prusa-mk9", "", {});
        FAIL();
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("printer profile 'prusa-mk9' not found (searched "), std::string::npos) << message;
        EXPECT_NE(message.find("known printers: ender3, generic-i3"), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace lamina
