// Accuracy of pairwise ICP on synthetic organised scans (181 x 256, 1 cm range noise) of analytic
// indoor scenes, from random initial errors up to 0.5 m and 10 degrees (random axes), and from
// errors of exactly 0.5 m and 10 degrees.
// Stand-in for the laser_sim worlds: switch to them when the simulator lands.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Transform3.hpp"
#include "registration/RegisterPair.hpp"

namespace ariadne::registration {
namespace {

struct Distribution {
    std::vector<double> translation_m, rotation_deg;
    int not_converged = 0;

    void Print(const char* label) const {
        std::printf(
            "%s: n=%zu not converged=%d | translation median %.2f mm p95 %.2f mm max %.2f mm | "
            "rotation median %.4f deg p95 %.4f deg max %.4f deg\n",
            label, translation_m.size(), not_converged, 1e3 * test::Percentile(translation_m, 50),
            1e3 * test::Percentile(translation_m, 95), 1e3 * test::Percentile(translation_m, 100),
            test::Percentile(rotation_deg, 50), test::Percentile(rotation_deg, 95),
            test::Percentile(rotation_deg, 100));
    }
};

/// A perturbation of exactly `translation_m` and `rotation_rad`, in random directions (the edge
/// of the basin that test::RandomPerturbation samples inside).
Eigen::Isometry3d EdgePerturbation(double translation_m, double rotation_rad, std::mt19937& rng) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    const Eigen::Vector3d t(gauss(rng), gauss(rng), gauss(rng));
    const Eigen::Vector3d axis(gauss(rng), gauss(rng), gauss(rng));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = translation_m * t.normalized();
    T.linear() = Eigen::AngleAxisd(rotation_rad, axis.normalized()).toRotationMatrix();
    return T;
}

/// Registers `pairs` random overlapping scan pairs of the scene, each from `starts` perturbed
/// initial guesses (uniform up to the maxima, or exactly at them with `at_edge`), and collects
/// the errors against the analytic truth.
void RunTrials(const test::Scene& scene, const PairRegistrationConfig& config, int pairs,
               int starts, std::uint32_t seed, Distribution& out, double max_error_m = 0.5,
               double max_error_deg = 10.0, bool at_edge = false) {
    std::mt19937 rng(seed);
    const geometry::ScannerGeometry g;  // 181 x 256, the paper's scanner
    PairRegistrationConfig with_viewpoint = config;
    with_viewpoint.target_viewpoint = test::SensorInRobot(g);
    with_viewpoint.source_viewpoint = test::SensorInRobot(g);
    for (const test::ScanPair& pair : test::RandomScanPairs(scene, pairs, rng)) {
        const geometry::PointCloud target =
            test::SimulateCloud(scene, g, pair.T_world_target, 0.01, rng);
        const geometry::PointCloud source =
            test::SimulateCloud(scene, g, pair.T_world_source, 0.01, rng);
        const Eigen::Isometry3d truth = pair.T_world_target.inverse() * pair.T_world_source;
        for (int k = 0; k < starts; ++k) {
            const double max_rad = geometry::DegToRad(max_error_deg);
            const Eigen::Isometry3d guess =
                truth * (at_edge ? EdgePerturbation(max_error_m, max_rad, rng)
                                 : test::RandomPerturbation(max_error_m, max_rad, rng));
            const PairRegistrationResult r = RegisterPair(source, target, guess, with_viewpoint);
            const geometry::PoseError e = geometry::ComparePoses(truth, r.icp.T_target_source);
            out.not_converged += r.icp.converged ? 0 : 1;
            out.translation_m.push_back(e.translation_m);
            out.rotation_deg.push_back(geometry::RadToDeg(e.rotation_rad));
        }
    }
}

/// Issue 5's bounds: the median and the 95th percentile within 1 cm and 0.1 deg.
void ExpectMedianAndP95WithinTheIssuesBounds(const Distribution& d) {
    for (const double percentile : {50.0, 95.0}) {
        EXPECT_LE(test::Percentile(d.translation_m, percentile), 0.01) << "p" << percentile;
        EXPECT_LE(test::Percentile(d.rotation_deg, percentile), 0.1) << "p" << percentile;
    }
}

TEST(IcpAccuracy, PointToPlaneMedianAndP95WithinOneCentimetreAndTenthDegree) {
    PairRegistrationConfig config;
    config.voxel_m = 0.1;
    config.icp.method = IcpMethod::kPointToPlane;
    Distribution d;
    RunTrials(test::OfficeScene(), config, 10, 2, 42, d);
    RunTrials(test::HallScene(), config, 10, 2, 43, d);
    d.Print("point-to-plane, 40 trials");
    EXPECT_EQ(d.not_converged, 0);
    ExpectMedianAndP95WithinTheIssuesBounds(d);
}

/// Every start exactly 0.5 m and 10 deg off (random directions): the edge of the issue's range.
TEST(IcpAccuracy, PointToPlaneFromTheEdgeOfTheRange) {
    PairRegistrationConfig config;
    config.voxel_m = 0.1;
    Distribution d;
    RunTrials(test::OfficeScene(), config, 5, 2, 46, d, 0.5, 10.0, true);
    RunTrials(test::HallScene(), config, 5, 2, 47, d, 0.5, 10.0, true);
    d.Print("point-to-plane from exactly 0.5 m / 10 deg, 20 trials");
    EXPECT_LE(d.not_converged, 1);
    ExpectMedianAndP95WithinTheIssuesBounds(d);
}

TEST(IcpAccuracy, PointToPlaneWithCauchyLossAndNoCeres) {
    PairRegistrationConfig config;
    config.voxel_m = 0.1;
    config.icp.loss = RobustLoss::kCauchy;
    config.icp.ceres_refinement = false;
    Distribution d;
    RunTrials(test::OfficeScene(), config, 6, 1, 44, d);
    d.Print("point-to-plane, Cauchy, no Ceres, 6 trials");
    EXPECT_EQ(d.not_converged, 0);
    EXPECT_LE(test::Percentile(d.translation_m, 100), 0.01);
    EXPECT_LE(test::Percentile(d.rotation_deg, 100), 0.1);
}

TEST(IcpAccuracy, PointToPointIsSamplingLimited) {
    // Besl-McKay pairs points, not surfaces: with both clouds voxelised the residual floor is a
    // fraction of the voxel, convergence is slow and the basin small (from 0.5 m / 10 degrees
    // about half the starts fail). So: smaller initial errors, and bounds that reflect sampling.
    PairRegistrationConfig config;
    config.voxel_m = 0.05;
    config.icp.method = IcpMethod::kPointToPoint;
    config.icp.initial_max_distance_m = 0.6;
    config.icp.max_iterations = 80;
    Distribution d;
    RunTrials(test::OfficeScene(), config, 3, 1, 45, d, 0.2, 3.0);
    d.Print("point-to-point from 0.2 m / 3 deg, 3 trials");
    EXPECT_LE(test::Percentile(d.translation_m, 50), 0.03);
    EXPECT_LE(test::Percentile(d.rotation_deg, 50), 0.3);
}

}  // namespace
}  // namespace ariadne::registration
