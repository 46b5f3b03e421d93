#include "geometry/Polygon2.hpp"

#include <gtest/gtest.h>

namespace ariadne::geometry {
namespace {

LabeledPolygon SquareWithHole() {
    LabeledPolygon poly;
    poly.outer.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    poly.outer.labels = {EdgeLabel::kSeen, EdgeLabel::kUnseen, EdgeLabel::kSeen, EdgeLabel::kSeen};
    poly.holes.push_back({{{1, 1}, {1, 2}, {2, 2}, {2, 1}}, std::vector<EdgeLabel>(4, EdgeLabel::kSeen)});
    return poly;
}

TEST(Polygon2, AreaAndOrientation) {
    const LabeledPolygon poly = SquareWithHole();
    EXPECT_DOUBLE_EQ(SignedArea(poly.outer.vertices), 16.0);
    EXPECT_DOUBLE_EQ(SignedArea(poly.holes[0].vertices), -1.0);
    EXPECT_DOUBLE_EQ(Area(poly), 15.0);
}

TEST(Polygon2, PointInPolygonHonoursHoles) {
    const LabeledPolygon poly = SquareWithHole();
    EXPECT_TRUE(PointInPolygon(poly, {3, 3}));
    EXPECT_FALSE(PointInPolygon(poly, {1.5, 1.5}));
    EXPECT_FALSE(PointInPolygon(poly, {5, 1}));
}

TEST(Polygon2, LabeledLengths) {
    const LabeledPolygon poly = SquareWithHole();
    EXPECT_DOUBLE_EQ(LabeledLength(poly, EdgeLabel::kUnseen), 4.0);
    EXPECT_DOUBLE_EQ(LabeledLength(poly, EdgeLabel::kSeen), 16.0);
    EXPECT_EQ(Edges(poly).size(), 8u);
}

TEST(Polygon2, SegmentIntersectionCases) {
    EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
    EXPECT_FALSE(SegmentsIntersect({0, 0}, {1, 1}, {2, 2}, {3, 1}));
    EXPECT_TRUE(SegmentsIntersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));   // collinear overlap
    EXPECT_FALSE(SegmentsIntersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));  // collinear apart
    EXPECT_TRUE(SegmentsIntersect({0, 0}, {1, 0}, {1, 0}, {1, 1}));   // touching end
    EXPECT_DOUBLE_EQ(DistanceToSegment({1, 1}, {0, 0}, {2, 0}), 1.0);
    EXPECT_DOUBLE_EQ(DistanceToSegment({3, 0}, {0, 0}, {2, 0}), 1.0);
}

TEST(Polygon2, SimplicityDetectsBowTie) {
    EXPECT_TRUE(IsSimple({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
    EXPECT_FALSE(IsSimple({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));
    EXPECT_FALSE(IsSimple({{0, 0}, {1, 0}}));
    EXPECT_FALSE(IsSimple({{0, 0}, {1, 0}, {1, 0}, {0, 1}}));
}

}  // namespace
}  // namespace ariadne::geometry
