// Scan-to-map registration over sequences of synthetic 181 x 256 scans with odometry errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Transform3.hpp"
#include "registration/ScanRegistrar.hpp"
#include "support/PoseAssertions.hpp"

namespace ariadne::registration {
namespace {

using ::testing::HasSubstr;

/// Poses on an ellipse through the hall, heading along it (consecutive scans ~1.5 m apart).
std::vector<Eigen::Isometry3d> HallLoop(int n) {
    std::vector<Eigen::Isometry3d> poses;
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 12.0;
        poses.push_back(test::PlanarPose(4.5 * std::cos(a) - 0.5, 2.2 * std::sin(a) + 0.2,
                                         a + std::numbers::pi / 2));
    }
    return poses;
}

/// Runs the registrar along `truth`; the guess of scan k is the registered pose of scan k-1
/// composed with a noisy odometry increment (8 cm, 3 degrees of yaw, 1-sigma), as the mapper does.
std::vector<ScanRegistration> Drive(ScanRegistrar& registrar, const test::Scene& scene,
                                    const std::vector<Eigen::Isometry3d>& truth,
                                    std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    const geometry::ScannerGeometry g;
    std::vector<ScanRegistration> results;
    Eigen::Isometry3d last = truth[0];
    for (std::size_t k = 0; k < truth.size(); ++k) {
        Eigen::Isometry3d guess = truth[0];
        if (k > 0) {
            const Eigen::Isometry3d odometry =
                truth[k - 1].inverse() * truth[k] *
                geometry::FromXyzRpy(0.08 * n(rng), 0.08 * n(rng), 0, 0, 0,
                                     geometry::DegToRad(3.0) * n(rng));
            guess = last * odometry;
        }
        results.push_back(
            registrar.AddScan(test::SimulateCloud(scene, g, truth[k], 0.01, rng), guess));
        last = results.back().T_map_robot;
    }
    return results;
}

TEST(ScanRegistrar, HallSequenceStaysWithinOneCentimetreAndTenthDegree) {
    ScanRegistrar registrar;
    const std::vector<Eigen::Isometry3d> truth = HallLoop(8);
    const std::vector<ScanRegistration> results = Drive(registrar, test::HallScene(), truth, 21);
    ASSERT_EQ(registrar.NumScans(), truth.size());
    EXPECT_TRUE(results[0].first_scan);
    EXPECT_TRUE(results[0].T_correction.isApprox(Eigen::Isometry3d::Identity()));
    std::size_t previous_map = 0;
    for (std::size_t k = 0; k < results.size(); ++k) {
        const ScanRegistration& r = results[k];
        EXPECT_TRUE(r.registered) << k << ": " << r.message;
        EXPECT_TRUE(r.added_to_map);
        EXPECT_EQ(r.scan_index, k);
        test::ExpectPoseNear(truth[k], r.T_map_robot, geometry::DegToRad(0.1), 0.01);
        EXPECT_TRUE((r.T_correction * r.T_map_robot_guess).isApprox(r.T_map_robot, 1e-9));
        // The map only grows, by what this scan added (nothing is rebuilt).
        EXPECT_EQ(r.map_points, previous_map + r.map_points_added);
        previous_map = r.map_points;
        if (k > 0) {
            EXPECT_FALSE(r.icp.kept_guess_in_degenerate_directions);
        }
    }
    EXPECT_EQ(registrar.Map().size(), previous_map);
    // Later scans see mostly known surfaces: they add far fewer points than the first.
    EXPECT_LT(results.back().map_points_added, results[0].map_points_added / 2);
    test::ExpectPoseNear(truth.back(), registrar.Poses().back(), geometry::DegToRad(0.1), 0.01);
}

TEST(ScanRegistrar, FailedRegistrationKeepsTheGuessAndIsNotMapped) {
    ScanRegistrar registrar;
    std::mt19937 rng(1);
    const geometry::ScannerGeometry g;
    const test::Scene scene = test::OfficeScene();
    const Eigen::Isometry3d pose = test::PlanarPose(-1.0, 0.5, 0.2);
    registrar.AddScan(test::SimulateCloud(scene, g, pose, 0.01, rng), pose);
    const std::size_t map_size = registrar.Map().size();
    const Eigen::Isometry3d far_guess = pose * test::PlanarPose(30.0, 0.0, 0.0);
    const ScanRegistration r =
        registrar.AddScan(test::SimulateCloud(scene, g, pose, 0.01, rng), far_guess);
    EXPECT_FALSE(r.registered);
    EXPECT_FALSE(r.added_to_map);
    EXPECT_EQ(r.icp.status, IcpStatus::kTooFewCorrespondences);
    EXPECT_THAT(r.message, HasSubstr("not registered: only 0 correspondences within"));
    EXPECT_TRUE(r.T_map_robot.isApprox(far_guess));
    EXPECT_TRUE(r.T_correction.isApprox(Eigen::Isometry3d::Identity()));
    EXPECT_EQ(registrar.Map().size(), map_size);

    ScanRegistrarConfig config;
    config.insert_unregistered_scans = true;
    ScanRegistrar lenient(config);
    lenient.AddScan(test::SimulateCloud(scene, g, pose, 0.01, rng), pose);
    EXPECT_TRUE(
        lenient.AddScan(test::SimulateCloud(scene, g, pose, 0.01, rng), far_guess).added_to_map);
}

/// An office pair whose fine iterations end in a cycle of two associations (a few pairs at the
/// 0.1 m gate switching in and out, the estimate moving by less than a millimetre): converged
/// by the cycle rule, within 1 cm / 0.1 deg; without it (cycle_window 0) the same starts end at
/// the iteration limit and keep the guess (office_floor seed 3's scan 17 did so with period 6).
TEST(ScanRegistrar, AnAssociationCycleAtTheFinalDistanceCountsAsConverged) {
    const test::Scene scene = test::OfficeScene();
    const geometry::ScannerGeometry g;
    std::mt19937 pair_rng(5);
    const test::ScanPair pair = test::RandomScanPairs(scene, 3, pair_rng)[2];
    const Eigen::Isometry3d a = pair.T_world_target, b = pair.T_world_source;
    std::mt19937 rng(102);
    const geometry::PointCloud cloud_a = test::SimulateCloud(scene, g, a, 0.01, rng);
    const geometry::PointCloud cloud_b = test::SimulateCloud(scene, g, b, 0.01, rng);
    int cycles = 0, limit_without = 0;
    for (int k = 0; k < 6; ++k) {
        const Eigen::Isometry3d guess = b * test::RandomPerturbation(0.3, 0.1, rng);
        ScanRegistrarConfig config;
        config.icp.min_inlier_fraction = 0.1;
        ScanRegistrar with(config);
        with.AddScan(cloud_a, a);
        const ScanRegistration r = with.AddScan(cloud_b, guess);
        ASSERT_TRUE(r.registered) << r.message;
        test::ExpectPoseNear(b, r.T_map_robot, geometry::DegToRad(0.1), 0.01);
        if (r.icp.association_cycle == 0) continue;
        ++cycles;
        EXPECT_THAT(r.message, HasSubstr("the association cycled with period"));
        config.icp.cycle_window = 0;
        ScanRegistrar without(config);
        without.AddScan(cloud_a, a);
        const ScanRegistration old = without.AddScan(cloud_b, guess);
        limit_without += old.icp.status == IcpStatus::kMaxIterations && !old.registered;
    }
    EXPECT_GE(cycles, 3);
    EXPECT_EQ(limit_without, cycles);
}

TEST(ScanRegistrar, DefaultConfigurationsAreValid) {
    EXPECT_TRUE(Validate(ScanRegistrarConfig{}).empty());
    EXPECT_TRUE(Validate(ScanToMapIcpDefaults()).empty());
    EXPECT_TRUE(Validate(PairEdgeIcpDefaults()).empty());
    EXPECT_TRUE(Validate(VoxelMapConfig{}).empty());
    EXPECT_TRUE(Validate(PoseGraphConfig{}).empty());
    EXPECT_EQ(ToString(PoseGraphMode::kAtEnd), "at_end");
}

TEST(ScanRegistrar, InvalidConfigurationIsReportedPerScan) {
    ScanRegistrarConfig config;
    config.icp.final_max_distance_m = 0.3;  // beyond the finest level's reach (0.2 m)
    EXPECT_FALSE(Validate(config).empty());
    ScanRegistrar registrar(config);
    std::mt19937 rng(1);
    const ScanRegistration r = registrar.AddScan(
        test::SimulateCloud(test::OfficeScene(), {}, Eigen::Isometry3d::Identity(), 0.01, rng),
        Eigen::Isometry3d::Identity());
    EXPECT_FALSE(r.added_to_map);
    EXPECT_THAT(r.message, HasSubstr("invalid configuration"));
}

TEST(ScanRegistrar, CorridorRegistersButReportsTheUnconstrainedAxis) {
    ScanRegistrar registrar;
    std::mt19937 rng(2);
    const geometry::ScannerGeometry g;
    const test::Scene scene = test::CorridorScene();
    const Eigen::Isometry3d a = test::PlanarPose(-0.5, 0.1, 0.0),
                            b = test::PlanarPose(0.5, -0.1, 0.05);
    registrar.AddScan(test::SimulateCloud(scene, g, a, 0.01, rng), a);
    const Eigen::Isometry3d guess = b * geometry::FromXyzRpy(0.25, 0.08, 0, 0, 0, 0.03);
    const ScanRegistration r =
        registrar.AddScan(test::SimulateCloud(scene, g, b, 0.01, rng), guess);
    ASSERT_TRUE(r.registered) << r.message;
    EXPECT_TRUE(r.icp.kept_guess_in_degenerate_directions);
    EXPECT_THAT(r.message, HasSubstr("kept the initial guess along translation"));
    EXPECT_NEAR(r.T_map_robot.translation().x(), guess.translation().x(), 0.02);  // odometry kept
    EXPECT_NEAR(r.T_map_robot.translation().y(), b.translation().y(), 0.01);      // corrected
    EXPECT_LT(geometry::RotationAngle(b.inverse() * r.T_map_robot), geometry::DegToRad(0.1));
}

TEST(ScanRegistrar, PoseGraphAfterEachScanAndAtEnd) {
    const std::vector<Eigen::Isometry3d> truth = HallLoop(6);
    for (PoseGraphMode mode : {PoseGraphMode::kAfterEachScan, PoseGraphMode::kAtEnd}) {
        ScanRegistrarConfig config;
        config.graph_mode = mode;
        ScanRegistrar registrar(config);
        const std::vector<ScanRegistration> results =
            Drive(registrar, test::HallScene(), truth, 33);
        EXPECT_GE(registrar.GraphEdges().size(), truth.size() - 1);
        for (std::size_t k = 1; k < results.size(); ++k) {
            EXPECT_GT(results[k].graph_edges_added, 0u) << k;
            EXPECT_EQ(results[k].graph_optimized, mode == PoseGraphMode::kAfterEachScan)
                << results[k].graph.message;
        }
        const PoseGraphResult g = registrar.OptimizeGraph();
        ASSERT_TRUE(g.ok) << g.message;
        EXPECT_EQ(g.unconnected_nodes, 0u);
        const auto poses = registrar.Poses();
        EXPECT_TRUE(poses[0].isApprox(truth[0]));  // first pose fixed
        for (std::size_t k = 0; k < truth.size(); ++k) {
            test::ExpectPoseNear(truth[k], poses[k], geometry::DegToRad(0.1), 0.01);
        }
    }
    ScanRegistrar off;
    EXPECT_THAT(off.OptimizeGraph().message, HasSubstr("pose graph is off"));
}

}  // namespace
}  // namespace ariadne::registration
