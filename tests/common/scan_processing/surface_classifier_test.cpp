#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/Angles.hpp"
#include "scan_processing/SliceProfile.hpp"
#include "scan_processing/SurfaceClassifier.hpp"

namespace ariadne::scan_processing {
namespace {

constexpr int kSlices = 256;

// The field of view of the default scanner (pitch -60..60 deg, 256 slices), level frame = robot.
FieldOfViewTop Fov() {
    return MakeFieldOfViewTop(RayModel(geometry::ScannerGeometry{}), Eigen::Isometry3d::Identity());
}

// A planar rectangle centre +- half_u * u +- half_v * v sampled by lines along u (one per
// 5 cm of v), described as a surface seen from `viewpoint`. Lines are appended to `lines`.
Surface Rectangle(const Eigen::Vector3d& centre, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                  double half_u, double half_v, std::vector<SliceLine>& lines,
                  int last_slice = 200) {
    MergedSurface merged;
    const int rows = std::max(2, static_cast<int>(2 * half_v / 0.05));
    for (int r = 0; r < rows; ++r) {
        SliceLine line;
        line.slice = last_slice - rows + 1 + r;
        const Eigen::Vector3d row = centre + v * (-half_v + 2 * half_v * r / (rows - 1));
        line.start = row - half_u * u;
        line.end = row + half_u * u;
        for (int k = 0; k <= 20; ++k)
            line.moments.Add(line.start + (line.end - line.start) * (k / 20.0));
        line.num_points = 21;
        merged.moments.Add(line.moments);
        merged.lines.push_back(static_cast<int>(lines.size()));
        lines.push_back(line);
    }
    return DescribeSurface(merged, lines, Eigen::Vector3d(0.0, 0.0, 0.85), 10.0);
}

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX(), kY = Eigen::Vector3d::UnitY(),
                      kZ = Eigen::Vector3d::UnitZ();

// A vertical rectangle facing -x at distance x, spanning y and z.
Surface Front(double x, double y_centre, double width, double z_min, double z_max,
              std::vector<SliceLine>& lines, int last_slice = 200) {
    return Rectangle({x, y_centre, 0.5 * (z_min + z_max)}, kY, kZ, 0.5 * width,
                     0.5 * (z_max - z_min), lines, last_slice);
}

Surface Ceiling(std::vector<SliceLine>& lines) {
    return Rectangle({3.0, 0.0, 2.7}, kX, kY, 2.5, 2.5, lines);
}

TEST(SurfaceClassifier, FloorCeilingWallAndCupboard) {
    std::vector<SliceLine> lines;
    std::vector<Surface> surfaces = {
        Rectangle({2.0, 0.0, 0.0}, kX, kY, 2.0, 2.0, lines), Ceiling(lines),
        Front(6.0, 0.0, 6.0, 0.0, 2.7, lines),                   // a 6 m wall
        Front(4.0, 1.0, 1.0, 0.0, 2.0, lines),                   // a 2 m cupboard
        Rectangle({3.0, -1.0, 0.75}, kX, kY, 0.6, 0.4, lines)};  // a table top
    const ClassificationResult r = ClassifySurfaces(surfaces, Fov(), ClassificationConfig{});
    EXPECT_EQ(surfaces[0].surface_class, SurfaceClass::kFloor);
    EXPECT_EQ(surfaces[1].surface_class, SurfaceClass::kCeiling);
    ASSERT_TRUE(r.ceiling_found);
    EXPECT_NEAR(r.ceiling_z_m, 2.7, 1e-9);
    EXPECT_EQ(surfaces[2].surface_class, SurfaceClass::kWall);
    EXPECT_EQ(surfaces[3].surface_class, SurfaceClass::kOther) << "a 2 m cupboard is not a wall";
    EXPECT_EQ(surfaces[4].surface_class, SurfaceClass::kOther);
}

TEST(SurfaceClassifier, WallSeenInPiecesIsOneWall) {
    // A wall behind furniture: a strip along the ceiling and two low pieces, each too small on
    // its own, coplanar within noise and slightly tilted (as on real scans).
    std::vector<SliceLine> lines;
    const Eigen::Vector3d tilted = Eigen::AngleAxisd(geometry::DegToRad(3.0), kY) * kZ;
    std::vector<Surface> surfaces = {
        Ceiling(lines), Rectangle({5.0, 0.0, 2.45}, kY, tilted, 2.0, 0.25, lines),
        Front(5.02, -1.5, 0.8, 0.0, 0.9, lines), Front(4.99, 1.6, 0.6, 0.2, 1.2, lines)};
    ClassifySurfaces(surfaces, Fov(), ClassificationConfig{});
    for (std::size_t i = 1; i < surfaces.size(); ++i) {
        EXPECT_EQ(surfaces[i].surface_class, SurfaceClass::kWall) << "piece " << i;
        EXPECT_EQ(surfaces[i].wall_group, surfaces[1].wall_group);
    }
}

TEST(SurfaceClassifier, RulesWithoutCeiling) {
    std::vector<SliceLine> lines;
    std::vector<Surface> surfaces = {
        Front(5.0, 0.0, 1.0, 0.0, 2.5, lines),               // rule 2: taller than furniture
        Front(6.0, -3.0, 3.0, 0.0, 1.9, lines),              // rule 3: long and high
        Front(8.0, 0.0, 1.2, 0.0, 2.0, lines),               // none: a cupboard
        // Rule 4: a wall 1 m to the left, seen from x = -0.4 to 0.8 m by the sideways rays up
        // to where the last slice's fan meets it (z = 0.825 + tan 60 deg * (x - 0.107) = 2.03 m
        // at x = 0.8 m).
        Rectangle({0.2, 1.0, 1.0}, kX, kZ, 0.6, 1.0, lines, kSlices - 1),
        // Not rule 4: a 2 m shelf 1 m to the right, seen up to x = 1.0 m, where the fan reaches
        // 2.37 m: the rays passed 0.37 m over its top edge.
        Rectangle({0.3, -1.0, 1.0}, kX, kZ, 0.7, 1.0, lines, kSlices - 1)};
    const ClassificationResult r = ClassifySurfaces(surfaces, Fov(), ClassificationConfig{});
    EXPECT_FALSE(r.ceiling_found);
    EXPECT_EQ(surfaces[0].surface_class, SurfaceClass::kWall);
    EXPECT_EQ(surfaces[1].surface_class, SurfaceClass::kWall);
    EXPECT_EQ(surfaces[2].surface_class, SurfaceClass::kOther);
    EXPECT_EQ(surfaces[3].surface_class, SurfaceClass::kWall);
    EXPECT_EQ(r.groups[static_cast<std::size_t>(surfaces[3].wall_group)].reason,
              "continues above the field of view");
    EXPECT_EQ(surfaces[4].surface_class, SurfaceClass::kOther) << "a shelf whose top was seen";
    EXPECT_NEAR(FieldOfViewGapAbove(r.groups[static_cast<std::size_t>(surfaces[4].wall_group)],
                                    Fov()),
                0.37, 0.01);
}

TEST(SurfaceClassifier, AnAssumedCeilingStandsInOnlyWhenNoneIsFound) {
    // A 1 m wide panel from 1.9 to 2.7 m, 6 m away (the field of view passes far above it): no
    // rule without a ceiling makes it a wall; with the ceiling at 2.8 m, rule 1 does.
    std::vector<SliceLine> lines;
    std::vector<Surface> surfaces = {Front(6.0, 0.0, 1.0, 1.9, 2.7, lines)};
    ClassificationConfig config;
    const ClassificationResult none = ClassifySurfaces(surfaces, Fov(), config);
    EXPECT_FALSE(none.ceiling_found);
    EXPECT_EQ(surfaces[0].surface_class, SurfaceClass::kOther);

    config.assumed_ceiling_z_m = 2.8;
    const ClassificationResult assumed = ClassifySurfaces(surfaces, Fov(), config);
    ASSERT_TRUE(assumed.ceiling_found);
    EXPECT_TRUE(assumed.ceiling_assumed);
    EXPECT_DOUBLE_EQ(assumed.ceiling_z_m, 2.8);
    EXPECT_EQ(surfaces[0].surface_class, SurfaceClass::kWall);

    surfaces.push_back(Ceiling(lines));  // a ceiling of its own at 2.7 m wins
    const ClassificationResult found = ClassifySurfaces(surfaces, Fov(), config);
    ASSERT_TRUE(found.ceiling_found);
    EXPECT_FALSE(found.ceiling_assumed);
    EXPECT_NEAR(found.ceiling_z_m, 2.7, 1e-9);
}

TEST(SurfaceClassifier, FieldOfViewTopFollowsTheLastFan) {
    const FieldOfViewTop fov = Fov();
    // Origin of the last slice (pitch 60 deg): mount (0.15, 0, 0.80) + 5 cm optical offset.
    const double x0 = 0.15 - std::sin(geometry::DegToRad(60.0)) * 0.05;
    const double z0 = 0.80 + std::cos(geometry::DegToRad(60.0)) * 0.05;
    EXPECT_NEAR(FieldOfViewTopZ(fov, {2.0, 3.0}), z0 + std::sqrt(3.0) * (2.0 - x0), 1e-9);
    EXPECT_FALSE(std::isfinite(FieldOfViewTopZ(fov, {-0.5, 1.0}))) << "behind the scanner";
}

TEST(SurfaceClassifier, DescribeSurfaceMeasuresExtent) {
    std::vector<SliceLine> lines;
    const Surface s = Front(4.0, 0.5, 3.0, 0.2, 2.2, lines);
    EXPECT_NEAR(s.normal.x(), -1.0, 1e-9) << "faces the scanner";
    EXPECT_NEAR(std::abs(s.major_axis.y()), 1.0, 1e-9)
        << "horizontal major axis on a vertical surface";
    EXPECT_NEAR(s.half_extent_major_m, 1.5, 1e-9);
    EXPECT_NEAR(s.half_extent_minor_m, 1.0, 1e-9);
    EXPECT_NEAR((s.center_m - Eigen::Vector3d(4.0, 0.5, 1.2)).norm(), 0.0, 1e-9);
    EXPECT_NEAR(s.area_m2, 6.0, 1e-6);
    EXPECT_NEAR(s.z_min_m, 0.2, 1e-9);
    EXPECT_NEAR(s.z_max_m, 2.2, 1e-9);
    EXPECT_EQ(s.outline.size(), 4u);
}

TEST(SurfaceClassifier, VerticalPlaneGroupRejectsCornersAndHorizontalSets) {
    std::vector<Eigen::Vector3d> wall, corner, table;
    for (int i = 0; i < 20; ++i) {
        for (int j = 0; j < 20; ++j) {
            wall.emplace_back(3.0, 0.1 * i, 0.12 * j);
            corner.emplace_back(i < 10 ? 3.0 : 3.0 + 0.1 * (i - 10), i < 10 ? 0.1 * i : 1.0,
                                0.12 * j);
            table.emplace_back(3.0 + 0.05 * i, 0.05 * j, 0.75);
        }
    }
    const auto group = VerticalPlaneGroup(wall, 100, 0.05, ClassificationConfig{});
    ASSERT_TRUE(group.has_value());
    EXPECT_NEAR(std::abs(group->normal.x()), 1.0, 1e-9);
    EXPECT_NEAR(group->Length(), 1.9, 1e-9);
    EXPECT_NEAR(group->Height(), 2.28, 1e-9);
    EXPECT_FALSE(VerticalPlaneGroup(corner, 100, 0.05, ClassificationConfig{}).has_value());
    EXPECT_FALSE(VerticalPlaneGroup(table, 100, 0.05, ClassificationConfig{}).has_value());
}

}  // namespace
}  // namespace ariadne::scan_processing
