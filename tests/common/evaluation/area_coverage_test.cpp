// Area coverage against exact ground truth: map polygons in a walled room with an unreachable
// closed side room; every expected area follows from the rectangles' corners.
#include <gtest/gtest.h>

#include "EvaluationFixtures.hpp"
#include "evaluation/AreaCoverage.hpp"

namespace ariadne::evaluation::test {
namespace {

constexpr double kTol = 1e-6;  // m^2: Clipper's 0.1 mm grid is exact for these corners

mapping::SliceMap Map(std::vector<geometry::LabeledPolygon> polygons) {
    mapping::SliceMap map;
    map.polygons = std::move(polygons);
    return map;
}

class AreaCoverage : public ::testing::Test {
  protected:
    world::World world_ = LoadOrDie(TwoRoomWorld());
};

TEST_F(AreaCoverage, DenominatorIsTheReachableRoomOnly) {
    const AreaCoverageResult r = EvaluateAreaCoverage(world_, Map({}));
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_NEAR(r.true_free_m2, kRoomFreeM2, kTol);  // the side room (25.74 m^2) is excluded
    EXPECT_EQ(r.coverage, 0.0);
    EXPECT_EQ(r.false_free_share, 0.0);
    ASSERT_EQ(r.reachable_free.size(), 1u);
}

TEST_F(AreaCoverage, RectangleInsideTheRoom) {
    const AreaCoverageResult r = EvaluateAreaCoverage(world_, Map({Polygon(Rect(1, 1, 6, 5))}));
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_NEAR(r.map_m2, 20.0, kTol);
    EXPECT_NEAR(r.covered_m2, 20.0, kTol);
    EXPECT_NEAR(r.coverage, 20.0 / kRoomFreeM2, 1e-9);
    EXPECT_NEAR(r.false_free_m2, 0.0, kTol);
    EXPECT_NEAR(r.map_unreachable_m2, 0.0, kTol);
}

TEST_F(AreaCoverage, TheExactFreeSpaceIsFullCoverage) {
    const AreaCoverageResult r =
        EvaluateAreaCoverage(world_, Map({Polygon(Rect(0.1, 0.1, 9.9, 7.9))}));
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_NEAR(r.coverage, 1.0, 1e-9);
    EXPECT_NEAR(r.false_free_m2, 0.0, kTol);
}

TEST_F(AreaCoverage, HolesAreNotCovered) {
    const AreaCoverageResult r =
        EvaluateAreaCoverage(world_, Map({Polygon(Rect(1, 1, 6, 5), {Rect(2, 2, 3, 3)})}));
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_NEAR(r.map_m2, 19.0, kTol);
    EXPECT_NEAR(r.covered_m2, 19.0, kTol);
}

TEST_F(AreaCoverage, MapThroughTheSouthWallSplitsIntoCoveredFalseFreeAndOutside) {
    // x 2..4: y 0.1..1 is free (1.8 m^2), y -0.1..0.1 is the wall (0.4), y -0.5..-0.1 outside
    // (0.8).
    const AreaCoverageResult r = EvaluateAreaCoverage(world_, Map({Polygon(Rect(2, -0.5, 4, 1))}));
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_NEAR(r.map_m2, 3.0, kTol);
    EXPECT_NEAR(r.covered_m2, 1.8, kTol);
    EXPECT_NEAR(r.false_free_m2, 0.4, kTol);
    EXPECT_NEAR(r.map_unreachable_m2, 0.8, kTol);
    EXPECT_NEAR(r.false_free_share, 0.4 / 3.0, 1e-9);
}

TEST_F(AreaCoverage, MapInTheClosedSideRoomCountsAsUnreachableNotCovered) {
    const AreaCoverageResult r =
        EvaluateAreaCoverage(world_, Map({Polygon(Rect(1, 1, 6, 5)), Polygon(Rect(11, 1, 13, 5))}));
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_NEAR(r.covered_m2, 20.0, kTol);
    EXPECT_NEAR(r.map_unreachable_m2, 8.0, kTol);
    EXPECT_NEAR(r.false_free_m2, 0.0, kTol);
    EXPECT_NEAR(r.coverage, 20.0 / kRoomFreeM2, 1e-9);
}

TEST_F(AreaCoverage, ObjectsAreCutAtTheSliceHeight) {
    // A 1 x 1 m crate reaching 0.8 m occupies the 0.5 m slice; the same crate 0.4 m high does not.
    const world::World tall =
        LoadOrDie(TwoRoomWorld("  - box: {name: crate, center: [5, 4, 0.4], size: [1, 1, 0.8]}\n"));
    const world::World low =
        LoadOrDie(TwoRoomWorld("  - box: {name: crate, center: [5, 4, 0.2], size: [1, 1, 0.4]}\n"));
    const mapping::SliceMap map = Map({Polygon(Rect(4, 3, 6, 5))});
    const AreaCoverageResult r_tall = EvaluateAreaCoverage(tall, map);
    const AreaCoverageResult r_low = EvaluateAreaCoverage(low, map);
    ASSERT_TRUE(r_tall.ok() && r_low.ok());
    EXPECT_NEAR(r_tall.true_free_m2, kRoomFreeM2 - 1.0, kTol);
    EXPECT_NEAR(r_tall.false_free_m2, 1.0, kTol);
    EXPECT_NEAR(r_tall.covered_m2, 3.0, kTol);
    EXPECT_NEAR(r_low.true_free_m2, kRoomFreeM2, kTol);
    EXPECT_NEAR(r_low.false_free_m2, 0.0, kTol);
}

TEST_F(AreaCoverage, SeedInsideAWallIsAnError) {
    AreaConfig config;
    config.seed_x_m = 0.0;
    config.seed_y_m = 4.0;
    const AreaCoverageResult r = EvaluateAreaCoverage(world_, Map({}), config);
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.error.find("obstacle"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace ariadne::evaluation::test
