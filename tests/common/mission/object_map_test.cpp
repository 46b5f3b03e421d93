#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/ConvexHull.hpp"
#include "mission/MissionConfig.hpp"
#include "mission/ObjectMap.hpp"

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
    // Exact up to FootprintIntersection's float precision.
    EXPECT_NEAR(t.center_xy.x(), 2.1, 1e-6);
    EXPECT_NEAR(t.half_extent.x(), 0.7, 1e-6);
    EXPECT_NEAR(t.half_extent.y(), 0.4, 1e-6);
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

/// Whether every footprint corner of `inner` lies in `outer` (boundary included).
bool Holds(const geometry::OrientedBox& outer, const geometry::OrientedBox& inner) {
    for (const Eigen::Vector2d& c : geometry::FootprintCorners(inner)) {
        if (!geometry::Contains(outer, Eigen::Vector3d(c.x(), c.y(), outer.z_min_m), 1e-9)) {
            return false;
        }
    }
    return outer.z_min_m <= inner.z_min_m && outer.z_max_m >= inner.z_max_m;
}

TEST(ObjectMap, UnionBoxIsTheLeastAreaBoxHoldingBothFromManyRandomPairs) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0), h(0.1, 1.0);
    constexpr double kPi = 3.14159265358979323846;
    for (int trial = 0; trial < 200; ++trial) {
        const auto a = Box(u(rng), u(rng), h(rng), h(rng), kPi * u(rng), 0.0, 0.5 + h(rng));
        const auto b = Box(u(rng), u(rng), h(rng), h(rng), kPi * u(rng), 0.2 * h(rng), 1.0);
        const geometry::OrientedBox m = UnionBox(a, b);
        EXPECT_TRUE(Holds(m, a) && Holds(m, b)) << "trial " << trial;
        // Never larger than the union in either box's own frame, nor than any of 360
        // orientations (1 deg apart): the least-area rectangle has a side on the hull.
        double brute = geometry::FootprintArea(UnionInFrameOf(a, b));
        for (int k = 0; k < 360; ++k) {
            geometry::OrientedBox f = a;
            f.yaw_rad = k * kPi / 180.0;
            f.half_extent = {1e-6, 1e-6};  // a point at a's centre, in that heading
            brute =
                std::min(brute, geometry::FootprintArea(UnionInFrameOf(UnionInFrameOf(f, a), b)));
        }
        EXPECT_LE(geometry::FootprintArea(m), brute + 1e-9) << "trial " << trial;
        EXPECT_LE(geometry::FootprintArea(m), geometry::FootprintArea(UnionInFrameOf(b, a)) + 1e-9);
    }
}

TEST(ObjectMap, ViewsOfOneSquareAtOtherYawsDoNotInflateIt) {
    // Two 0.6 m squares 35 deg apart: 0.70 m^2 in the first one's frame, 0.57 m^2 at 17.5 deg.
    const double kDeg = 3.14159265358979323846 / 180.0;
    const auto a = Box(0, 0, 0.3, 0.3, 35.0 * kDeg), b = Box(0, 0, 0.3, 0.3, 0.0);
    EXPECT_NEAR(geometry::FootprintArea(UnionInFrameOf(a, b)),
                std::pow(0.6 * (std::cos(35 * kDeg) + std::sin(35 * kDeg)), 2), 1e-9);
    EXPECT_NEAR(geometry::FootprintArea(UnionBox(a, b)),
                std::pow(0.6 * (std::cos(17.5 * kDeg) + std::sin(17.5 * kDeg)), 2), 1e-6);
    ObjectMap map;
    for (int k = 0; k < 8; ++k)
        map.AddScanBoxes({Box(0, 0, 0.3, 0.3, (k % 2 ? 35.0 : 0.0) * kDeg)});
    ASSERT_EQ(map.objects().size(), 1U);
    EXPECT_LE(geometry::FootprintArea(map.objects()[0].box), 0.70);
}

TEST(ObjectMap, ViewsFromTwoSidesCutAwayWhatEachCouldNotRuleOut) {
    // A 1.2 x 0.8 m crate at the origin. Seen from the west, the scan cannot rule out that it
    // reaches 1 m further east behind its face; seen from the south, 1 m further north.
    const auto crate = Box(0, 0, 0.6, 0.4);
    const auto from_west = Box(0.5, 0, 1.1, 0.4);     // x -0.6 .. 1.6
    const auto from_south = Box(0, 0.5, 0.6, 0.9);    // y -0.4 .. 1.4
    const auto seen_west = Box(-0.55, 0, 0.05, 0.4);  // the west face's returns
    const auto seen_south = Box(0, -0.35, 0.6, 0.05);
    ObjectMap map;
    map.AddScanObjects({{from_west, seen_west, {}, false}});
    EXPECT_EQ(map.AddScanObjects({{from_south, seen_south, {}, false}}), 1U);
    ASSERT_EQ(map.objects().size(), 1U);
    const geometry::OrientedBox& box = map.objects()[0].box;
    EXPECT_TRUE(Holds(box, crate));
    EXPECT_NEAR(geometry::FootprintArea(box), geometry::FootprintArea(crate), 1e-4);
    // Growing the union instead keeps both guesses: 2.2 x 1.8 m.
    EXPECT_NEAR(geometry::FootprintArea(UnionBox(from_west, from_south)), 2.2 * 1.8, 1e-9);
    EXPECT_TRUE(Holds(map.objects()[0].observed, seen_west));
    EXPECT_TRUE(Holds(map.objects()[0].observed, seen_south));
}

TEST(ObjectMap, ViewsFromBeyondTheObjectRangeNarrowKeptObjectsButAddNone) {
    // The crate of the test above, seen from the west within the object range and from the
    // south from beyond it (scan_processing far_objects): the far view still bounds the crate
    // and cuts away what the near one could not rule out; a far view of nothing kept adds nothing.
    const auto crate = Box(0, 0, 0.6, 0.4);
    const auto from_west = Box(0.5, 0, 1.1, 0.4);
    const auto from_south = Box(0, 0.5, 0.6, 0.9);
    const auto seen_west = Box(-0.55, 0, 0.05, 0.4);
    const auto seen_south = Box(0, -0.35, 0.6, 0.05);
    ObjectMap map;
    EXPECT_EQ(map.AddScanObjects({{from_south, seen_south, {}, true}}), 0U);
    EXPECT_TRUE(map.objects().empty());
    map.AddScanObjects({{from_west, seen_west, {}, false}});
    EXPECT_EQ(map.AddScanObjects({{from_south, seen_south, {}, true},
                                  {Box(9, 9, 0.3, 0.3), Box(9, 9, 0.3, 0.3), {}, true}}),
              1U);
    ASSERT_EQ(map.objects().size(), 1U);
    EXPECT_TRUE(Holds(map.objects()[0].box, crate));
    EXPECT_NEAR(geometry::FootprintArea(map.objects()[0].box), geometry::FootprintArea(crate),
                1e-4);
}

TEST(ObjectMap, TheMergedBoxHoldsEveryReturnAndLiesInEveryBoundFromManyRandomViews) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0), grow(0.0, 0.8);
    constexpr double kPi = 3.14159265358979323846;
    for (int trial = 0; trial < 100; ++trial) {
        // An object, and views whose bounds hold it grown by up to 0.8 m on each side in
        // their own headings, whose returns are the object itself.
        const auto object =
            Box(u(rng), u(rng), 0.3 + 0.2 * u(rng), 0.3 + 0.2 * u(rng), kPi * u(rng), 0.0, 0.8);
        ObjectMap map;
        std::vector<geometry::OrientedBox> bounds;
        for (int v = 0; v < 4; ++v) {
            geometry::OrientedBox frame = object;
            frame.yaw_rad = kPi * u(rng);
            frame.half_extent = {1e-6, 1e-6};
            geometry::OrientedBox bound = UnionInFrameOf(UnionInFrameOf(frame, object), object);
            const double gx0 = grow(rng), gx1 = grow(rng), gy0 = grow(rng), gy1 = grow(rng);
            const Eigen::Vector2d ax(std::cos(bound.yaw_rad), std::sin(bound.yaw_rad));
            const Eigen::Vector2d ay(-ax.y(), ax.x());
            bound.center_xy += 0.5 * (gx1 - gx0) * ax + 0.5 * (gy1 - gy0) * ay;
            bound.half_extent += 0.5 * Eigen::Vector2d(gx0 + gx1, gy0 + gy1);
            bounds.push_back(bound);
            map.AddScanObjects({{bound, object, {}, false}});
        }
        ASSERT_EQ(map.objects().size(), 1U) << "trial " << trial;
        const geometry::OrientedBox& box = map.objects()[0].box;
        EXPECT_TRUE(Holds(box, object)) << "trial " << trial;
        double smallest = 1e9;
        for (const auto& b : bounds) smallest = std::min(smallest, geometry::FootprintArea(b));
        EXPECT_LE(geometry::FootprintArea(box), smallest * (1.0 + 1e-5)) << "trial " << trial;
    }
}

// The returns of a desk (1.6 x 0.8 m) and a chair in front of it (0.5 m, turned 5 deg): an L.
std::vector<Eigen::Vector2d> DeskAndChair(std::mt19937& rng, int count) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double c = std::cos(0.087), s = std::sin(0.087);
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < count; ++i) {
        if (i % 3 == 0) {
            const Eigen::Vector2d q(0.5 * u(rng) - 0.25, 0.5 * u(rng) - 0.25);
            points.push_back(Eigen::Vector2d(0.0, -0.6) + Eigen::Vector2d(c * q.x() - s * q.y(),
                                                                          s * q.x() + c * q.y()));
        } else {
            points.push_back({1.6 * u(rng) - 0.8, 0.8 * u(rng) - 0.2});
        }
    }
    return points;
}

TEST(ObjectMap, TheHullOfTheReturnsKeepsAnObjectSeenAtOtherHeadingsTightFromManyRandomViews) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 30; ++trial) {
        const std::vector<Eigen::Vector2d> all = DeskAndChair(rng, 400);
        const geometry::OrientedBox truth = LeastAreaBox(all, 0.0, 0.0, 0.9);
        ObjectMap map;
        geometry::OrientedBox boxes_of_boxes;
        for (int v = 0; v < 4; ++v) {
            // Each view sees a random part of it (a partial view's box comes out askew).
            std::vector<Eigen::Vector2d> seen;
            const Eigen::Vector2d towards(std::cos(6.3 * u(rng)), std::sin(6.3 * u(rng)));
            for (const auto& p : all) {
                if (p.dot(towards) > -0.2 || v == 3) seen.push_back(p);
            }
            const geometry::OrientedBox observed = LeastAreaBox(seen, 0.0, 0.0, 0.9);
            geometry::OrientedBox bound = observed;
            bound.half_extent += Eigen::Vector2d(0.4, 0.4);
            map.AddScanObjects({{bound, observed, geometry::ConvexHull(seen), false}});
            boxes_of_boxes = v == 0 ? observed : UnionBox(boxes_of_boxes, observed);
        }
        ASSERT_EQ(map.objects().size(), 1U);
        const MappedObject& o = map.objects()[0];
        // The kept returns' box is the least-area box of all of them, to rounding, while the
        // box of the views' boxes grows.
        EXPECT_NEAR(geometry::FootprintArea(o.observed), geometry::FootprintArea(truth), 1e-9);
        EXPECT_GE(geometry::FootprintArea(boxes_of_boxes), geometry::FootprintArea(truth) - 1e-9);
        for (const auto& p : all) {
            EXPECT_TRUE(ContainsPoint(o.region_m, p) ||
                        geometry::Contains(o.box, Eigen::Vector3d(p.x(), p.y(), 0.5), 1e-9));
            EXPECT_TRUE(geometry::Contains(o.box, Eigen::Vector3d(p.x(), p.y(), 0.5), 1e-6));
        }
    }
}

TEST(ObjectMap, AFreeDiscCutsWhatNoScanCouldRuleOutButNeverTheReturns) {
    // A crate's returns (its west face) and a bound reaching 1 m east behind it, over the spot
    // where the robot (turning radius 0.55 m) later stands at (1.9, 0).
    const auto seen_west = Box(-0.55, 0, 0.05, 0.4);
    const auto from_west = Box(0.5, 0, 1.1, 0.4);  // x -0.6 .. 1.6
    ObjectMap map;
    map.AddScanObjects({{from_west, seen_west, {}, false}});
    map.AddFreeDisc({1.9, 0.0}, 0.55);
    const MappedObject& o = map.objects()[0];
    EXPECT_NEAR(o.box.center_xy.x() + o.box.half_extent.x(), 1.35, 1e-9);  // the east side
    EXPECT_TRUE(Holds(o.box, seen_west));
    // Objects seen later are cut by the discs already known; a disc over the returns is not.
    map.AddScanObjects({{Box(1.0, 3.0, 1.1, 0.4), Box(-0.05, 3.0, 0.05, 0.4), {}, false}});
    map.AddFreeDisc({1.9, 3.0}, 0.55);
    EXPECT_NEAR(map.objects()[1].box.center_xy.x() + map.objects()[1].box.half_extent.x(), 1.35,
                1e-9);
    ObjectMap touching;
    touching.AddScanObjects({{from_west, seen_west, {}, false}});
    touching.AddFreeDisc({-0.9, 0.0}, 0.55);  // reaches the returns at x = -0.6
    EXPECT_NEAR(touching.objects()[0].box.center_xy.x() - touching.objects()[0].box.half_extent.x(),
                -0.6, 1e-9);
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
