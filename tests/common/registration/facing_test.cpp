// The facing rule: correspondences respect which way a surface faces. The case of castle_hall's
// scan 10 (docs/mission.md): a scan from the far side of a 0.4 m thick wall, started with the
// wall's far face lying on its near face already in the map, converges 0.4 m off without the rule
// and to the truth with it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <numbers>
#include <optional>
#include <random>

#include "SyntheticScene.hpp"
#include "geometry/Angles.hpp"
#include "geometry/Transform3.hpp"
#include "registration/CheckedAlign.hpp"
#include "registration/Icp.hpp"
#include "registration/KdTree.hpp"
#include "registration/Normals.hpp"
#include "registration/PointCloudTarget.hpp"
#include "registration/ScanRegistrar.hpp"
#include "registration/VoxelDownsample.hpp"
#include "support/PoseAssertions.hpp"

namespace ariadne::registration {
namespace {

const double kCos60 = std::cos(std::numbers::pi / 3.0);

/// Two parallel 1 x 1 m plates 0.2 m apart (x = 0 facing -x, x = 0.2 facing +x), sampled at
/// 10 cm (fewer than PointCloudTarget::kFacingCandidates points of one plate are nearer to the
/// queries below than the other plate).
void TwoFacedPlate(std::vector<Eigen::Vector3d>& points, std::vector<Eigen::Vector3d>& normals) {
    for (double y = -0.5; y <= 0.51; y += 0.1) {
        for (double z = -0.5; z <= 0.51; z += 0.1) {
            points.emplace_back(0.0, y, z);
            normals.emplace_back(-1.0, 0.0, 0.0);
            points.emplace_back(0.2, y, z);
            normals.emplace_back(1.0, 0.0, 0.0);
        }
    }
}

TEST(Faces, AgreesWithinTheAngleAndKeepsUnknownNormals) {
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    EXPECT_TRUE(Faces(x, x, kCos60));
    EXPECT_FALSE(Faces(x, -x, kCos60));
    EXPECT_TRUE(Faces(x, Eigen::Vector3d(1.0, 1.5, 0.0).normalized(), kCos60));   // 56 deg
    EXPECT_FALSE(Faces(x, Eigen::Vector3d(1.0, 1.8, 0.0).normalized(), kCos60));  // 61 deg
    EXPECT_TRUE(Faces(Eigen::Vector3d::Zero(), -x, kCos60));
    EXPECT_TRUE(Faces(x, Eigen::Vector3d::Zero(), kCos60));
}

TEST(Faces, ConfigurationValidatesTheAngle) {
    IcpConfig config;
    EXPECT_TRUE(Validate(config).empty());
    EXPECT_NEAR(config.max_facing_angle_rad, geometry::DegToRad(60.0), 1e-12);
    config.max_facing_angle_rad = 0.0;
    ASSERT_EQ(Validate(config).size(), 1u);
    EXPECT_NE(Validate(config).front().find("max_facing_angle_rad"), std::string::npos);
    config.max_facing_angle_rad = 3.2;
    EXPECT_EQ(Validate(config).size(), 1u);
}

/// Both finders return the nearest point that faces the query, not merely the nearest one.
TEST(Faces, FindersSkipTheOtherFaceOfAThinWall) {
    std::vector<Eigen::Vector3d> points, normals;
    TwoFacedPlate(points, normals);
    const PointCloudTarget cloud(points, normals);
    VoxelHashMap map(VoxelMapConfig{0.2, 3, 16, 0.1});
    map.AddPoints(points, normals);
    // Queries just in front of the -x face (x = 0.05), one facing -x and one facing +x.
    const std::vector<Eigen::Vector3d> queries = {{0.05, 0.02, 0.03}, {0.07, 0.02, 0.03}};
    const std::vector<Eigen::Vector3d> query_normals = {-Eigen::Vector3d::UnitX(),
                                                        Eigen::Vector3d::UnitX()};
    for (const CorrespondenceFinder* finder : {static_cast<const CorrespondenceFinder*>(&cloud),
                                               static_cast<const CorrespondenceFinder*>(&map)}) {
        std::vector<Correspondence> plain, facing;
        finder->FindCorrespondences(queries, 0.4, plain);
        finder->FindFacingCorrespondences(queries, query_normals, 0.4, kCos60, facing);
        ASSERT_EQ(plain.size(), 2u);
        ASSERT_EQ(facing.size(), 2u);
        EXPECT_NEAR(plain[1].target_point.x(), 0.0, 1e-6);   // nearest: the -x face
        EXPECT_NEAR(facing[0].target_point.x(), 0.0, 1e-6);  // -x query: the -x face
        EXPECT_NEAR(facing[1].target_point.x(), 0.2, 1e-6);  // +x query: the +x face behind
        EXPECT_GT(facing[1].target_normal.x(), 0.9);
        // Within 0.1 m only the -x face is near: the +x query gets no pair at all.
        finder->FindFacingCorrespondences(queries, query_normals, 0.1, kCos60, facing);
        ASSERT_EQ(facing.size(), 1u);
        EXPECT_EQ(facing[0].source_index, 0u);
    }
}

/// The castle_hall door case on the analytic two-room scene: a map from the near room (two scans
/// into ScanRegistrar) and a scan from the far room, facing the door.
/// Starts that converged to the truth (1 cm, 0.1 deg): with the facing rule on and off, and with
/// the rule but without the graduated kernel (these two without AlignIcpChecked's retry; the
/// default with it, and first_attempt without). Wrong results (beyond 1 cm or 0.1 deg): reported as
/// converged (any variant, with the free-space check), and with the rule and default kernel
/// reported as converged without the check (the acceptance rule before it: a final inlier
/// fraction of at least 0.2) and flagged kInconsistent by it.
struct StartCounts {
    int with_rule = 0, without_rule = 0, fixed_kernel = 0;
    int first_attempt = 0;  ///< with the rule, plain AlignIcp (no check, no retry)
    int wrong_converged = 0;
    int wrong_converged_unchecked = 0, flagged = 0, rescued = 0;
    /// Free-space contradiction of the kept estimates (all variants): the largest at the truth,
    /// the smallest at a wrong pose.
    double max_contradiction_at_truth = 0.0, min_contradiction_wrong = 1.0;
};

class TwoRoomsTest : public ::testing::Test {
  protected:
    void SetUp() override {
        std::mt19937 rng(5);
        const geometry::ScannerGeometry g;
        poses_ = scene_.T_world_robot_poses;
        for (std::size_t k = 0; k + 1 < poses_.size(); ++k) {
            near_clouds_.push_back(test::SimulateCloud(scene_, g, poses_[k], 0.01, rng));
            const ScanRegistration r = registrar_.AddScan(near_clouds_.back(), poses_[k]);
            ASSERT_TRUE(r.registered && r.added_to_map) << k << ": " << r.message;
            AddAtTruth(test::SimulateCloud(scene_, g, poses_[k], 0.01, rng), poses_[k]);
        }
        truth_ = poses_.back();
        far_ = test::SimulateCloud(scene_, g, truth_, 0.01, rng);
        // The source as ScanRegistrar prepares it: 0.1 m for normals, 0.3 m (or finer) to register.
        const ScanRegistrarConfig& c = registrar_.config();
        const std::vector<Eigen::Vector3d> points = VoxelDownsample(far_.points, c.insert_voxel_m);
        source_ = VoxelDownsample(points, c.source_voxel_m);
        if (source_.size() < c.source_min_points) {  // finer, as ScanRegistrar does
            const double ratio =
                static_cast<double>(source_.size()) / static_cast<double>(c.source_min_points);
            source_ = VoxelDownsample(
                points, std::max(c.insert_voxel_m, c.source_voxel_m * std::sqrt(ratio)));
        }
        const KdTree tree(points);
        source_normals_ = EstimateNormalsAt(source_, points, tree, c.normals, c.viewpoint_robot);
        view_.emplace(points, c.viewpoint_robot, c.icp.free_space.bin_rad);  // as AddScan does
    }

    /// The far face on the near face: the truth shifted by the wall's thickness towards the near
    /// room (-x in the map, +x in the far robot's frame, which faces the door), then perturbed by
    /// `perturbation_robot` (a motion in that robot frame).
    Eigen::Isometry3d WallOnWallGuess(const Eigen::Isometry3d& perturbation_robot) const {
        Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
        shift.translation().x() = -test::kTwoRoomsWallThickness_m;
        return shift * truth_ * perturbation_robot;
    }

    /// Adds a near-room scan to exact_map_ at its true pose, as ScanRegistrar inserts scans
    /// (0.1 m points, normals oriented towards its scanner).
    void AddAtTruth(const geometry::PointCloud& cloud, const Eigen::Isometry3d& T_map_robot) {
        const ScanRegistrarConfig& c = registrar_.config();
        const std::vector<Eigen::Vector3d> points = VoxelDownsample(cloud.points, c.insert_voxel_m);
        const KdTree tree(points);
        std::vector<Eigen::Vector3d> normals =
            EstimateNormals(points, tree, c.normals, c.viewpoint_robot);
        std::vector<Eigen::Vector3d> points_map(points.size());
        for (std::size_t i = 0; i < points.size(); ++i) {
            points_map[i] = T_map_robot * points[i];
            normals[i] = T_map_robot.linear() * normals[i];
        }
        exact_map_.AddPoints(points_map, normals);
    }

    /// The far scan against the map of the near room at its true poses, from `guess`, with the
    /// free-space check as ScanRegistrar::AddScan runs it; `unchecked` receives the result
    /// before the check.
    IcpResult Align(const Eigen::Isometry3d& guess, bool facing_rule, bool graduated_loss = true,
                    IcpResult* unchecked = nullptr, bool retry = true) const {
        IcpConfig config = registrar_.config().icp;
        config.facing_rule = facing_rule;
        config.graduated_loss = graduated_loss;
        if (unchecked != nullptr) {
            *unchecked = AlignIcp(source_, source_normals_, exact_map_, guess, config);
        }
        const std::vector<Eigen::Vector3d> points = exact_map_.Points(0),
                                           normals = exact_map_.Normals(0);
        config.retry_without_coarse_phase = retry;
        return AlignIcpChecked(source_, source_normals_, {exact_map_, points, normals}, &*view_,
                               guess, config);
    }

    /// A registrar with `config` whose map holds the near-room scans at their poses.
    std::unique_ptr<ScanRegistrar> NearRoomMap(const ScanRegistrarConfig& config) const {
        auto registrar = std::make_unique<ScanRegistrar>(config);
        for (std::size_t k = 0; k < near_clouds_.size(); ++k)
            EXPECT_TRUE(registrar->AddScan(near_clouds_[k], poses_[k]).registered);
        return registrar;
    }

    bool AtTruth(const IcpResult& r) const {
        const geometry::PoseError e = geometry::ComparePoses(truth_, r.T_target_source);
        return e.translation_m <= 0.01 && e.rotation_rad <= geometry::DegToRad(0.1);
    }

    /// Seeded starts up to 0.5 m / max_deg from the truth, each with the far face within 0.1 m of
    /// the near face (a 0.3-0.5 m error across the wall, the rest random, the rotation about a
    /// random axis through the robot's origin), counted as StartCounts.
    StartCounts CountGoodStarts(double max_deg, int starts, std::uint32_t seed) const {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> across(-0.1, 0.1);
        StartCounts n;
        for (int k = 0; k < starts; ++k) {
            const double dx = across(rng);
            const double along_max = std::sqrt(0.25 - std::pow(0.4 + std::abs(dx), 2));
            Eigen::Isometry3d perturbation =
                test::RandomPerturbation(along_max, geometry::DegToRad(max_deg), rng);
            perturbation.translation().x() = dx;  // across the wall, in the far robot's frame
            const Eigen::Isometry3d guess = WallOnWallGuess(perturbation);
            IcpResult unchecked;
            const IcpResult results[3] = {Align(guess, true, true, &unchecked),
                                          Align(guess, false, true, nullptr, false),
                                          Align(guess, true, false, nullptr, false)};
            int* good[3] = {&n.with_rule, &n.without_rule, &n.fixed_kernel};
            for (int v = 0; v < 3; ++v) {
                const bool at_truth = AtTruth(results[v]);
                const FreeSpaceCheck& c = results[v].free_space;
                if (c.available && at_truth)
                    n.max_contradiction_at_truth =
                        std::max(n.max_contradiction_at_truth, c.contradiction);
                if (c.available && !at_truth)
                    n.min_contradiction_wrong =
                        std::min(n.min_contradiction_wrong, c.contradiction);
                *good[v] += results[v].converged && at_truth ? 1 : 0;
                n.wrong_converged += results[v].converged && !at_truth ? 1 : 0;
                EXPECT_FALSE(results[v].converged && !at_truth)
                    << "start " << k << " variant " << v << ": " << results[v].message;
            }
            n.first_attempt += unchecked.converged && AtTruth(unchecked) ? 1 : 0;
            const bool wrong_unchecked = unchecked.converged && !AtTruth(unchecked);
            n.wrong_converged_unchecked += wrong_unchecked ? 1 : 0;
            const bool rescued = results[0].retried && results[0].converged && AtTruth(results[0]);
            n.flagged += results[0].status == IcpStatus::kInconsistent ? 1 : 0;
            n.rescued += rescued ? 1 : 0;
            if (wrong_unchecked) {  // the old rule accepted it; the check must not
                EXPECT_GE(unchecked.inlier_fraction, unchecked_min_inlier_fraction_);
                EXPECT_TRUE(results[0].status == IcpStatus::kInconsistent || rescued)
                    << results[0].message;
            }
        }
        std::printf(
            "up to %.0f deg: %d of %d starts converged to the truth with the facing rule (%d at "
            "the first attempt, before the retry), %d without it, %d with the rule and a fixed "
            "kernel (d/3); wrong but converged: %d "
            "(with the rule, without the free-space check: %d; flagged inconsistent: %d, rescued "
            "by the retry: %d); "
            "free-space contradiction at most %.4f at the truth, at least %.4f at wrong poses\n",
            max_deg, n.with_rule, starts, n.first_attempt, n.without_rule, n.fixed_kernel,
            n.wrong_converged, n.wrong_converged_unchecked, n.flagged, n.rescued,
            n.max_contradiction_at_truth, n.min_contradiction_wrong);
        return n;
    }

    const test::Scene scene_ = test::TwoRoomsScene();
    std::vector<Eigen::Isometry3d> poses_;  // the near-room scans, then the far one
    Eigen::Isometry3d truth_ = Eigen::Isometry3d::Identity();  // the far scan's T_map_robot
    ScanRegistrar registrar_;
    VoxelHashMap exact_map_{registrar_.config().map};
    geometry::PointCloud far_;
    std::vector<Eigen::Vector3d> source_, source_normals_;
    std::vector<geometry::PointCloud> near_clouds_;  // the near-room scans, robot frame
    std::optional<SourceRangeImage> view_;           // the far scan's view of free space
    const double unchecked_min_inlier_fraction_ = registrar_.config().icp.min_inlier_fraction;
};

/// The metascan keeps each point's normal oriented towards the scanner that saw it: every map
/// normal here faces one of the two near-room viewpoints, in particular the wall's (near) face.
TEST_F(TwoRoomsTest, MapNormalsFaceTheViewpointsTheyWereSeenFrom) {
    const std::vector<Eigen::Vector3d> points = registrar_.Map().Points(0);
    std::vector<Correspondence> self;
    registrar_.Map().FindCorrespondences(points, 1e-3, self);
    ASSERT_EQ(self.size(), points.size());
    std::size_t with_normal = 0, on_wall = 0;
    for (const Correspondence& c : self) {
        if (c.target_normal.squaredNorm() < 0.5) continue;
        ++with_normal;
        bool faces_a_viewpoint = false;
        for (std::size_t k = 0; k + 1 < poses_.size(); ++k) {
            const Eigen::Vector3d eye = poses_[k] * registrar_.config().viewpoint_robot;
            faces_a_viewpoint |= c.target_normal.dot(eye - c.target_point) > 0.0;
        }
        EXPECT_TRUE(faces_a_viewpoint) << c.target_point.transpose();
        const Eigen::Vector3d& p = c.target_point;
        if (std::abs(p.x()) < 0.02 && std::abs(p.y()) > 0.9 && std::abs(p.y()) < 4.7 &&
            p.z() > 0.3 && p.z() < 2.1) {  // the near face, away from its edges
            ++on_wall;
            EXPECT_LT(c.target_normal.x(), -0.9);  // the near face faces the near room
        }
    }
    EXPECT_GT(with_normal, points.size() / 2);
    EXPECT_GT(on_wall, 20u);
}

/// The documented failure: without the rule, the far face stays on the near face.
TEST_F(TwoRoomsTest, WithoutTheRuleTheFarFaceStaysOnTheNearFace) {
    const IcpResult r = Align(WallOnWallGuess(Eigen::Isometry3d::Identity()), false);
    EXPECT_FALSE(r.facing_applied);
    const geometry::PoseError e = geometry::ComparePoses(truth_, r.T_target_source);
    EXPECT_GT(e.translation_m, 0.3) << r.message;
}

TEST_F(TwoRoomsTest, WithTheRuleTheWallOnWallStartConvergesToTheTruth) {
    const IcpResult r = Align(WallOnWallGuess(Eigen::Isometry3d::Identity()), true);
    EXPECT_TRUE(r.facing_applied);
    EXPECT_TRUE(r.converged) << r.message;
    test::ExpectPoseNear(truth_, r.T_target_source, geometry::DegToRad(0.1), 0.01);
}

/// The same through ScanRegistrar::AddScan, the mapper's path (default configuration).
TEST_F(TwoRoomsTest, ScanRegistrarRegistersTheScanThroughTheDoor) {
    const ScanRegistration r =
        registrar_.AddScan(far_, WallOnWallGuess(Eigen::Isometry3d::Identity()));
    EXPECT_TRUE(r.registered) << r.message;
    EXPECT_TRUE(r.icp.facing_applied);
    test::ExpectPoseNear(truth_, r.T_map_robot, geometry::DegToRad(0.1), 0.01);
}

/// The mapper's path with a wrong minimum (the facing rule off) and without the wide search:
/// AddScan reports the scan as not registered, keeps its odometry pose (identity correction) and
/// leaves the map alone.
TEST_F(TwoRoomsTest, ScanRegistrarKeepsTheGuessOfAnInconsistentScan) {
    ScanRegistrarConfig config = registrar_.config();
    config.icp.facing_rule = false;
    config.recovery.enabled = false;
    const std::unique_ptr<ScanRegistrar> registrar_with_map = NearRoomMap(config);
    ScanRegistrar& registrar = *registrar_with_map;
    const std::size_t map_points = registrar.Map().size();
    const Eigen::Isometry3d guess = WallOnWallGuess(Eigen::Isometry3d::Identity());
    const ScanRegistration r = registrar.AddScan(far_, guess);
    EXPECT_FALSE(r.registered);
    EXPECT_EQ(r.icp.status, IcpStatus::kInconsistent) << r.message;
    EXPECT_TRUE(r.T_map_robot.isApprox(guess));
    EXPECT_TRUE(r.T_correction.isApprox(Eigen::Isometry3d::Identity()));
    EXPECT_FALSE(r.added_to_map);
    EXPECT_EQ(registrar.Map().size(), map_points);
    EXPECT_NE(r.message.find("not registered: inconsistent"), std::string::npos) << r.message;
}

/// The same wrong minimum with the wide search (the default): a start of the search converges
/// 0.25 m / 4.5 deg off the truth, under the free-space limit (5.1 % of 8 %) but above the
/// search's stricter half of it, and no start reaches the truth without the facing rule: nothing
/// is recovered, the guess is kept and the map left alone.
TEST_F(TwoRoomsTest, TheWideSearchKeepsTheGuessWhenNoStartPasses) {
    ScanRegistrarConfig config = registrar_.config();
    config.icp.facing_rule = false;
    const std::unique_ptr<ScanRegistrar> registrar = NearRoomMap(config);
    const std::size_t map_points = registrar->Map().size();
    const Eigen::Isometry3d guess = WallOnWallGuess(Eigen::Isometry3d::Identity());
    const ScanRegistration r = registrar->AddScan(far_, guess);
    ASSERT_TRUE(r.recovery.attempted);
    EXPECT_GE(r.recovery.starts, 1);
    EXPECT_FALSE(r.recovery.recovered) << r.message;
    EXPECT_FALSE(r.registered);
    EXPECT_TRUE(r.T_map_robot.isApprox(guess));
    EXPECT_EQ(registrar->Map().size(), map_points);
    EXPECT_THAT(r.message, ::testing::HasSubstr("not registered: inconsistent"));
    EXPECT_THAT(r.message, ::testing::HasSubstr("the guess is kept"));
}

/// Perturbed wall-on-wall starts up to 10 deg through ScanRegistrar (default configuration,
/// seeded): every registration, with or without the wide search, lands at the truth, and the
/// search registers starts the registration from the guess could not. Measured (seed 23, 8
/// starts): 4 without the search, 5 with it.
TEST_F(TwoRoomsTest, TheWideSearchRegistersMoreStartsAndNoWrongOne) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> across(-0.1, 0.1);
    int before = 0, after = 0;
    const int starts = 8;
    for (int k = 0; k < starts; ++k) {
        const double dx = across(rng);
        Eigen::Isometry3d perturbation = test::RandomPerturbation(
            std::sqrt(0.25 - std::pow(0.4 + std::abs(dx), 2)), geometry::DegToRad(10.0), rng);
        perturbation.translation().x() = dx;
        const Eigen::Isometry3d guess = WallOnWallGuess(perturbation);
        for (const bool search : {false, true}) {
            ScanRegistrarConfig config = registrar_.config();
            config.recovery.enabled = search;
            const ScanRegistration r = NearRoomMap(config)->AddScan(far_, guess);
            if (!r.registered) continue;
            const geometry::PoseError e = geometry::ComparePoses(truth_, r.T_map_robot);
            EXPECT_LE(e.translation_m, 0.01) << k << ": " << r.message;
            EXPECT_LE(e.rotation_rad, geometry::DegToRad(0.1)) << k << ": " << r.message;
            ++(search ? after : before);
        }
    }
    std::printf("%d of %d starts registered without the wide search, %d with it\n", before, starts,
                after);
    EXPECT_GT(after, before);
}

/// Measured (seed 17, 24 starts, up to 3 deg): 23 with the rule (21 with the fixed kernel), 0
/// without it; the one other start with the rule converged 0.65 m / 12.5 deg off, which the
/// inlier-fraction rule alone accepted and the free-space check flags.
TEST_F(TwoRoomsTest, PerturbedWallOnWallStartsConvergeOnlyWithTheRule) {
    const StartCounts n = CountGoodStarts(3.0, 24, 17);
    EXPECT_GE(n.first_attempt, 22);
    EXPECT_GE(n.with_rule, n.first_attempt);
    EXPECT_LE(n.without_rule, 2);
    EXPECT_EQ(n.wrong_converged, 0);  // every wrong result is reported (also per start above)
    EXPECT_GE(n.wrong_converged_unchecked, 1);
}

/// Up to 10 deg: through a 1.4 m door the scan overlaps the map in a narrow cone, and rotation
/// errors move its far points by up to ~1 m, near or beyond the correspondence distance. A
/// kernel of d/3 from the start discounts those correct but distant pairs; the graduated kernel
/// keeps them while d shrinks. Measured (seed 17, 24 starts): 17 with it, 12 with the fixed one.
/// Of the 7 others, 4 converged to wrong minima (0.32-1.08 m, 6-19 deg off, inlier fractions
/// 0.25-0.31 above the limit of 0.2): without the free-space check they were reported converged.
/// Retrying the inconsistent and unfinished ones on all points, without the coarse phase
/// (AlignIcpChecked, the registrar's path), brings 2 more to the truth: 19.
TEST_F(TwoRoomsTest, PerturbedStartsUpToTenDegreesNeedTheGraduatedKernel) {
    const StartCounts n = CountGoodStarts(10.0, 24, 17);
    EXPECT_GE(n.first_attempt, 16);
    EXPECT_GE(n.first_attempt, n.fixed_kernel + 3);
    EXPECT_GE(n.with_rule, 18);  // the retry without the coarse phase: 19
    EXPECT_LE(n.without_rule, 2);
    EXPECT_EQ(n.wrong_converged, 0);
    EXPECT_GE(n.wrong_converged_unchecked, 3);
    EXPECT_GE(n.flagged + n.rescued, n.wrong_converged_unchecked);
}

/// Without the facing rule the wall-on-wall start converges a wall's thickness off with 41 %
/// inliers: the check reports it (the map's near face lies in front of the far face the scan saw)
/// and keeps the guess; ScanRegistrar then keeps the odometry pose and leaves the map alone.
TEST_F(TwoRoomsTest, AWrongMinimumIsReportedInconsistentAndKeepsTheGuess) {
    const Eigen::Isometry3d guess = WallOnWallGuess(Eigen::Isometry3d::Identity());
    IcpResult unchecked;
    const IcpResult r = Align(guess, false, true, &unchecked);
    ASSERT_TRUE(unchecked.converged) << unchecked.message;  // what the old rule returned
    EXPECT_GT(unchecked.inlier_fraction, registrar_.config().icp.min_inlier_fraction);
    EXPECT_GT(geometry::ComparePoses(truth_, unchecked.T_target_source).translation_m, 0.3);
    EXPECT_EQ(r.status, IcpStatus::kInconsistent);
    EXPECT_FALSE(r.converged);
    EXPECT_TRUE(r.free_space.available);
    EXPECT_GT(r.free_space.contradiction, registrar_.config().icp.free_space.max_contradiction);
    EXPECT_NE(r.message.find("inconsistent with the source's free space"), std::string::npos);
    EXPECT_TRUE(r.T_target_source.isApprox(guess));
    // At the truth the same check finds nothing against the pose.
    const IcpResult right = Align(guess, true);
    EXPECT_TRUE(right.converged) << right.message;
    EXPECT_TRUE(right.free_space.available);
    EXPECT_LT(right.free_space.contradiction, 0.01);
}

}  // namespace
}  // namespace ariadne::registration
