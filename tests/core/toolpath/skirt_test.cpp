// Skirt and brim loops around the first layer.
#include "core/toolpath/skirt.hpp"

#include <gtest/gtest.h>

#include "tests/core/toolpath/support/shapes.hpp"

namespace lamina::toolpath {
namespace {

TEST(Skirt, LoopsSurroundThePartAtTheSkirtDistance) {
    ToolpathSettings s;
    s.line_width_mm = 0.4;
    s.skirt_loops = 2;
    s.skirt_distance_mm = 3;
    Region frame{testing::rectangle_ring({0, 0}, {10, 10}), {testing::rectangle_ring({4, 4}, {6, 6}, true)}, false};
    auto loops = adhesion_loops({frame}, s);
    ASSERT_EQ(loops.size(), 2u);  // the hole gets no skirt
    const double expected[] = {3.6, 3.2};  // outermost first
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(loops[i].role, PathRole::skirt);
        auto [lo, hi] = testing::ring_bounds(loops[i].points);
        EXPECT_NEAR(lo.x, -expected[i], 1e-4);
        EXPECT_NEAR(lo.y, -expected[i], 1e-4);
        EXPECT_NEAR(hi.x, 10 + expected[i], 1e-4);
        EXPECT_NEAR(hi.y, 10 + expected[i], 1e-4);
    }
    EXPECT_NEAR(adhesion_margin_mm(s), 3 + 0.8, 1e-9);
}

TEST(Skirt, BrimStartsAtThePartAndCoversItsWidth) {
    ToolpathSettings s;
    s.line_width_mm = 0.5;
    s.brim_width_mm = 2;
    auto loops = adhesion_loops({testing::rectangle({0, 0}, {10, 10})}, s);
    ASSERT_EQ(loops.size(), 4u);
    auto [lo, hi] = testing::ring_bounds(loops.back().points);  // the innermost loop
    EXPECT_NEAR(lo.x, -0.25, 1e-4);
    EXPECT_NEAR(hi.y, 10.25, 1e-4);
    EXPECT_NEAR(adhesion_margin_mm(s), 2, 1e-9);
}

TEST(Skirt, NothingAroundAnEmptyFirstLayer) {
    EXPECT_TRUE(adhesion_loops({}, ToolpathSettings{}).empty());
}

}  // namespace
}  // namespace lamina::toolpath
