// The model goes in the middle of the bed, on it; what does not fit is
// refused with its bounds and the volume.
#include "core/gcode/placement.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace lamina {
namespace {

PrintSettings bed_250_210() {
    PrintSettings s;
    s.printer_name = "generic-i3";
    s.bed_x_mm = 250;
    s.bed_y_mm = 210;
    s.max_z_mm = 210;
    return s;
}

TEST(Placement, ModelIsCentredOnTheBed) {
    Placement p = place_on_bed({{10, -5, 3}, {50, 25, 23}}, bed_250_210());
    EXPECT_DOUBLE_EQ(p.offset_xy.x, 125 - 30);
    EXPECT_DOUBLE_EQ(p.offset_xy.y, 105 - 10);
    EXPECT_DOUBLE_EQ(p.model_zmin, 3);
    EXPECT_EQ(p.layer_count, 100);
}

TEST(Placement, TooLargeModelIsRefusedWithBoundsAndVolume) {
    try {
        place_on_bed({{0, 0, 0}, {260, 30, 20}}, bed_250_210());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "model does not fit printer 'generic-i3': model bounds 260 x 30 x 20 mm "
                               "(printed height 20 mm), build volume 250 x 210 x 210 mm");
    }
}

TEST(Placement, TooTallModelIsRefused) {
    EXPECT_THROW(place_on_bed({{0, 0, 0}, {10, 10, 210.1}}, bed_250_210()), InputError);
    EXPECT_NO_THROW(place_on_bed({{0, 0, 0}, {10, 10, 210}}, bed_250_210()));
}

TEST(Placement, SkirtMustFitToo) {
    PrintSettings s = bed_250_210();
    s.skirt_loops = 2;
    s.skirt_distance_mm = 5;
    EXPECT_THROW(place_on_bed({{0, 0, 0}, {245, 30, 20}}, s), InputError);
    s.skirt_loops = 0;
    EXPECT_NO_THROW(place_on_bed({{0, 0, 0}, {245, 30, 20}}, s));
}

// occt_bearing.iges is 0.10 x 0.12 x 0.031 mm: no layer of 0.2 mm cuts it.
TEST(Placement, ModelThinnerThanHalfALayerIsRefusedWithItsHeight) {
    try {
        place_on_bed({{0, 0, 0}, {0.1, 0.12, 0.0313}}, bed_250_210());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "model is 0.0313 mm tall, less than half a layer (0.2 mm): no layer would cut it "
                               "(model bounds 0.1 x 0.12 x 0.03 mm; is it drawn in other units?)");
    }
    EXPECT_EQ(place_on_bed({{0, 0, 0}, {10, 10, 0.1}}, bed_250_210()).layer_count, 1);
}

TEST(Placement, EmptyModelIsRefused) { EXPECT_THROW(place_on_bed(Box3{}, bed_250_210()), InputError); }

}  // namespace
}  // namespace lamina
