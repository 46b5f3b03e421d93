// Surface coverage against analytic ground truth: a cloud lying exactly on the walls of the
// room's western half. Expected shares follow from face areas; the tolerance from the sampling.
#include <gtest/gtest.h>

#include "EvaluationFixtures.hpp"
#include "evaluation/AreaCoverage.hpp"
#include "evaluation/SurfaceCoverage.hpp"
#include "world/CollisionChecker.hpp"

namespace ariadne::evaluation::test {
namespace {

// Points every 2 cm on the axis-aligned rectangle {x = x0} or {y = y0} spanned by a and b.
void AddFace(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
             std::vector<Eigen::Vector3d>* cloud) {
    const double step = 0.02;
    const Eigen::Vector3d d = b - a;
    const int nu = static_cast<int>(std::round(std::max(std::abs(d.x()), std::abs(d.y())) / step));
    const int nz = static_cast<int>(std::round(d.z() / step));
    for (int i = 0; i <= nu; ++i) {
        for (int k = 0; k <= nz; ++k) {
            const double f = static_cast<double>(i) / nu;
            cloud->emplace_back(a.x() + f * d.x(), a.y() + f * d.y(), k * step);
        }
    }
}

class SurfaceCoverage : public ::testing::Test {
  protected:
    void SetUp() override {
        config_.sample_spacing_m = 0.1;     // 100 samples per m^2: ~26 k visible samples
        config_.viewpoint_spacing_m = 1.0;  // cheap; the room is open, any grid sees it all
        const AreaCoverageResult area = EvaluateAreaCoverage(world_, {});
        ASSERT_TRUE(area.ok()) << area.error;
        free_ = area.reachable_free;
    }
    world::World world_ = LoadOrDie(TwoRoomWorld());
    SurfaceConfig config_;
    std::vector<geometry::LabeledPolygon> free_;
};

// Visible: the room's inner wall faces (2 (9.8 + 7.8) x 3 m), floor and ceiling (76.44 each).
// Not visible: outer faces, wall tops (under the ceiling), everything of the side room.
constexpr double kVisibleM2 = 2.0 * (9.8 + 7.8) * 3.0 + 2.0 * kRoomFreeM2;

TEST_F(SurfaceCoverage, VisibleSurfaceIsTheRoomsInside) {
    const SurfaceCoverageResult r = EvaluateSurfaceCoverage(world_, free_, {}, config_);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_GT(r.viewpoints, 50u);
    EXPECT_GT(r.samples, r.visible_samples + 10000);  // outer faces and the side room exist
    // Per-face sample counts are floor(area / s^2 + u); only the floor and ceiling planes, sampled
    // over the whole extent, vary binomially: sd ~100 samples (1 m^2). 1 % = 2.6 m^2.
    EXPECT_NEAR(r.visible_m2, kVisibleM2, 0.01 * kVisibleM2);
    EXPECT_EQ(r.covered_samples, 0u);
    EXPECT_EQ(r.coverage, 0.0);
}

TEST_F(SurfaceCoverage, CloudOnTheWestHalfsWallsCoversItsShare) {
    std::vector<Eigen::Vector3d> cloud;
    AddFace({0.1, 0.1, 0.0}, {0.1, 7.9, 3.0}, &cloud);  // west wall's inner face
    AddFace({0.1, 0.1, 0.0}, {5.0, 0.1, 3.0}, &cloud);  // south wall, west half
    AddFace({0.1, 7.9, 0.0}, {5.0, 7.9, 3.0}, &cloud);  // north wall, west half
    const SurfaceCoverageResult r = EvaluateSurfaceCoverage(world_, free_, cloud, config_);
    ASSERT_TRUE(r.ok()) << r.error;
    // Covered: the three faces (52.8 m^2) plus the 5 cm bands within reach of their edges on
    // floor and ceiling (2 x 17.6 m x 0.05 m) and beyond x = 5 on the two walls (2 x 3 m x 0.05 m).
    const double faces = (7.8 + 2.0 * 4.9) * 3.0;
    const double bands = 2.0 * 17.6 * 0.05 + 2.0 * 3.0 * 0.05;
    const double expected = (faces + bands) / kVisibleM2;  // 0.2122
    // Samples are uniform within each face: binomial sd sqrt(p (1 - p) / n) = 0.0025 for the
    // ~26 k visible samples; 4 sd.
    EXPECT_NEAR(r.coverage, expected, 0.01);
    EXPECT_NEAR(r.covered_m2, faces + bands, 0.03 * (faces + bands));
}

TEST_F(SurfaceCoverage, AFarCloudCoversNothing) {
    std::vector<Eigen::Vector3d> cloud;
    AddFace({0.2, 0.2, 0.0}, {0.2, 7.8, 3.0}, &cloud);  // 10 cm in front of the west wall
    const SurfaceCoverageResult r = EvaluateSurfaceCoverage(world_, free_, cloud, config_);
    ASSERT_TRUE(r.ok()) << r.error;
    // Only floor and ceiling samples under and over the sheet (x 0.15..0.25) are within 5 cm.
    EXPECT_LT(r.covered_m2, 2.0 * 7.6 * 0.1 + 0.5);
    EXPECT_EQ(r.cloud_points, cloud.size());
}

TEST_F(SurfaceCoverage, ViewpointsKeepClearOfObstacles) {
    const world::CollisionChecker checker(world_);
    const std::vector<Eigen::Vector3d> v = PlaceViewpoints(checker, free_, config_);
    ASSERT_FALSE(v.empty());
    for (const Eigen::Vector3d& p : v) {
        EXPECT_GE(p.x(), 0.1 + config_.viewpoint_clearance_m);
        EXPECT_LE(p.x(), 9.9 - config_.viewpoint_clearance_m);
        EXPECT_GE(p.y(), 0.1 + config_.viewpoint_clearance_m);
        EXPECT_LE(p.y(), 7.9 - config_.viewpoint_clearance_m);
        EXPECT_DOUBLE_EQ(p.z(), config_.scanner_height_m);
    }
}

TEST_F(SurfaceCoverage, FaceBehindAStubWallIsHidden) {
    // A 0.1 m thick stub wall 0.2 m in front of the west wall, full length and height: the west
    // wall's inner face is in front of every viewpoint but occluded, and the closed gap's floor
    // and ceiling are unreachable. The stub's own east face (x = 0.4) is what the room sees.
    const world::World stub = LoadOrDie(
        TwoRoomWorld("  - box: {name: stub, center: [0.35, 4.0, 1.5], size: [0.1, 7.8, 3.0]}\n"));
    const AreaCoverageResult area = EvaluateAreaCoverage(stub, {});
    ASSERT_TRUE(area.ok()) << area.error;
    std::string error;
    const auto caster = laser_sim::RayCaster::Create(stub, &error);
    ASSERT_TRUE(caster) << error;
    const world::CollisionChecker checker(stub);
    const auto viewpoints = PlaceViewpoints(checker, area.reachable_free, config_);
    world::SurfaceSamplingConfig sampling;
    sampling.spacing_m = config_.sample_spacing_m;
    const world::SurfaceSamples samples = world::SampleSurfaces(stub, sampling);
    const auto visible = VisibleSamples(stub, *caster, samples, viewpoints, config_);
    std::size_t behind = 0, behind_visible = 0, face = 0, face_visible = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Eigen::Vector3d& p = samples.points[i];
        if (p.y() < 0.1 || p.y() > 7.9) continue;  // not between the south and north walls
        if (p.x() > 0.0 && p.x() < 0.4 - 1e-6) {   // west wall face, gap, stub's inside faces
            ++behind;
            behind_visible += visible[i];
        } else if (std::abs(p.x() - 0.4) < 1e-6 && samples.normals[i].x() > 0.5) {
            ++face;
            face_visible += visible[i];
        }
    }
    EXPECT_GT(behind, 2000u);  // 23.4 m^2 of west face alone at 100 samples per m^2
    EXPECT_EQ(behind_visible, 0u);
    EXPECT_GT(face, 2000u);
    EXPECT_EQ(face_visible, face);
}

}  // namespace
}  // namespace ariadne::evaluation::test
