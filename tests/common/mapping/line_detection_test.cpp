#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Polygon2.hpp"
#include "mapping/LineDetection.hpp"
#include "mapping/LineFit.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Vector2d;
constexpr double kPi = std::numbers::pi;

std::vector<DetectedLine> Positive(const LineDetectionResult& r) {
    std::vector<DetectedLine> out;
    for (const auto& l : r.lines) {
        if (!l.IsPoint()) out.push_back(l);
    }
    return out;
}

/// The detected line whose endpoints best match a-b (in either order), and that distance.
double EndpointError(const std::vector<DetectedLine>& lines, const Vector2d& a, const Vector2d& b) {
    double best = 1e9;
    for (const auto& l : lines) {
        best = std::min(best, std::max((l.a_m - a).norm(), (l.b_m - b).norm()));
        best = std::min(best, std::max((l.a_m - b).norm(), (l.b_m - a).norm()));
    }
    return best;
}

TEST(LineFit, ExactPointsGiveTheirLine) {
    std::vector<Vector2d> points;
    for (int i = 0; i < 20; ++i) points.push_back(Vector2d(1, 2) + i * 0.1 * Vector2d(0.6, 0.8));
    const LineFit fit = FitLine(points);
    EXPECT_NEAR(std::abs(fit.direction.dot(Vector2d(0.6, 0.8))), 1.0, 1e-12);
    EXPECT_NEAR(fit.rms_m, 0.0, 1e-12);
    EXPECT_EQ(fit.count, 20u);
}

/// A rectangular room seen all around by a noisy 2D scanner from several places: four lines,
/// their endpoints at the corners.
TEST(LineDetection, RoomWallsAreFoundWithCornersFromManyViewpoints) {
    test::Scene scene;
    const std::vector<Vector2d> c{{-3, -2}, {3, -2}, {3, 2}, {-3, 2}};
    test::AddLoop(scene, c);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 10; ++trial) {
        const SliceViewpoint v{{1.5 * u(rng), 1.0 * u(rng)}, kPi * u(rng), 2 * kPi};
        const Slice2D slice = test::SimulateSlice(scene, v, 720, 0.01, rng);
        const auto lines = Positive(DetectLines(slice, LineDetectionConfig{}));
        ASSERT_EQ(lines.size(), 4u) << "trial " << trial;
        for (int k = 0; k < 4; ++k) {
            EXPECT_LT(EndpointError(lines, c[k], c[(k + 1) % 4]), 0.05)
                << "trial " << trial << " wall " << k;
        }
        for (const auto& l : lines) EXPECT_LT(l.rms_m, 0.02);
    }
}

TEST(LineDetection, DoorSplitsAWallIntoTwoCollinearLines) {
    test::Scene scene;
    scene.walls.push_back({{3, -2}, {3, -0.45}});
    scene.walls.push_back({{3, 0.45}, {3, 2}});
    std::mt19937 rng(2);
    const Slice2D slice = test::SimulateSlice(scene, SliceViewpoint{}, 361, 0.005, rng);
    const auto lines = Positive(DetectLines(slice, LineDetectionConfig{}));
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_LT(EndpointError(lines, {3, -2}, {3, -0.45}), 0.05);
    EXPECT_LT(EndpointError(lines, {3, 0.45}, {3, 2}), 0.05);
}

/// A 181-ray fan (1 deg) sees a wall 25 m away with returns 0.44 m apart, more than max_gap_m,
/// and a pitched scanner's thin slice band loses some of them. The wall is still one fit (the
/// gap test is angular at range), while a 0.9 m door 8.5 m away (4 deg) still splits its wall.
/// Where two returns are lost together the gap (0.88 m) is wider than max_seen_gap_m: the fit
/// comes in collinear pieces, and the polygon joins them by unseen edges.
TEST(LineDetection, FarWallSampledAtTheAngularStepIsOneLineAndNearDoorsStayOpen) {
    test::Scene scene;
    scene.walls.push_back({{25, -8}, {25, 5}});
    scene.walls.push_back({{1, 6}, {5.55, 6}});
    scene.walls.push_back({{6.45, 6}, {12, 6}});
    std::mt19937 rng(9);
    const Slice2D slice = test::SimulateSlice(scene, SliceViewpoint{}, 181, 0.01, rng);
    // Every fifth return of the far wall is lost, as in a 0.1 m band at 25 m.
    Slice2D thinned = slice;
    thinned.points_m.clear();
    thinned.bearing_rad.clear();
    thinned.range_m.clear();
    int far = 0;
    for (std::size_t i = 0; i < slice.points_m.size(); ++i) {
        if (slice.points_m[i].x() > 20.0 && (far++ % 5) == 4) continue;
        thinned.points_m.push_back(slice.points_m[i]);
        thinned.bearing_rad.push_back(slice.bearing_rad[i]);
        thinned.range_m.push_back(slice.range_m[i]);
    }
    const auto lines = Positive(DetectLines(thinned, LineDetectionConfig{}));
    // The far wall's pieces: on the wall, disjoint, together spanning it end to end.
    double lo = 1e9, hi = -1e9, covered = 0.0;
    int far_lines = 0;
    for (const auto& l : lines) {
        if (l.a_m.x() < 20.0) continue;
        ++far_lines;
        EXPECT_NEAR(l.a_m.x(), 25.0, 0.05);
        EXPECT_NEAR(l.b_m.x(), 25.0, 0.05);
        lo = std::min({lo, l.a_m.y(), l.b_m.y()});
        hi = std::max({hi, l.a_m.y(), l.b_m.y()});
        covered += l.Length();
    }
    EXPECT_GE(far_lines, 1);
    EXPECT_LT(std::abs(lo - -8.0), 1.0);
    EXPECT_LT(std::abs(hi - 5.0), 1.0);
    EXPECT_LE(covered, hi - lo + 1e-6) << "the pieces overlap";
    // One line when wide gaps may count as seen (the behaviour before max_seen_gap_m).
    LineDetectionConfig all_seen;
    all_seen.max_seen_gap_m = 1e9;
    const auto whole = Positive(DetectLines(thinned, all_seen));
    int far_whole = 0;
    for (const auto& l : whole) far_whole += l.a_m.x() > 20.0;
    EXPECT_EQ(far_whole, 1);
    EXPECT_LT(EndpointError(whole, {25, -8}, {25, 5}), 1.0);
    EXPECT_LT(EndpointError(lines, {1, 6}, {5.55, 6}), 0.7);
    EXPECT_LT(EndpointError(lines, {6.45, 6}, {12, 6}), 0.7);
    // Gaps measured in metres alone (the behaviour before max_gap_angle_rad): the far wall is lost.
    LineDetectionConfig metric_only;
    metric_only.max_gap_angle_rad = 0.0;
    int far_metric = 0;
    for (const auto& l : Positive(DetectLines(thinned, metric_only)))
        far_metric += l.a_m.x() > 20.0;
    EXPECT_EQ(far_metric, 0);
}

/// A corridor wall 0.75 m to the side with a 1 m office door 8 m ahead: the door subtends 0.6 deg,
/// far under max_gap_angle_rad, but rays through it return from the office's side wall, so the
/// wall is not bridged across it. Without that check (the behaviour before see_through_depth_m)
/// it was one line and the door vanished from the map.
TEST(LineDetection, DoorAtAGrazingAngleStaysOpenWhereRaysPassThroughIt) {
    test::Scene scene;
    scene.walls.push_back({{1, 0.75}, {8, 0.75}});
    scene.walls.push_back({{9, 0.75}, {20, 0.75}});
    scene.walls.push_back({{12, 0.75}, {12, 4.0}});  // the office's far side wall
    int split = 0, bridged = 0, split_by_pieces = 0;
    for (int trial = 0; trial < 10; ++trial) {
        std::mt19937 rng(100 + trial);
        std::uniform_real_distribution<double> jitter(-0.3, 0.3);
        SliceViewpoint v;
        v.position_m = {jitter(rng), 0.1 * jitter(rng)};
        const Slice2D slice = test::SimulateSlice(scene, v, 721, 0.01, rng);
        const auto count_wall = [](const std::vector<DetectedLine>& lines) {
            int n = 0;
            for (const auto& l : lines) {
                n += std::abs(l.a_m.y() - 0.75) < 0.05 && std::abs(l.b_m.y() - 0.75) < 0.05 &&
                     std::max(l.a_m.x(), l.b_m.x()) > 7.0;
            }
            return n;
        };
        const auto lines = Positive(DetectLines(slice, LineDetectionConfig{}));
        EXPECT_EQ(count_wall(lines), 2) << "trial " << trial;
        // The door's edges are line ends (within the 0.5 m the returns lie apart there).
        const auto has_end_near = [&](const Vector2d& p) {
            return std::any_of(lines.begin(), lines.end(), [&](const DetectedLine& l) {
                return std::min((l.a_m - p).norm(), (l.b_m - p).norm()) < 0.5;
            });
        };
        EXPECT_TRUE(has_end_near({8, 0.75}) && has_end_near({9, 0.75})) << "trial " << trial;
        split += count_wall(lines) == 2;
        LineDetectionConfig blind;
        blind.see_through_depth_m = 1e9;
        blind.max_seen_gap_m = 1e9;
        bridged += count_wall(Positive(DetectLines(slice, blind))) == 1;
        // Without the see-through check the 1 m gap is still wider than max_seen_gap_m, so
        // the wall comes in pieces on one fit and the door stays open all the same.
        LineDetectionConfig pieces;
        pieces.see_through_depth_m = 1e9;
        split_by_pieces += count_wall(Positive(DetectLines(slice, pieces))) >= 2;
    }
    EXPECT_EQ(split, 10);
    EXPECT_EQ(bridged, 10) << "the door no longer needs the see-through check";
    EXPECT_EQ(split_by_pieces, 10);
}

/// A corridor wall 1.25 m to the side with a 0.9 m door 10.6-11.5 m ahead: the 1 deg fan's
/// returns lie 1.7 m apart along the wall there (the 7 and 6 deg rays, at 10.2 and 11.9 m from
/// the scanner), and from these viewpoints (moved along the corridor by up to 0.35 m) no ray
/// passes through the door at all, so the see-through check cannot fire. The gap is wider than
/// max_seen_gap_m, so the wall comes in pieces and no seen line covers the door: the polygon
/// crosses it with an unseen edge. Wide gaps counted as seen (the behaviour before
/// max_seen_gap_m) closed it.
TEST(LineDetection, DoorNoRayPassesThroughIsNotSeenWall) {
    test::Scene scene;
    scene.walls.push_back({{0.5, 1.25}, {10.6, 1.25}});
    scene.walls.push_back({{11.5, 1.25}, {24, 1.25}});
    scene.walls.push_back({{11.5, 1.25}, {11.5, 5.0}});  // the office's far side wall
    scene.walls.push_back({{0.5, -1.25}, {24, -1.25}});
    const auto covers_door = [](const std::vector<DetectedLine>& lines) {
        return std::any_of(lines.begin(), lines.end(), [](const DetectedLine& l) {
            return std::abs(l.a_m.y() - 1.25) < 0.05 && std::abs(l.b_m.y() - 1.25) < 0.05 &&
                   std::min(l.a_m.x(), l.b_m.x()) < 10.8 && std::max(l.a_m.x(), l.b_m.x()) > 11.3;
        });
    };
    int blind_views = 0, closed_before = 0;
    for (int trial = 0; trial < 12; ++trial) {
        std::mt19937 rng(300 + trial);
        std::uniform_real_distribution<double> along(-0.35, 0.35);
        SliceViewpoint v;
        v.position_m = {along(rng), 0.0};
        const Slice2D slice = test::SimulateSlice(scene, v, 181, 0.01, rng);
        const bool ray_through = std::any_of(
            slice.points_m.begin(), slice.points_m.end(),
            [](const Vector2d& p) { return p.y() > 1.3 || (p.x() > 10.6 && p.x() < 11.5); });
        if (ray_through) continue;  // the see-through check's case (test above)
        ++blind_views;
        EXPECT_FALSE(covers_door(Positive(DetectLines(slice, LineDetectionConfig{}))))
            << "trial " << trial;
        LineDetectionConfig all_seen;
        all_seen.max_seen_gap_m = 1e9;
        closed_before += covers_door(Positive(DetectLines(slice, all_seen))) ? 1 : 0;
    }
    EXPECT_GE(blind_views, 10) << "too few viewpoints with no ray through the door";
    EXPECT_EQ(closed_before, blind_views);
}

TEST(LineDetection, ThinPillarBecomesALineOfLengthZero) {
    test::Scene scene;
    test::AddLoop(scene, {{-1, -3}, {5, -3}, {5, 3}, {-1, 3}});
    test::AddPillar(scene, {2.0, 0.5}, {0.02, 0.02});
    std::mt19937 rng(4);
    const Slice2D slice = test::SimulateSlice(scene, SliceViewpoint{}, 721, 0.003, rng);
    const auto result = DetectLines(slice, LineDetectionConfig{});
    int points_near_pillar = 0;
    for (const auto& l : result.lines) {
        if (l.IsPoint() && (l.a_m - Vector2d(2.0, 0.5)).norm() < 0.05) ++points_near_pillar;
    }
    EXPECT_EQ(points_near_pillar, 1);
    EXPECT_EQ(Positive(result).size(), 3u);  // the three walls in view
}

TEST(LineDetection, NoPointsGiveNoLines) {
    const auto r = DetectLines(Slice2D{}, LineDetectionConfig{});
    EXPECT_TRUE(r.lines.empty());
    EXPECT_EQ(r.hough_points, 0u);
}

TEST(LineDetection, OneWallGivesOneLine) {
    test::Scene scene;
    scene.walls.push_back({{2, -3}, {5, 1}});
    std::mt19937 rng(6);
    const auto lines = Positive(DetectLines(
        test::SimulateSlice(scene, SliceViewpoint{}, 181, 0.01, rng), LineDetectionConfig{}));
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_LT(EndpointError(lines, {2, -3}, {5, 1}), 0.1);
}

TEST(LineDetection, DuplicatedPointsChangeNothing) {
    test::Scene scene;
    test::AddLoop(scene, {{-2, -2}, {4, -2}, {4, 2}, {-2, 2}});
    std::mt19937 rng(8);
    const SliceViewpoint v{Vector2d::Zero(), 0.0, 2 * kPi};
    const Slice2D once = test::SimulateSlice(scene, v, 360, 0.0, rng);
    Slice2D thrice = once;
    for (int copy = 0; copy < 2; ++copy) {
        thrice.points_m.insert(thrice.points_m.end(), once.points_m.begin(), once.points_m.end());
    }
    const auto a = Positive(DetectLines(once, LineDetectionConfig{}));
    const auto b = Positive(DetectLines(thrice, LineDetectionConfig{}));
    ASSERT_EQ(a.size(), b.size());
    for (const auto& l : a) EXPECT_LT(EndpointError(b, l.a_m, l.b_m), 1e-9);
}

TEST(LineDetection, CornersSnapOntoTheIntersection) {
    std::vector<DetectedLine> lines(3);
    lines[0].a_m = {0, 0.05}, lines[0].b_m = {0, 3};  // stops 5 cm short of the corner
    lines[1].a_m = {0.04, 0}, lines[1].b_m = {3, 0};
    lines[2].a_m = {3.1, 0.02}, lines[2].b_m = {6, 0.02};  // nearly parallel to line 1: no corner
    SnapCorners(lines, LineDetectionConfig{});
    EXPECT_NEAR((lines[0].a_m - Vector2d(0, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((lines[1].a_m - Vector2d(0, 0)).norm(), 0.0, 1e-12);
    EXPECT_EQ(lines[1].b_m, Vector2d(3, 0));
    EXPECT_EQ(lines[2].a_m, Vector2d(3.1, 0.02));
}

TEST(LineDetection, ClustersAreSplitAndSmallOnesDropped) {
    LineDetectionConfig config;
    std::vector<Vector2d> points{{5, 5}};  // alone: below min_cluster_points
    for (int i = 0; i < 5; ++i) points.emplace_back(1.0 + 0.01 * i, 1.0);
    for (int i = 0; i < 40; ++i) {  // an arc 1.2 m long, points 3 cm apart
        const double a = 0.03 * i;
        points.emplace_back(3.0 + std::cos(a), std::sin(a));
    }
    const ClusterResult r = ClusterPoints(points, config);
    EXPECT_EQ(r.unclustered, 1u);
    int small = 0, arc_parts = 0;
    for (const auto& p : r.points) {
        EXPECT_TRUE(p.IsPoint());
        if ((p.a_m - Vector2d(1.02, 1.0)).norm() < 0.01)
            ++small;
        else
            ++arc_parts;
    }
    EXPECT_EQ(small, 1);
    EXPECT_GE(arc_parts, 8);  // 1.2 m of arc in parts of at most 0.15 m
}

}  // namespace
}  // namespace ariadne::mapping
