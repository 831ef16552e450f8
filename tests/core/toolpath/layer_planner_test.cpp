// One layer's toolpath: what is printed, in which order.
#include "core/toolpath/layer_planner.hpp"

#include <gtest/gtest.h>

#include "tests/core/toolpath/support/shapes.hpp"

namespace lamina::toolpath {
namespace {

TEST(LayerPlanner, LayerWithoutAreaHasNothingToPrint) {
    Vec2 position{};
    EXPECT_TRUE(plan_layer(0, {}, {}, ToolpathSettings{}, position).paths.empty());
    EXPECT_TRUE(plan_layer(7, {}, {}, ToolpathSettings{}, position).paths.empty());
}

TEST(LayerPlanner, FirstLayerStartsWithTheSkirtThenWallsThenSolidFill) {
    Vec2 position{};
    ToolpathSettings s;
    LayerToolpath layer = plan_layer(0, {testing::rectangle({0, 0}, {20, 20})}, {}, s, position);
    ASSERT_FALSE(layer.paths.empty());
    std::vector<PathRole> roles;
    for (const ExtrusionPath& p : layer.paths) {
        if (roles.empty() || roles.back() != p.role) roles.push_back(p.role);
    }
    EXPECT_EQ(roles, (std::vector<PathRole>{PathRole::skirt, PathRole::inner_wall, PathRole::outer_wall, PathRole::skin}));
}

TEST(LayerPlanner, EachIslandIsFinishedBeforeTheNext) {
    Vec2 position{-50, 0};
    ToolpathSettings s;
    Regions sq{testing::rectangle({0, 0}, {10, 10})};
    SkinWindow window{{&sq}, {&sq}};
    LayerToolpath layer = plan_layer(
        3, {testing::rectangle({0, 0}, {10, 10}), testing::rectangle({30, 0}, {40, 10})}, window, s, position);
    bool in_second = false;
    for (const ExtrusionPath& p : layer.paths) {
        bool second = p.points.front().x > 20;
        EXPECT_FALSE(in_second && !second) << "went back to the first island";
        in_second = in_second || second;
    }
    EXPECT_TRUE(in_second);
}

TEST(LayerPlanner, SparseInfillAlternatesItsAngleLayerByLayer) {
    ToolpathSettings s;
    s.infill_density = 0.2;
    Regions sq{testing::rectangle({0, 0}, {30, 30})};
    SkinWindow window{{&sq, &sq, &sq, &sq}, {&sq, &sq, &sq, &sq}};
    auto direction = [&](int index) {
        Vec2 position{};
        for (const ExtrusionPath& p : plan_layer(index, sq, window, s, position).paths) {
            if (p.role == PathRole::infill) return p.points.back() - p.points.front();
        }
        return Vec2{};
    };
    Vec2 even = direction(4), odd = direction(5);
    EXPECT_GT(norm(even), 0);
    EXPECT_NEAR(dot(even, odd), 0, 1e-6 * norm(even) * norm(odd));
}

}  // namespace
}  // namespace lamina::toolpath
