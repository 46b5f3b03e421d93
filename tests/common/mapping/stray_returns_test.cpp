// Stray returns: returns of a slice that the polygon of its lines claims as free space.
// Analytic rings first, then pitched 181 x 256 scans of a room with a thick-walled door and thin
// posts from seeded random poses, where the truth is the walls themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Polygon2.hpp"
#include "mapping/RingCheck.hpp"
#include "mapping/ScanMapping.hpp"
#include "mapping/StrayReturns.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

/// A slice of the given returns around `view` (sorted by bearing as ExtractSlice sorts them).
Slice2D SliceOf(const SliceViewpoint& view, std::vector<Vector2d> points_m) {
    Slice2D s;
    s.viewpoint = view;
    const auto bearing = [&](const Vector2d& p) {
        const Vector2d d = p - view.position_m;
        return geometry::WrapToPi(std::atan2(d.y(), d.x()) - view.heading_rad);
    };
    std::sort(points_m.begin(), points_m.end(),
              [&](const Vector2d& a, const Vector2d& b) { return bearing(a) < bearing(b); });
    for (const Vector2d& p : points_m) {
        s.points_m.push_back(p);
        s.bearing_rad.push_back(bearing(p));
        s.range_m.push_back((p - view.position_m).norm());
    }
    return s;
}

geometry::LabeledRing RingOf(const std::vector<Vector2d>& vertices) {
    geometry::LabeledRing ring;
    ring.vertices = vertices;
    ring.labels.assign(vertices.size(), geometry::EdgeLabel::kUnseen);
    return ring;
}

TEST(StrayReturns, ReturnsDeeperThanTheToleranceInsideTheRingAreFoundWithTheirDepth) {
    SliceViewpoint view;
    view.position_m = {1.0, 2.0};
    view.heading_rad = 0.3;
    view.fan_rad = 2.0 * kPi;
    const Vector2d o = view.position_m;
    const auto ring = RingOf({o + Vector2d(-5, -5), o + Vector2d(5, -5), o + Vector2d(5, 5),
                              o + Vector2d(-5, 5)});
    const Slice2D slice = SliceOf(view, {o + Vector2d(3, 0),       // 2 m inside the east edge
                                         o + Vector2d(4.97, 1),    // 3 cm inside: noise
                                         o + Vector2d(6, 0),       // beyond the edge
                                         o + Vector2d(0.5, 4.0),   // 1 m inside the north edge
                                         o + Vector2d(-4.9, -4.2)}); // 10 cm inside the west edge
    const StrayReturnsResult r = FindStrayReturns(slice, ring, PolygonConfig{});
    EXPECT_EQ(r.inside, 3u);
    EXPECT_NEAR(r.max_depth_m, 2.0, 1e-9);
    ASSERT_EQ(r.footprints.size(), 3u);
    const double w = PolygonConfig{}.point_shadow_half_angle_rad;
    for (const DetectedLine& f : r.footprints) {
        // Across the ray through the return, subtending +-w at the scanner.
        const Vector2d a = f.a_m - o, b = f.b_m - o, mid = 0.5 * (a + b);
        EXPECT_NEAR(mid.dot(b - a), 0.0, 1e-9);
        EXPECT_NEAR(std::acos(a.normalized().dot(b.normalized())), 2.0 * w, 1e-9);
        EXPECT_EQ(f.num_inliers, 1u);
    }
    PolygonConfig off;
    off.stray_return_depth_m = 0.0;
    EXPECT_EQ(FindStrayReturns(slice, ring, off).inside, 0u);
}

TEST(StrayReturns, OnlyTheNearestReturnOfABearingBinIsKeptAndTheFansApexBoundsNothing) {
    SliceViewpoint view;
    view.heading_rad = kPi / 2;  // fan over y > 0
    view.fan_rad = kPi;
    const auto ring =
        RingOf({Vector2d(0, 0), Vector2d(4, 0), Vector2d(4, 4), Vector2d(-4, 4), Vector2d(-4, 0)});
    const Slice2D slice = SliceOf(view, {Vector2d(0, 2), Vector2d(0, 3),  // one bin, 2 returns
                                         Vector2d(0, -2),                 // behind the scanner
                                         Vector2d(2, 0.5)});
    const StrayReturnsResult r = FindStrayReturns(slice, ring, PolygonConfig{});
    EXPECT_EQ(r.inside, 3u);
    ASSERT_EQ(r.footprints.size(), 2u);
    bool nearest_kept = false;
    for (const DetectedLine& f : r.footprints) {
        if (f.num_inliers == 2u) nearest_kept = std::abs(0.5 * (f.a_m + f.b_m).y() - 2.0) < 1e-9;
    }
    EXPECT_TRUE(nearest_kept);
}

/// A 12 x 9 m room split by a 0.4 m thick wall at y = 5 with a 1.4 m door (x 4.0 to 5.4), and
/// four 20 cm square posts: the jambs and posts are what lines miss.
const std::vector<Vector2d> kPosts{{3.0, 2.5}, {7.5, 3.5}, {6.0, 7.0}, {2.5, 7.5}};

test::Scene DoorScene() {
    test::Scene scene;
    test::AddLoop(scene, {{0, 0}, {12, 0}, {12, 9}, {0, 9}});
    test::AddPillar(scene, {2.0, 5.0}, {2.0, 0.2});
    test::AddPillar(scene, {8.7, 5.0}, {3.3, 0.2});
    for (const Vector2d& c : kPosts) test::AddPillar(scene, c, {0.1, 0.1});
    return scene;
}

/// Wall samples in view of the band (test::WallsInView, every 2 cm) within 10 m of the scanner,
/// where the returns in the band, about 1 deg apart, hit every 20 cm post, that lie inside the
/// polygon further from its boundary than 5 cm plus that spacing at their range.
int FalseFreeSamples(const test::InView& truth, const geometry::LabeledPolygon& polygon,
                     const Vector2d& scanner) {
    int count = 0;
    const auto& ring = polygon.outer.vertices;
    for (const Vector2d& p : truth.samples_m) {
        if ((p - scanner).norm() > 10.0 || !geometry::PointInPolygon(polygon, p)) continue;
        double to_boundary = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < ring.size(); ++i) {
            to_boundary = std::min(
                to_boundary, geometry::DistanceToSegment(p, ring[i], ring[(i + 1) % ring.size()]));
        }
        count += to_boundary > 0.05 + (p - scanner).norm() * geometry::DegToRad(1.0) ? 1 : 0;
    }
    return count;
}

TEST(StrayReturns, NoPolygonClaimsAWallAsFreeSpaceAndTheRuleIsWhatEnsuresIt) {
    const test::Scene scene = DoorScene();
    const geometry::ScannerGeometry g;
    const MappingConfig with = MappingConfig{};
    MappingConfig without = with;
    without.polygon.stray_return_depth_m = 0.0;
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> x(1.0, 11.0), y_south(1.0, 4.3), yaw(-kPi, kPi);
    int false_with = 0, false_without = 0, scans_with_strays = 0;
    double area_with = 0.0, area_without = 0.0;
    for (int trial = 0; trial < 16; ++trial) {
        geometry::Pose2 T;
        bool clear = false;
        while (!clear) {  // the robot (0.8 x 0.6 m) stands clear of the posts
            T = {x(rng), trial % 4 == 3 ? 5.7 + 0.5 * y_south(rng) : y_south(rng), yaw(rng)};
            clear = true;
            for (const Vector2d& c : kPosts) clear = clear && (c - T.Translation()).norm() > 0.8;
        }
        const auto cloud = test::SimulateScan(scene, T, g, 0.01, rng);
        const SliceViewpoint v = MakeViewpoint(geometry::ToIsometry3(T), g);
        const SliceScanResult a = ProcessSlice(cloud, v, SliceSpec{}, with);
        const SliceScanResult b = ProcessSlice(cloud, v, SliceSpec{}, without);
        ASSERT_TRUE(a.polygon.valid) << a.polygon.reason;
        ASSERT_TRUE(b.polygon.valid) << b.polygon.reason;
        EXPECT_TRUE(IsSimpleExact(a.polygon.polygon.outer.vertices));
        EXPECT_EQ(b.stray_returns, 0u);
        const test::InView truth =
            test::WallsInView(scene, T, g, SliceSpec{}, with.slice.max_range_m, 0.02);
        const int fa = FalseFreeSamples(truth, a.polygon.polygon, v.position_m);
        const int fb = FalseFreeSamples(truth, b.polygon.polygon, v.position_m);
        EXPECT_EQ(fa, 0) << "trial " << trial << " at " << T.x_m << ", " << T.y_m;
        false_with += fa;
        false_without += fb;
        scans_with_strays += a.stray_returns > 0 ? 1 : 0;
        area_with += a.polygon.area_m2;
        area_without += b.polygon.area_m2;
        // The rebuilt polygon has no stray return left.
        EXPECT_EQ(FindStrayReturns(a.slice, a.polygon.polygon.outer, with.polygon).inside, 0u);
    }
    std::printf("false-free wall samples: %d with the rule, %d without; %d of 16 scans had stray "
                "returns; area %.2f m^2 with, %.2f m^2 without\n",
                false_with, false_without, scans_with_strays, area_with, area_without);
    EXPECT_GT(false_without, 0) << "the scene no longer exercises the rule";
    EXPECT_GE(area_with, 0.97 * area_without) << "the rule removed more than false free space";
}

}  // namespace
}  // namespace ariadne::mapping
