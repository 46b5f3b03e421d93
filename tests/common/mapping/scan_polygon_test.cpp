#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "geometry/Angles.hpp"
#include "mapping/RingCheck.hpp"
#include "mapping/ScanPolygon.hpp"

namespace ariadne::mapping {
namespace {

using Eigen::Vector2d;
using geometry::EdgeLabel;
constexpr double kPi = std::numbers::pi;

DetectedLine Line(Vector2d a, Vector2d b) {
    DetectedLine l;
    l.a_m = a;
    l.b_m = b;
    l.num_inliers = 10;
    return l;
}

SliceViewpoint Fan(Vector2d position = Vector2d::Zero(), double heading = 0.0, double fan = kPi) {
    return {position, heading, fan};
}

double Shoelace(const std::vector<Vector2d>& ring) {
    double twice = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        twice += ring[i].x() * ring[(i + 1) % ring.size()].y() -
                 ring[(i + 1) % ring.size()].x() * ring[i].y();
    }
    return 0.5 * twice;
}

/// The ring with its bearings around the viewpoint non-decreasing (star-shaped construction).
void ExpectBearingsMonotone(const ScanPolygonResult& r, const SliceViewpoint& v) {
    const auto& ring = r.polygon.outer.vertices;
    int wraps = 0;
    double previous = 0.0;
    bool have_previous = false;
    for (std::size_t i = 0; i <= ring.size(); ++i) {
        const Vector2d d = ring[i % ring.size()] - v.position_m;
        if (d.norm() < 1e-9) {  // the apex
            have_previous = false;
            continue;
        }
        const double phi = geometry::WrapToPi(std::atan2(d.y(), d.x()) - v.heading_rad);
        if (have_previous && phi < previous - 1e-9) ++wraps;
        previous = phi;
        have_previous = true;
    }
    EXPECT_LE(wraps, v.fan_rad >= 2 * kPi ? 1 : 0);
}

TEST(ScanPolygon, NoLinesGivesEmptyPolygonWithReason) {
    const auto r = BuildScanPolygon({}, Fan(), PolygonConfig{});
    EXPECT_FALSE(r.valid);
    EXPECT_FALSE(r.reason.empty());
    EXPECT_TRUE(r.polygon.outer.vertices.empty());
}

TEST(ScanPolygon, OneLineGivesTriangleWithTheScannerAsApex) {
    const auto r = BuildScanPolygon({Line({2, 1}, {2, -1})}, Fan(), PolygonConfig{});
    ASSERT_TRUE(r.valid) << r.reason;
    ASSERT_EQ(r.polygon.outer.vertices.size(), 3u);
    EXPECT_NEAR(r.area_m2, 2.0, 1e-9);
    EXPECT_NEAR(r.seen_length_m, 2.0, 1e-9);
    EXPECT_NEAR(r.unseen_length_m, 2.0 * std::sqrt(5.0), 1e-9);
    EXPECT_EQ(r.polygon.outer.vertices[0], Vector2d::Zero());
    EXPECT_EQ(r.polygon.outer.labels[0], EdgeLabel::kUnseen);
    EXPECT_EQ(r.polygon.outer.labels[1], EdgeLabel::kSeen);
    EXPECT_EQ(r.polygon.outer.labels[2], EdgeLabel::kUnseen);
    EXPECT_EQ(r.edge_line[1], 0);
}

TEST(ScanPolygon, NearerLineHidesTheOverlappingPartOfAFartherOne) {
    const auto r = BuildScanPolygon({Line({4, -2}, {4, 2}), Line({2, -0.5}, {2, 0.5})}, Fan(),
                                    PolygonConfig{});
    ASSERT_TRUE(r.valid) << r.reason;
    const std::vector<Vector2d> expected{{0, 0},   {4, -2}, {4, -1}, {2, -0.5},
                                         {2, 0.5}, {4, 1},  {4, 2}};
    ASSERT_EQ(r.polygon.outer.vertices.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_NEAR((r.polygon.outer.vertices[i] - expected[i]).norm(), 0.0, 1e-9) << i;
    }
    EXPECT_NEAR(r.seen_length_m, 3.0, 1e-9);
    EXPECT_NEAR(r.area_m2, Shoelace(expected), 1e-9);
    EXPECT_EQ(r.lines_hidden, 0u);
}

TEST(ScanPolygon, CrossingLinesAreCutAtTheCrossing) {
    const auto r =
        BuildScanPolygon({Line({2, -1}, {4, 1}), Line({4, -1}, {2, 1})}, Fan(), PolygonConfig{});
    ASSERT_TRUE(r.valid) << r.reason;
    const std::vector<Vector2d> expected{{0, 0}, {2, -1}, {3, 0}, {2, 1}};
    ASSERT_EQ(r.polygon.outer.vertices.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_NEAR((r.polygon.outer.vertices[i] - expected[i]).norm(), 0.0, 1e-9) << i;
    }
    EXPECT_NEAR(r.seen_length_m, 2.0 * std::sqrt(2.0), 1e-9);
}

TEST(ScanPolygon, WhollyHiddenLineIsCounted) {
    const auto r = BuildScanPolygon({Line({2, -1}, {2, 1}), Line({4, -0.5}, {4, 0.5})}, Fan(),
                                    PolygonConfig{});
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.lines_hidden, 1u);
    EXPECT_NEAR(r.seen_length_m, 2.0, 1e-9);
}

TEST(ScanPolygon, LinesBeyondTheFanAreClippedToIt) {
    // A wall beside and behind the scanner: only the part within 90 + 5 degrees counts.
    PolygonConfig config;
    const auto r = BuildScanPolygon({Line({3, 2}, {-3, 2}), Line({3, -2}, {3, 2})}, Fan(), config);
    ASSERT_TRUE(r.valid) << r.reason;
    const double limit = 0.5 * kPi + config.fan_margin_rad;
    for (const Vector2d& v : r.polygon.outer.vertices) {
        if (v.norm() > 1e-9) {
            EXPECT_LE(std::atan2(v.y(), v.x()), limit + 1e-9);
        }
    }
    EXPECT_NEAR(r.seen_length_m, 4.0 + 3.0 + 2.0 * std::tan(config.fan_margin_rad), 1e-9);
    ExpectBearingsMonotone(r, Fan());
}

TEST(ScanPolygon, FullCircleInAConvexRoomIsTheRoom) {
    const std::vector<Vector2d> c{{-2, -1.5}, {4, -1.5}, {4, 2.5}, {-2, 2.5}};
    std::vector<DetectedLine> walls;
    for (int i = 0; i < 4; ++i) walls.push_back(Line(c[i], c[(i + 1) % 4]));
    for (double heading : {0.0, 1.0, kPi, -2.5}) {
        const SliceViewpoint v = Fan({0.3, 0.2}, heading, 2 * kPi);
        const auto r = BuildScanPolygon(walls, v, PolygonConfig{});
        ASSERT_TRUE(r.valid) << r.reason;
        EXPECT_NEAR(r.area_m2, 24.0, 1e-9);
        EXPECT_NEAR(r.seen_length_m, 20.0, 1e-9);
        EXPECT_NEAR(r.unseen_length_m, 0.0, 1e-9);
        ExpectBearingsMonotone(r, v);
    }
}

TEST(ScanPolygon, FullCircleWithOneLineClosesAroundTheScanner) {
    const SliceViewpoint v = Fan({0, 0}, 0.0, 2 * kPi);
    const auto r = BuildScanPolygon({Line({-2, 1}, {-2, -1})}, v, PolygonConfig{});  // behind
    ASSERT_TRUE(r.valid) << r.reason;
    EXPECT_TRUE(IsSimpleExact(r.polygon.outer.vertices));
    EXPECT_NEAR(r.seen_length_m, 2.0, 1e-9);  // cut at the backward ray, still one straight wall
    ExpectBearingsMonotone(r, v);
}

TEST(ScanPolygon, RadialLineKeepsOnlyItsNearestPoint) {
    const auto r =
        BuildScanPolygon({Line({4, -2}, {4, 2}), Line({1, 0.0}, {3, 0.0})}, Fan(), PolygonConfig{});
    ASSERT_TRUE(r.valid) << r.reason;
    EXPECT_EQ(r.lines_radial, 1u);
    bool has_near_point = false;
    for (const Vector2d& v : r.polygon.outer.vertices)
        has_near_point |= (v - Vector2d(1, 0)).norm() < 1e-9;
    EXPECT_TRUE(has_near_point);
}

TEST(ScanPolygon, LinePassingThroughTheScannerIsDropped) {
    const auto r = BuildScanPolygon({Line({-1, 0.01}, {1, 0.01}), Line({3, -1}, {3, 1})}, Fan(),
                                    PolygonConfig{});
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.lines_near, 1u);
    EXPECT_NEAR(r.seen_length_m, 2.0, 1e-9);
}

TEST(ScanPolygon, LineOfLengthZeroBecomesAVertexWithItsShadow) {
    PolygonConfig config;
    DetectedLine leg = Line({2, 0}, {2, 0});
    const auto r = BuildScanPolygon({Line({4, -2}, {4, 2}), leg}, Fan(), config);
    ASSERT_TRUE(r.valid) << r.reason;
    const auto& ring = r.polygon.outer;
    std::size_t at = ring.vertices.size();
    for (std::size_t i = 0; i < ring.vertices.size(); ++i) {
        if ((ring.vertices[i] - Vector2d(2, 0)).norm() < 1e-12) at = i;
    }
    ASSERT_LT(at, ring.vertices.size());
    EXPECT_EQ(ring.labels[at], EdgeLabel::kUnseen);
    EXPECT_EQ(ring.labels[(at + ring.vertices.size() - 1) % ring.vertices.size()],
              EdgeLabel::kUnseen);
    EXPECT_NEAR(r.seen_length_m, 4.0 - 2.0 * 4.0 * std::tan(config.point_shadow_half_angle_rad),
                1e-9);
}

TEST(ScanPolygon, CollinearLinesWithADoorBetweenThem) {
    const auto r = BuildScanPolygon({Line({3, -2}, {3, -0.45}), Line({3, 0.45}, {3, 2})}, Fan(),
                                    PolygonConfig{});
    ASSERT_TRUE(r.valid) << r.reason;
    EXPECT_NEAR(r.seen_length_m, 3.1, 1e-9);
    EXPECT_NEAR(r.area_m2, 6.0, 1e-9);  // the door's chord lies on the wall line
    EXPECT_TRUE(IsSimpleExact(r.polygon.outer.vertices));
}

TEST(ScanPolygon, DuplicatedLinesChangeNothing) {
    const std::vector<DetectedLine> once{Line({3, -2}, {3, 2}), Line({1, 2.5}, {2.5, 2.5})};
    std::vector<DetectedLine> twice = once;
    twice.insert(twice.end(), once.begin(), once.end());
    twice.push_back(Line({3, 2}, {3, -2}));  // reversed copy
    const auto a = BuildScanPolygon(once, Fan(), PolygonConfig{});
    const auto b = BuildScanPolygon(twice, Fan(), PolygonConfig{});
    ASSERT_TRUE(a.valid && b.valid);
    EXPECT_NEAR(a.area_m2, b.area_m2, 1e-12);
    EXPECT_NEAR(a.seen_length_m, b.seen_length_m, 1e-12);
}

/// Whatever the lines, a valid polygon is simple, counter-clockwise, star-shaped around the
/// scanner, and every seen edge lies on one of the lines.
TEST(ScanPolygon, RandomLinesAlwaysGiveAValidStarShapedPolygon) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> coord(-8.0, 8.0), unit(0.0, 1.0);
    int valid = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const SliceViewpoint v =
            Fan({coord(rng) * 0.1, coord(rng) * 0.1}, coord(rng), trial % 3 == 0 ? 2 * kPi : kPi);
        std::vector<DetectedLine> lines;
        const int n = 1 + static_cast<int>(unit(rng) * 30);
        for (int k = 0; k < n; ++k) {
            const Vector2d a(coord(rng), coord(rng));
            const double kind = unit(rng);
            if (kind < 0.15)
                lines.push_back(Line(a, a));  // cluster
            else if (kind < 0.25 && !lines.empty())
                lines.push_back(lines.back());  // duplicate
            else if (kind < 0.30)
                lines.push_back(Line(a, v.position_m + 1.5 * (a - v.position_m)));  // radial
            else
                lines.push_back(Line(a, a + Vector2d(coord(rng), coord(rng)) * 0.4));
        }
        const auto r = BuildScanPolygon(lines, v, PolygonConfig{});
        if (!r.valid) {
            EXPECT_FALSE(r.reason.empty());
            EXPECT_EQ(r.reason.find("non-simple"), std::string::npos) << "trial " << trial;
            continue;
        }
        ++valid;
        const auto& ring = r.polygon.outer;
        // Exact predicates: geometry::IsSimple's floating-point ones can call collinear, disjoint
        // edges crossing.
        ASSERT_TRUE(IsSimpleExact(ring.vertices)) << "trial " << trial;
        EXPECT_GT(geometry::SignedArea(ring.vertices), 0.0);
        ExpectBearingsMonotone(r, v);
        for (std::size_t i = 0; i < ring.vertices.size(); ++i) {
            if (ring.labels[i] != EdgeLabel::kSeen) continue;
            const DetectedLine& l = lines[static_cast<std::size_t>(r.edge_line[i])];
            EXPECT_LT(geometry::DistanceToSegment(ring.vertices[i], l.a_m, l.b_m), 1e-7);
            EXPECT_LT(geometry::DistanceToSegment(ring.vertices[(i + 1) % ring.vertices.size()],
                                                  l.a_m, l.b_m),
                      1e-7);
        }
    }
    EXPECT_GT(valid, 300);
}

}  // namespace
}  // namespace ariadne::mapping
