// Solid skins from the window of neighbouring layers.
#include "core/toolpath/skin.hpp"

#include <gtest/gtest.h>

#include "tests/core/toolpath/support/shapes.hpp"

namespace lamina::toolpath {
namespace {

const Regions kSquare{testing::rectangle({0, 0}, {10, 10})};
const Regions kSmall{testing::rectangle({3, 3}, {7, 7})};

TEST(Skin, AreaCoveredByAllNeighboursOnBothSidesIsNotSolid) {
    SkinWindow window{{&kSquare, &kSquare, &kSquare}, {&kSquare, &kSquare, &kSquare}};
    EXPECT_TRUE(solid_skin_area(kSquare, window, 3, 3).empty());
}

TEST(Skin, LayersNearTheBottomOrTopOfThePartAreSolid) {
    SkinWindow near_bottom{{&kSquare}, {&kSquare, &kSquare, &kSquare}};
    EXPECT_NEAR(regions_area(solid_skin_area(kSquare, near_bottom, 3, 3)), 100, 1e-6);
    SkinWindow near_top{{&kSquare, &kSquare, &kSquare}, {&kSquare, &kSquare}};
    EXPECT_NEAR(regions_area(solid_skin_area(kSquare, near_top, 3, 3)), 100, 1e-6);
}

TEST(Skin, UpwardFacingPartOfALayerIsSolid) {
    // A step: the layers above only cover the middle.
    SkinWindow window{{&kSquare, &kSquare}, {&kSquare, &kSmall}};
    EXPECT_NEAR(regions_area(solid_skin_area(kSquare, window, 2, 2)), 100 - 16, 1e-6);
}

TEST(Skin, DownwardFacingPartOfALayerIsSolid) {
    SkinWindow window{{&kSmall, &kSmall}, {&kSquare, &kSquare}};
    EXPECT_NEAR(regions_area(solid_skin_area(kSquare, window, 2, 2)), 100 - 16, 1e-6);
}

TEST(Skin, ZeroSkinLayersMeansNoSkin) {
    SkinWindow window{{}, {}};
    EXPECT_TRUE(solid_skin_area(kSquare, window, 0, 0).empty());
}

}  // namespace
}  // namespace lamina::toolpath
