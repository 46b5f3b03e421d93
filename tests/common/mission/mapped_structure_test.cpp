#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "mission/MappedStructure.hpp"

namespace ariadne::mission {
namespace {

using geometry::EdgeLabel;

// A 6 x 4 m room, its south wall (y = 0) and east wall (x = 6) seen, the others unseen, with a
// seen 0.4 x 0.4 m pillar (a hole) at (3, 2).
mapping::SliceMap Room() {
    geometry::LabeledPolygon room;
    room.outer.vertices = {{0, 0}, {6, 0}, {6, 4}, {0, 4}};
    room.outer.labels = {EdgeLabel::kSeen, EdgeLabel::kSeen, EdgeLabel::kUnseen,
                         EdgeLabel::kUnseen};
    geometry::LabeledRing pillar;
    pillar.vertices = {{2.8, 1.8}, {2.8, 2.2}, {3.2, 2.2}, {3.2, 1.8}};
    pillar.labels.assign(4, EdgeLabel::kSeen);
    room.holes.push_back(pillar);
    mapping::SliceMap map;
    map.polygons.push_back(room);
    return map;
}

// n points along a-b, each moved across it by a uniform offset in [-spread, spread].
std::vector<Eigen::Vector2d> Along(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int n,
                                   double spread, std::mt19937& rng) {
    std::uniform_real_distribution<double> t(0.0, 1.0), off(-spread, spread);
    const Eigen::Vector2d d = b - a;
    const Eigen::Vector2d normal = Eigen::Vector2d(-d.y(), d.x()).normalized();
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < n; ++i) points.push_back(a + t(rng) * d + off(rng) * normal);
    return points;
}

TEST(MappedStructure, ReturnsOnSeenWallsAndPillarsLieOnTheMap) {
    const SeenEdges seen(Room(), 0.05);
    std::mt19937 rng(7);
    for (int round = 0; round < 20; ++round) {
        EXPECT_DOUBLE_EQ(seen.ShareOn(Along({0.5, 0}, {5.5, 0}, 200, 0.049, rng)), 1.0);
        EXPECT_DOUBLE_EQ(seen.ShareOn(Along({6, 0.5}, {6, 3.5}, 200, 0.049, rng)), 1.0);
        EXPECT_DOUBLE_EQ(seen.ShareOn(Along({2.8, 1.8}, {3.2, 1.8}, 50, 0.049, rng)), 1.0);
    }
}

TEST(MappedStructure, ReturnsOnUnseenEdgesOrInsideAreNotOnTheMap) {
    const SeenEdges seen(Room(), 0.05);
    std::mt19937 rng(11);
    EXPECT_DOUBLE_EQ(seen.ShareOn(Along({0.5, 4}, {5.5, 4}, 200, 0.04, rng)), 0.0)
        << "the unseen north edge is no wall";
    // A table top 0.3 m in front of the south wall, 1 m deep: none of it on the wall.
    EXPECT_DOUBLE_EQ(seen.ShareOn(Along({1.0, 0.8}, {2.0, 0.8}, 100, 0.5, rng)), 0.0);
    EXPECT_DOUBLE_EQ(seen.ShareOn({}), 0.0);
}

TEST(MappedStructure, TheShareCountsEachReturnOnce) {
    const SeenEdges seen(Room(), 0.05);
    // 30 returns on the south wall, 10 a cupboard's depth (0.5 m) in front of it; the corner at
    // (6, 0) is on two seen edges and counts once.
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < 30; ++i) points.emplace_back(0.1 + 0.1 * i, 0.02);
    for (int i = 0; i < 10; ++i) points.emplace_back(0.1 + 0.1 * i, 0.5);
    EXPECT_DOUBLE_EQ(seen.ShareOn(points), 0.75);
    EXPECT_DOUBLE_EQ(seen.ShareOn({{6.0, 0.0}, {6.03, -0.02}}), 1.0);
    EXPECT_DOUBLE_EQ(seen.ShareOn({{6.0, 0.0}, {6.06, -0.06}}), 0.5) << "8.5 cm off the corner";
}

TEST(MappedStructure, ValidationNamesTheField) {
    EXPECT_TRUE(Validate(MappedStructureConfig{}).empty());
    MappedStructureConfig c;
    c.tolerance_m = std::nan("");
    c.min_share = 0.0;
    const auto errors = Validate(c);
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_EQ(errors[0].rfind("mapped_structure.tolerance_m", 0), 0u);
    EXPECT_EQ(errors[1], "mapped_structure.min_share must be in (0, 1]");
}

}  // namespace
}  // namespace ariadne::mission
