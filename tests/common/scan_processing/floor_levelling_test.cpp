#include <gtest/gtest.h>

#include <random>

#include "common/scan_processing/SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Transform3.hpp"
#include "scan_processing/FloorLevelling.hpp"
#include "scan_processing/ScanProcessor.hpp"

namespace ariadne::scan_processing {
namespace {

// The office scanned by a robot whose scanner is mounted tilted by roll/pitch and sits dz
// higher than its geometry says: what a miscalibrated robot or a 3DTK scan delivers.
geometry::Scan3D TiltedScan(double roll_deg, double pitch_deg, double dz_m, std::uint32_t seed) {
    const geometry::Scan3D scan = test::MakeOfficeScene().Scan({}, {0.0, 0.0, 0.0}, 0.01, seed);
    const Eigen::Isometry3d T_robot_true = geometry::FromXyzRpy(
        0.0, 0.0, dz_m, geometry::DegToRad(roll_deg), geometry::DegToRad(pitch_deg), 0.0);
    geometry::Scan3D tilted = scan;
    tilted.cell_points_robot.assign(scan.CellCount(), Eigen::Vector3f::Zero());
    for (std::size_t i = 0; i < scan.CellCount(); ++i) {
        if (!scan.valid[i]) continue;
        const Eigen::Vector3d p =
            geometry::CellPointInRobot(scan, static_cast<int>(i) / 181, static_cast<int>(i) % 181);
        tilted.cell_points_robot[i] = (T_robot_true * p).cast<float>();
    }
    return tilted;
}

TEST(FloorLevelling, MeasuresTiltAndHeightOfTheFloor) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 6; ++trial) {
        const double roll = 4.0 * u(rng), pitch = 6.0 * u(rng), dz = 0.2 * u(rng);
        const ScanProcessingResult r =
            ProcessScan(TiltedScan(roll, pitch, dz, 10u + static_cast<unsigned>(trial)), {});
        ASSERT_TRUE(r.ok);
        ASSERT_TRUE(r.floor.found) << r.floor.note;
        ASSERT_TRUE(r.floor.applied);
        const double expected_tilt = geometry::RadToDeg(
            std::acos(std::cos(geometry::DegToRad(roll)) * std::cos(geometry::DegToRad(pitch))));
        EXPECT_NEAR(r.floor.tilt_deg, expected_tilt, 0.05) << "trial " << trial;
        EXPECT_NEAR(r.floor.height_at_origin_m, dz, 0.005) << "trial " << trial;
        // In the level frame the floor is z = 0 again and objects stand on it.
        EXPECT_FALSE(r.objects.empty());
        for (const Surface& s : r.surfaces) {
            if (s.surface_class == SurfaceClass::kFloor) {
                EXPECT_NEAR(s.centroid_m.z(), 0.0, 0.01);
            }
        }
        ASSERT_TRUE(r.classification.ceiling_found);
        EXPECT_NEAR(r.classification.ceiling_z_m, 2.7, 0.02);
    }
}

TEST(FloorLevelling, DisabledLevellingStillReportsTheFloor) {
    ScanProcessingConfig config;
    config.levelling.enabled = false;
    const ScanProcessingResult r = ProcessScan(TiltedScan(0.0, 3.0, 0.0, 1u), config);
    ASSERT_TRUE(r.floor.found);
    EXPECT_FALSE(r.floor.applied);
    EXPECT_NEAR(r.floor.tilt_deg, 3.0, 0.05);
    EXPECT_TRUE(r.floor.T_level_robot.isApprox(Eigen::Isometry3d::Identity()));
}

TEST(FloorLevelling, NoFloorCandidateIsSaid) {
    const FloorEstimate none = EstimateFloor({}, Eigen::Vector3d(0, 0, 0.85), LevellingConfig{});
    EXPECT_FALSE(none.found);
    EXPECT_NE(none.note.find("no near-horizontal surface"), std::string::npos);
    // A small horizontal patch is too little support.
    MergedSurface patch;
    for (int i = 0; i < 50; ++i)
        patch.moments.Add(Eigen::Vector3d(1.0 + 0.01 * i, 0.01 * (i % 7), 0.0));
    const FloorEstimate small =
        EstimateFloor({patch}, Eigen::Vector3d(0, 0, 0.85), LevellingConfig{});
    EXPECT_FALSE(small.found);
    EXPECT_NE(small.note.find("only 50 points"), std::string::npos);
}

}  // namespace
}  // namespace ariadne::scan_processing
