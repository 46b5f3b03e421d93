// The free-space check of a registration (FreeSpace.hpp, FreeSpaceVerdict.hpp): target surfaces
// the source's scanner looked through contradict the pose.
#include <gtest/gtest.h>

#include "registration/FreeSpace.hpp"
#include "registration/FreeSpaceVerdict.hpp"

namespace ariadne::registration {
namespace {

/// A 4 x 4 m wall at x = wall_x (y, z in [-2, 2]), sampled every 5 cm, normals towards -x.
void Wall(double wall_x, std::vector<Eigen::Vector3d>& points,
          std::vector<Eigen::Vector3d>* normals = nullptr) {
    for (double y = -2.0; y <= 2.0; y += 0.05) {
        for (double z = -2.0; z <= 2.0; z += 0.05) {
            points.emplace_back(wall_x, y, z);
            if (normals != nullptr) normals->push_back(-Eigen::Vector3d::UnitX());
        }
    }
}

/// The source saw a wall 5 m ahead of its scanner (at the origin).
class FreeSpaceTest : public ::testing::Test {
  protected:
    void SetUp() override { Wall(5.0, seen_); }
    std::vector<Eigen::Vector3d> seen_;
    FreeSpaceConfig config_;
};

TEST_F(FreeSpaceTest, ConfirmsTheSeenSurfaceIgnoresWhatItHidesAndFlagsWhatItLookedThrough) {
    const SourceRangeImage view(seen_, Eigen::Vector3d::Zero(), config_.bin_rad);
    std::vector<Eigen::Vector3d> at, behind, in_front;
    Wall(5.03, at);       // the same wall, 3 cm off: within the margin
    Wall(7.0, behind);    // hidden behind it: no evidence either way
    Wall(3.0, in_front);  // where the source saw through, 2 m before its returns
    const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
    const FreeSpaceCheck a = CheckFreeSpace(view, at, {}, I, 0.1, config_);
    EXPECT_TRUE(a.available);
    EXPECT_EQ(a.violations, 0u);
    EXPECT_GT(a.confirmed, at.size() / 2);
    EXPECT_EQ(a.contradiction, 0.0);
    const FreeSpaceCheck b = CheckFreeSpace(view, behind, {}, I, 0.1, config_);
    EXPECT_EQ(b.violations + b.confirmed, 0u);
    EXPECT_FALSE(b.available);
    // The nearer wall subtends more than the seen one: only its part in the source's view counts.
    const FreeSpaceCheck c = CheckFreeSpace(view, in_front, {}, I, 0.1, config_);
    EXPECT_TRUE(c.available);
    EXPECT_GT(c.violations, in_front.size() / 4);
    EXPECT_EQ(c.confirmed, 0u);
    EXPECT_DOUBLE_EQ(c.contradiction, 1.0);
    // Moving the source 2 m back (T_target_source) puts the seen wall at 7 m in the target.
    Eigen::Isometry3d back = Eigen::Isometry3d::Identity();
    back.translation().x() = 2.0;
    EXPECT_EQ(CheckFreeSpace(view, behind, {}, back, 0.1, config_).violations, 0u);
    EXPECT_GT(CheckFreeSpace(view, behind, {}, back, 0.1, config_).confirmed, 0u);
}

TEST_F(FreeSpaceTest, OnlyPlanarTargetPointsCountWhenNormalsAreGiven) {
    const SourceRangeImage view(seen_, Eigen::Vector3d::Zero(), config_.bin_rad);
    std::vector<Eigen::Vector3d> in_front, normals;
    Wall(3.0, in_front, &normals);
    for (std::size_t i = 0; i < normals.size(); i += 2) normals[i].setZero();  // e.g. foliage
    const FreeSpaceCheck all =
        CheckFreeSpace(view, in_front, {}, Eigen::Isometry3d::Identity(), 0.1, config_);
    const FreeSpaceCheck planar =
        CheckFreeSpace(view, in_front, normals, Eigen::Isometry3d::Identity(), 0.1, config_);
    ASSERT_GT(all.violations, 100u);
    EXPECT_NEAR(static_cast<double>(planar.violations) / static_cast<double>(all.violations), 0.5,
                0.05);
}

TEST_F(FreeSpaceTest, RejectIfContradictedDemotesOnlyKeptEstimatesBeyondTheLimit) {
    const SourceRangeImage view(seen_, Eigen::Vector3d::Zero(), config_.bin_rad);
    std::vector<Eigen::Vector3d> in_front, at;
    Wall(3.0, in_front);
    Wall(5.0, at);
    IcpConfig icp;
    Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
    guess.translation() << 0.1, 0.2, 0.0;
    IcpResult r;
    r.status = IcpStatus::kConverged;
    r.converged = true;
    r.message = "converged after 5 iterations";
    RejectIfContradicted(view, in_front, {}, guess, icp, r);
    EXPECT_EQ(r.status, IcpStatus::kInconsistent);
    EXPECT_EQ(ToString(r.status), "inconsistent");
    EXPECT_FALSE(r.converged);
    EXPECT_TRUE(r.T_target_source.isApprox(guess));
    EXPECT_NE(r.message.find("limit 8.0%"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("converged after 5 iterations"), std::string::npos) << r.message;

    IcpResult ok;
    ok.status = IcpStatus::kMaxIterations;
    RejectIfContradicted(view, at, {}, guess, icp, ok);
    EXPECT_EQ(ok.status, IcpStatus::kMaxIterations);
    EXPECT_TRUE(ok.free_space.available);
    EXPECT_TRUE(ok.T_target_source.isApprox(Eigen::Isometry3d::Identity()));

    IcpResult failed;
    failed.status = IcpStatus::kDiverged;
    RejectIfContradicted(view, in_front, {}, guess, icp, failed);
    EXPECT_EQ(failed.status, IcpStatus::kDiverged);
    EXPECT_FALSE(failed.free_space.available);

    icp.free_space.enabled = false;
    IcpResult unchecked;
    unchecked.status = IcpStatus::kConverged;
    unchecked.converged = true;
    RejectIfContradicted(view, in_front, {}, guess, icp, unchecked);
    EXPECT_TRUE(unchecked.converged);
}

TEST(FreeSpaceConfig, ValidateNamesEachProblem) {
    FreeSpaceConfig c;
    EXPECT_TRUE(Validate(c).empty());
    c.bin_rad = 0.0;
    c.max_contradiction = 1.5;
    c.min_range_m = -1.0;
    c.min_visible_points = 0;
    c.min_margin_m = -0.1;
    EXPECT_EQ(Validate(c).size(), 5u);
    IcpConfig icp;
    icp.free_space.max_contradiction = -0.1;
    ASSERT_EQ(Validate(icp).size(), 1u);
    EXPECT_NE(Validate(icp).front().find("icp.free_space.max_contradiction"), std::string::npos);
}

}  // namespace
}  // namespace ariadne::registration
