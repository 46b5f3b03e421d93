// UosWriter: .3d/.pose/.frames that 3DTK reads (its frame: cm, left-handed, y up) and that the
// existing readers of common/io read back to the same points and poses within format precision.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "TempDir.hpp"
#include "geometry/Transform3.hpp"
#include "io/UosFrame.hpp"
#include "io/UosReader.hpp"
#include "io/UosWriter.hpp"
#include "support/PoseAssertions.hpp"

namespace ariadne::io {
namespace {

using ::testing::HasSubstr;

std::string ReadText(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A scan of our geometry at a small resolution with random ranges, reflectances and holes.
geometry::Scan3D RandomScan(unsigned seed) {
    geometry::ScannerGeometry g;
    g.points_per_slice = 19;
    g.slices = 12;
    geometry::Scan3D scan = geometry::MakeEmptyScan(g);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> range(0.3F, 25.0F), refl(0.0F, 1.0F);
    std::bernoulli_distribution valid(0.8);
    for (std::size_t i = 0; i < scan.CellCount(); ++i) {
        scan.valid[i] = valid(rng) ? 1 : 0;
        scan.range_m[i] = range(rng);
        scan.reflectance[i] = refl(rng);
    }
    return scan;
}

Eigen::Isometry3d RandomPose(std::mt19937& rng) {
    std::uniform_real_distribution<double> t(-50.0, 50.0), a(-3.0, 3.0), tilt(-0.3, 0.3);
    return geometry::FromXyzRpy(t(rng), t(rng), t(rng) / 10, tilt(rng), tilt(rng), a(rng));
}

TEST(UosWriter, PointsAreWrittenInThe3dtkFrameInCentimetres) {
    const test::TempDir dir;
    geometry::PointCloud cloud;
    cloud.points = {{1.0, 2.0, 0.5}};  // 1 m forward, 2 m left, 0.5 m up (ours)
    const auto file = dir.path() / "scan000.3d";
    ASSERT_TRUE(WriteUos3d(file, cloud).ok());
    // 3DTK: x right (= -left), y up, z forward.
    EXPECT_EQ(ReadText(file), "-200.0000 50.0000 100.0000\n");
    cloud.reflectance = {0.25F};
    ASSERT_TRUE(WriteUos3d(file, cloud, {true, 1}).ok());
    EXPECT_EQ(ReadText(file), "-200.0 50.0 100.0 0.25\n");
}

TEST(UosWriter, OrganisedScanRoundTripKeepsGridAndPoints) {
    const test::TempDir dir;
    for (unsigned seed : {1u, 2u, 3u, 4u}) {
        const geometry::Scan3D scan = RandomScan(seed);
        const auto file = dir.path() / "scan001.3d";
        ASSERT_TRUE(WriteUos3d(file, scan).ok());
        const UosScan read = ReadUosScan(file);
        ASSERT_TRUE(read.ok()) << read.error;
        EXPECT_EQ(read.grid_width, 19);
        EXPECT_EQ(read.grid_height, 12);
        ASSERT_EQ(read.cloud_scan.size(), scan.CellCount());  // invalid cells keep their line
        ASSERT_TRUE(read.cloud_scan.HasReflectance());
        for (int s = 0; s < 12; ++s) {
            for (int p = 0; p < 19; ++p) {
                const std::size_t i = scan.Index(s, p);
                const Eigen::Vector3d& got = read.cloud_scan.points[i];
                if (!scan.valid[i]) {
                    EXPECT_EQ(got, Eigen::Vector3d::Zero()) << i;
                    EXPECT_EQ(read.cloud_scan.reflectance[i], 0.0F);
                    continue;
                }
                // 4 decimals of cm: 0.5 um, far below the float range's 2 um at 25 m.
                EXPECT_LT((got - geometry::CellPointInRobot(scan, s, p)).norm(), 1e-6) << i;
                EXPECT_NEAR(read.cloud_scan.reflectance[i], scan.reflectance[i], 1e-6) << i;
            }
        }
    }
}

TEST(UosWriter, PoseRoundTripThroughTheReader) {
    const test::TempDir dir;
    std::mt19937 rng(11);
    for (int k = 0; k < 50; ++k) {
        const Eigen::Isometry3d T = RandomPose(rng);
        const auto file = dir.path() / "scan000.pose";
        ASSERT_TRUE(WriteUosPose(file, T).ok());
        const UosPoseReadResult read = ReadUosPose(file);
        ASSERT_TRUE(read.ok()) << read.error;
        // ExpectPoseNear's acos cannot resolve rotations below ~2e-8 rad; the matrix check is
        // the tight one (3DTK's Euler angles lose digits near theta_y = +-90 deg, gimbal lock).
        test::ExpectPoseNear(T, read.T_world_scan, 1e-7, 1e-7);
        EXPECT_LT((read.T_world_scan.linear() - T.linear()).cwiseAbs().maxCoeff(), 1e-8);
    }
}

TEST(UosWriter, PoseFileIsTranslationInCmThenDegrees) {
    const test::TempDir dir;
    const auto file = dir.path() / "scan000.pose";
    // 1.5 m forward, 0.25 m left, turned 90 deg left: 3DTK x = -25 cm, z = 150 cm; a left turn
    // about our z (up) is a turn about 3DTK's y (up), negated by the reflection: -90 deg.
    const Eigen::Isometry3d T = geometry::FromXyzRpy(1.5, 0.25, 0.0, 0.0, 0.0, M_PI / 2);
    ASSERT_TRUE(WriteUosPose(file, T).ok());
    std::istringstream text(ReadText(file));
    double v[6];
    for (double& x : v) text >> x;
    EXPECT_NEAR(v[0], -25.0, 1e-9);
    EXPECT_NEAR(v[1], 0.0, 1e-9);
    EXPECT_NEAR(v[2], 150.0, 1e-9);
    EXPECT_NEAR(v[3], 0.0, 1e-9);
    EXPECT_NEAR(v[4], -90.0, 1e-9);
    EXPECT_NEAR(v[5], 0.0, 1e-9);
}

TEST(UosWriter, FramesRoundTripThroughTheReader) {
    const test::TempDir dir;
    std::mt19937 rng(12);
    std::vector<Eigen::Isometry3d> poses;
    for (int k = 0; k < 5; ++k) poses.push_back(RandomPose(rng));
    const auto file = UosFramesPath(dir.path(), 3);
    EXPECT_EQ(file.filename(), "scan003.frames");
    ASSERT_TRUE(WriteUosFrames(file, poses, {0, 1, 1, 2, 2}).ok());
    const UosFramesReadResult read = ReadUosFrames(file);
    ASSERT_TRUE(read.ok()) << read.error;
    ASSERT_EQ(read.T_world_scan.size(), 5u);
    EXPECT_EQ(read.tags, (std::vector<int>{0, 1, 1, 2, 2}));
    for (int k = 0; k < 5; ++k) {
        EXPECT_TRUE(read.T_world_scan[k].isApprox(poses[k], 1e-10)) << k;
        test::ExpectPoseNear(poses[k], read.T_world_scan[k], 1e-7, 1e-9);
    }
}

TEST(UosWriter, WriteUosScanWritesTheNumberedPairInAFolderItCreates) {
    const test::TempDir dir;
    const geometry::Scan3D scan = RandomScan(5);
    const Eigen::Isometry3d T = geometry::FromXyzRpy(2.0, -1.0, 0.0, 0.0, 0.0, 0.7);
    const auto scans = dir.path() / "run" / "scans";
    ASSERT_TRUE(WriteUosScan(scans, 12, scan, T).ok());
    const UosScan read = ReadUosScan(scans / "scan012.3d");
    ASSERT_TRUE(read.ok()) << read.error;
    ASSERT_TRUE(read.T_world_scan.has_value());
    test::ExpectPoseNear(T, *read.T_world_scan, 1e-7, 1e-7);
}

TEST(UosWriter, BadInputIsAnErrorNamingTheFile) {
    const test::TempDir dir;
    Eigen::Isometry3d sheared = Eigen::Isometry3d::Identity();
    sheared.linear()(0, 1) = 0.3;
    EXPECT_THAT(WriteUosPose(dir.path() / "a.pose", sheared).error,
                HasSubstr("a.pose: the pose is not rigid"));
    EXPECT_THAT(
        WriteUosFrames(dir.path() / "a.frames", {Eigen::Isometry3d::Identity()}, {1, 2}).error,
        HasSubstr("2 tags for 1 poses"));
    geometry::Scan3D broken = RandomScan(6);
    broken.range_m.pop_back();
    EXPECT_THAT(WriteUos3d(dir.path() / "b.3d", broken).error,
                HasSubstr("b.3d: not a consistent scan"));
    EXPECT_THAT(WriteUos3d(dir.path() / "c.3d", RandomScan(6), {true, 12}).error,
                HasSubstr("decimals"));
    EXPECT_THAT(WriteUosScan(dir.path(), -1, RandomScan(6), {}).error,
                HasSubstr("index must be >= 0"));
}

}  // namespace
}  // namespace ariadne::io
