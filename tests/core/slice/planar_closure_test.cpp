// An open contour whose ends lie on the edge of a face in the plane is closed
// along that edge, in the face ring's own direction (planar_closure.hpp):
// exact answers on a square face with a bump's wall ending on its edge.
#include <gtest/gtest.h>

#include "core/slice/contour_chains.hpp"
#include "core/slice/planar_closure.hpp"

namespace lamina {
namespace {

// The face [0, 10]² (counter-clockwise) and the wall of a bump [4, 6] × [10, 14]
// standing on its top edge, material on the wall's left, ending on the edge.
const std::vector<std::vector<Ring>> kFace{{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}}};
const std::vector<Vec2> kBumpWall{{6, 10}, {6, 14}, {4, 14}, {4, 10}};

TEST(PlanarClosure, ContourEndingOnAFacesEdgeIsClosedAlongItRoundTheFace) {
    const std::optional<Ring> closed = close_along_planar_face(kBumpWall, kFace, 0.02);
    ASSERT_TRUE(closed);
    // The bump and the face: 8 + 100 mm², counter-clockwise.
    EXPECT_DOUBLE_EQ(signed_area(*closed), 108.0);
    for (const Vec2 corner : {Vec2{0, 0}, Vec2{10, 0}, Vec2{10, 10}, Vec2{0, 10}})
        EXPECT_NE(std::find(closed->begin(), closed->end(), corner), closed->end())
            << "the face's corner (" << corner.x << ", " << corner.y << ")";
}

TEST(PlanarClosure, EndsWithinTauOfTheEdgeAreJoinedToIt) {
    const std::vector<Vec2> wall{{6, 10.01}, {6, 14}, {4, 14}, {4, 9.99}};
    const std::optional<Ring> closed = close_along_planar_face(wall, kFace, 0.02);
    ASSERT_TRUE(closed);
    EXPECT_NEAR(signed_area(*closed), 108.0, 0.05);
}

TEST(PlanarClosure, ContourEndingAwayFromEveryFaceStaysOpen) {
    const std::vector<Vec2> wall{{6, 10.5}, {6, 14}, {4, 14}, {4, 10}};
    EXPECT_FALSE(close_along_planar_face(wall, kFace, 0.02));
    EXPECT_FALSE(close_along_planar_face(kBumpWall, {}, 0.02));
}

// The wall running along the face's edge in the ring's direction from one
// end to the other closes on the same segment without going round.
TEST(PlanarClosure, EndsOnOneSegmentAheadCloseWithoutGoingRound) {
    const std::vector<Vec2> wall{{4, 10}, {4, 14}, {6, 14}, {6, 10}};  // material outside: clockwise bump
    const std::optional<Ring> closed = close_along_planar_face(wall, kFace, 0.02);
    ASSERT_TRUE(closed);
    EXPECT_DOUBLE_EQ(signed_area(*closed), -8.0);
    EXPECT_EQ(closed->size(), 6u);
}

}  // namespace
}  // namespace lamina
