#include "mission/ObjectMap.hpp"

#include <gtest/gtest.h>

#include "mission/MissionConfig.hpp"

namespace ariadne::mission {
namespace {

geometry::OrientedBox Box(double x, double y, double hx, double hy, double yaw = 0.0,
                          double z0 = 0.0, double z1 = 0.7) {
    geometry::OrientedBox b;
    b.center_xy = {x, y};
    b.half_extent = {hx, hy};
    b.yaw_rad = yaw;
    b.z_min_m = z0;
    b.z_max_m = z1;
    return b;
}

TEST(ObjectMap, OverlapRatioIsTheSmallerFootprintsShare) {
    EXPECT_DOUBLE_EQ(FootprintOverlapRatio(Box(0, 0, 1, 1), Box(0, 0, 0.5, 0.5)), 1.0);
    EXPECT_NEAR(FootprintOverlapRatio(Box(0, 0, 1, 1), Box(1, 0, 1, 1)), 0.5, 1e-9);
    EXPECT_DOUBLE_EQ(FootprintOverlapRatio(Box(0, 0, 1, 1), Box(3, 0, 1, 1)), 0.0);
}

TEST(ObjectMap, TwoViewsOfOneTableBecomeOneBoxCoveringBoth) {
    ObjectMap map;
    map.AddScanBoxes({Box(2.0, 1.0, 0.6, 0.4)});
    EXPECT_EQ(map.AddScanBoxes({Box(2.2, 1.0, 0.6, 0.4), Box(6.0, 1.0, 0.3, 0.3)}), 1U);
    ASSERT_EQ(map.objects().size(), 2U);
    const geometry::OrientedBox& t = map.objects()[0].box;
    EXPECT_EQ(map.objects()[0].observations, 2);
    EXPECT_NEAR(t.center_xy.x(), 2.1, 1e-9);
    EXPECT_NEAR(t.half_extent.x(), 0.7, 1e-9);
    EXPECT_NEAR(t.half_extent.y(), 0.4, 1e-9);
}

TEST(ObjectMap, BoxesAtOtherHeightsOrTooBigUnionsStaySeparate) {
    ObjectMap map;
    map.AddScanBoxes({Box(0, 0, 0.5, 0.5, 0.0, 0.0, 0.7)});
    EXPECT_EQ(map.AddScanBoxes({Box(0, 0, 0.5, 0.5, 0.0, 1.5, 2.0)}), 0U);  // a shelf above
    ObjectMapConfig small;
    small.max_merged_extent_m = 1.5;
    ObjectMap strict(small);
    strict.AddScanBoxes({Box(0, 0, 0.7, 0.5)});
    EXPECT_EQ(strict.AddScanBoxes({Box(0.5, 0, 0.7, 0.5)}), 0U);  // union 2.4 m long
    EXPECT_EQ(strict.objects().size(), 2U);
}

TEST(ObjectMap, UnionKeepsTheFirstBoxsOrientation) {
    const geometry::OrientedBox u = UnionInFrameOf(Box(0, 0, 1, 0.5, 0.3), Box(0, 0, 0.2, 0.2));
    EXPECT_DOUBLE_EQ(u.yaw_rad, 0.3);
    EXPECT_NEAR(u.half_extent.x(), 1.0, 1e-9);
    EXPECT_NEAR(u.half_extent.y(), 0.5, 1e-9);
}

TEST(MissionConfig, SliceListsAndPlannerNamesParseOrSayWhy) {
    const SliceListParse ok = ParseSliceList("0.5,1.2");
    ASSERT_TRUE(ok.error.empty());
    ASSERT_EQ(ok.slices.size(), 2U);
    EXPECT_DOUBLE_EQ(ok.slices[1].height_m, 1.2);
    EXPECT_NE(ParseSliceList("0.5,x").error.find("'x'"), std::string::npos);
    EXPECT_FALSE(ParseSliceList("-1").error.empty());
    EXPECT_EQ(ParsePlannerKind("frontier"), PlannerKind::kFrontier);
    EXPECT_FALSE(ParsePlannerKind("greedy"));
    MissionConfig config;
    EXPECT_TRUE(Validate(config).empty());
    config.max_scans = 0;
    EXPECT_FALSE(Validate(config).empty());
}

}  // namespace
}  // namespace ariadne::mission
