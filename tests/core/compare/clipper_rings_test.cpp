// Clipper conversions of the comparison (bench/compare/lib/clipper_rings):
// a ring goes to nanometre integers and back unchanged (within a
// nanometre), a shift moves it, and a polygon tree becomes regions with their
// holes — an island inside a hole a region of its own.
#include <gtest/gtest.h>

#include "bench/compare/lib/clipper_rings.hpp"

namespace lamina::compare {
namespace {

Ring square(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

TEST(ClipperRings, ARingGoesToNanometresAndBack) {
    const Ring ring{{0.1234567891, -2.5}, {3, 0}, {1e-9, 7.0000000004}};
    const Ring back = from_clipper(to_clipper(ring));
    ASSERT_EQ(back.size(), ring.size());
    for (std::size_t k = 0; k < ring.size(); ++k) {
        EXPECT_NEAR(back[k].x, ring[k].x, 0.5e-6 + 1e-12);
        EXPECT_NEAR(back[k].y, ring[k].y, 0.5e-6 + 1e-12);
    }
    EXPECT_EQ(to_clipper({{1, 2}}, {0.5, -2})[0], (ClipperLib::IntPoint{1500000, 0}));
}

TEST(ClipperRings, APolygonTreeBecomesRegionsWithHolesAndIslands) {
    ClipperLib::Clipper clipper;
    for (const Ring& r : {square(0, 0, 10, 10), square(2, 2, 8, 8), square(4, 4, 6, 6)})
        clipper.AddPath(to_clipper(r), ClipperLib::ptSubject, true);
    ClipperLib::PolyTree tree;
    clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftEvenOdd, ClipperLib::pftEvenOdd);
    const std::vector<Region> regions = regions_of(tree);
    ASSERT_EQ(regions.size(), 2u);  // the frame with its hole, then the island
    EXPECT_EQ(regions[0].holes.size(), 1u);
    EXPECT_NEAR(std::abs(ClipperLib::Area(to_clipper(regions[0].outer))), 100e12, 1);
    EXPECT_NEAR(std::abs(ClipperLib::Area(to_clipper(regions[0].holes[0]))), 36e12, 1);
    EXPECT_TRUE(regions[1].holes.empty());
    EXPECT_NEAR(std::abs(ClipperLib::Area(to_clipper(regions[1].outer))), 4e12, 1);
}

}  // namespace
}  // namespace lamina::compare
