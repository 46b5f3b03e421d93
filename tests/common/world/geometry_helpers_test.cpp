#include <gtest/gtest.h>

#include <random>

#include "geometry/Angles.hpp"
#include "world/Solids.hpp"
#include "world/Tessellation.hpp"
#include "world/WallGeometry.hpp"

namespace ariadne::world {
namespace {

double TrianglesArea(const geometry::Ring2& ring,
                     const std::vector<std::array<std::uint32_t, 3>>& tris) {
    double area = 0.0;
    for (const auto& t : tris) area += geometry::SignedArea({ring[t[0]], ring[t[1]], ring[t[2]]});
    return area;
}

TEST(Tessellation, EarClippingCoversSimplePolygons) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> radius(0.3, 1.0);
    for (int trial = 0; trial < 50; ++trial) {
        // Star-shaped (hence simple) polygons with 5..40 vertices, many of them concave.
        const int n = 5 + trial % 36;
        geometry::Ring2 ring;
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * std::numbers::pi * i / n;
            const double r = radius(rng);
            ring.emplace_back(r * std::cos(a), r * std::sin(a));
        }
        const auto tris = TriangulatePolygon(ring);
        ASSERT_EQ(tris.size(), static_cast<std::size_t>(n - 2));
        EXPECT_NEAR(TrianglesArea(ring, tris), geometry::SignedArea(ring), 1e-12);
        for (const auto& t : tris)
            EXPECT_GT(geometry::SignedArea({ring[t[0]], ring[t[1]], ring[t[2]]}), 0.0);
    }
}

TEST(Tessellation, PrismFacesPointOutAndCloseTheSolid) {
    PrismSolid prism{{{0, 0}, {2, 0}, {2, 1}, {1, 0.5}, {0, 1}}, 0.5, 1.5};
    TriangleMesh mesh;
    AppendPrism(prism, 0, mesh);
    EXPECT_EQ(mesh.TriangleCount(), 5u * 2 + 2 * 3);
    // Divergence theorem: sum of (centroid . normal) * area / 3 = volume.
    double volume = 0.0;
    for (std::size_t i = 0; i < mesh.TriangleCount(); ++i) {
        const auto& t = mesh.triangles[i];
        const Eigen::Vector3d c =
            (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
        volume += c.dot(mesh.Normal(i)) * mesh.Area(i) / 3.0;
    }
    EXPECT_NEAR(volume, geometry::SignedArea(prism.outline) * 1.0, 1e-12);
}

TEST(Solids, MinAreaBoxFindsARotatedRectangle) {
    geometry::OrientedBox truth;
    truth.center_xy = {3.0, -1.0};
    truth.half_extent = {1.5, 0.4};
    truth.yaw_rad = geometry::DegToRad(25.0);
    std::vector<Eigen::Vector2d> points;
    for (const auto& c : geometry::FootprintCorners(truth)) points.push_back(c);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 200; ++i) {  // interior points must not change it
        points.push_back(truth.center_xy + Eigen::Rotation2Dd(truth.yaw_rad) *
                                               Eigen::Vector2d(1.5 * u(rng), 0.4 * u(rng)));
    }
    const geometry::OrientedBox box = MinAreaBox(points, 0.0, 1.0);
    EXPECT_NEAR(box.half_extent.x(), 1.5, 1e-9);
    EXPECT_NEAR(box.half_extent.y(), 0.4, 1e-9);
    EXPECT_NEAR(box.yaw_rad, truth.yaw_rad, 1e-9);
    EXPECT_NEAR((box.center_xy - truth.center_xy).norm(), 0.0, 1e-9);
}

TEST(Solids, TriangleBoxSeparatingAxes) {
    geometry::OrientedBox box;
    box.half_extent = {1.0, 0.5};
    box.yaw_rad = geometry::DegToRad(45.0);
    box.z_min_m = 0.0;
    box.z_max_m = 1.0;
    // Triangle through the box.
    EXPECT_TRUE(TriangleIntersectsBox({-3, 0, 0.5}, {3, 0.1, 0.5}, {0, 3, 0.5}, box));
    // Above it.
    EXPECT_FALSE(TriangleIntersectsBox({-3, 0, 1.5}, {3, 0.1, 1.5}, {0, 3, 1.5}, box));
    // Beside the rotated box's corner: the box's AABB overlaps, the box itself does not.
    EXPECT_FALSE(TriangleIntersectsBox({0.9, 0.9, 0}, {2, 0.9, 0}, {0.9, 2, 1}, box));
    // A huge triangle with the box entirely on one side of its plane only by an edge axis.
    EXPECT_TRUE(TriangleIntersectsBox({-10, -10, 0.2}, {10, -10, 0.2}, {0, 10, 0.9}, box));
}

TEST(Solids, CirclePolygonHasTheMeanRadius) {
    const int n = CircleSegments(0.4, 0.001);
    EXPECT_GE(n, 16);
    const geometry::Ring2 ring = CirclePolygon({1.0, 2.0}, 0.4, n);
    const double vertex_r = (ring[0] - Eigen::Vector2d(1.0, 2.0)).norm();
    const double chord_r = (0.5 * (ring[0] + ring[1]) - Eigen::Vector2d(1.0, 2.0)).norm();
    EXPECT_NEAR(0.5 * (vertex_r + chord_r), 0.4, 1e-12);
    EXPECT_LE(vertex_r - 0.4, 0.001);
}

TEST(WallGeometry, MitredCornersLeaveNeitherGapNorOverlap) {
    WallsSpec walls;
    walls.points = {{0, 0}, {4, 0}, {4, 3}, {1, 5}};
    walls.height_m = 2.0;
    walls.thickness_m = 0.3;
    const auto pieces = WallPieces(walls);
    ASSERT_EQ(pieces.size(), 3u);
    double area = 0.0;
    for (const auto& p : pieces) area += geometry::SignedArea(p.outline);
    const double length = 4.0 + 3.0 + std::hypot(3.0, 2.0);
    EXPECT_NEAR(area, length * 0.3, 1e-9);  // mitred trapezoids: each exactly length * thickness
    // Neighbouring pieces share their joint edge exactly.
    EXPECT_EQ(pieces[0].outline[1], pieces[1].outline[0]);
    EXPECT_EQ(pieces[0].outline[2], pieces[1].outline[3]);
    // Next to the outer corner (4.15, -0.15), on piece 0's side of the miter line x + y = 4.
    EXPECT_TRUE(Contains(pieces[0], {4.14, -0.145, 1.0}));
    EXPECT_FALSE(Contains(pieces[1], {4.14, -0.145, 1.0}));
    EXPECT_TRUE(Contains(pieces[1], {4.145, -0.14 + 0.01, 1.0}));
}

TEST(WallGeometry, OpeningsSplitTheSlab) {
    WallsSpec walls;
    walls.points = {{0, 0}, {10, 0}};
    walls.height_m = 3.0;
    walls.thickness_m = 0.2;
    walls.openings = {{0, 2.0, 1.0, 0.0, 2.2}, {0, 5.0, 2.0, 1.0, 2.0}, {0, 6.0, 2.0, 0.5, 1.5}};
    const auto pieces = WallPieces(walls);
    // [..2] full, [2,3] above door, [3,5] full, [5,6] below+above window 1, [6,7] both windows
    // overlap: 0..0.5 and 2..3, [7,8] window 2 only: 0..0.5, 1.5..3, [8..] full.
    double volume = 0.0;
    for (const auto& p : pieces)
        volume += geometry::SignedArea(p.outline) * (p.z_max_m - p.z_min_m);
    const double removed = 1.0 * 2.2 + 1.0 * 1.0 + 1.0 * 1.5 + 1.0 * 1.0;
    EXPECT_NEAR(volume, (10.0 * 3.0 - removed) * 0.2, 1e-9);
    int above_door = 0;
    for (const auto& p : pieces) {
        const double x = 0.5 * (p.outline[0].x() + p.outline[1].x());
        if (x > 2.0 && x < 3.0) {
            ++above_door;
            EXPECT_DOUBLE_EQ(p.z_min_m, 2.2);
        }
    }
    EXPECT_EQ(above_door, 1);
}

}  // namespace
}  // namespace ariadne::world
