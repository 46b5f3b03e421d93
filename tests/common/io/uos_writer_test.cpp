// UosWriter: .3d/.pose/.frames that 3DTK reads (its frame: cm, left-handed, y up) and that the
// existing readers of common/io read back to the same points and poses within format precision.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "TempDir.hpp"
#include "geometry/Transform3.hpp"
#include "io/RecordedScan.hpp"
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

// A simulated scan of our scanner (full geometry, 37 x 24) in a closed 8 x 5.5 x 2.6 m room with
// an open doorway in the far wall (no return: invalid) and 3 % random dropouts: ranges from
// analytic ray casting, reflectance a function of the cell.
geometry::Scan3D SimulatedRoomScan(unsigned seed, std::size_t* invalid_cells) {
    geometry::ScannerGeometry g;
    g.points_per_slice = 37;
    g.slices = 24;
    g.max_range_m = 15.0;
    geometry::Scan3D scan = geometry::MakeEmptyScan(g);
    std::mt19937 rng(seed);
    std::bernoulli_distribution dropout(0.03);
    const Eigen::Vector3d lo(-3.0, -2.5, 0.0), hi(5.0, 3.0, 2.6);
    *invalid_cells = 0;
    for (int s = 0; s < g.slices; ++s) {
        const double pitch = scan.slice_pitch_rad[static_cast<std::size_t>(s)];
        const Eigen::Vector3d o = geometry::RayOriginInRobot(g, pitch);
        for (int p = 0; p < g.points_per_slice; ++p) {
            const Eigen::Vector3d d =
                geometry::RayDirectionInRobot(pitch, geometry::RayAzimuthRad(g, p));
            double t = 1e9;
            for (int k = 0; k < 3; ++k) {
                if (std::abs(d[k]) < 1e-12) continue;
                t = std::min(t, ((d[k] > 0 ? hi[k] : lo[k]) - o[k]) / d[k]);
            }
            const Eigen::Vector3d hit = o + t * d;
            const bool doorway =
                hit.x() > hi.x() - 1e-9 && std::abs(hit.y()) < 0.8 && hit.z() < 2.0;
            const std::size_t i = scan.Index(s, p);
            scan.valid[i] = !doorway && !dropout(rng) ? 1 : 0;
            scan.range_m[i] = static_cast<float>(t);
            scan.reflectance[i] = static_cast<float>((s * 7 + p) % 100) / 100.0F;
            if (!scan.valid[i]) ++*invalid_cells;
        }
    }
    return scan;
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

// What a run's scans/ holds (WriteUosScan of the organised scan) reads back as the same grid:
// the header gives W x H without any option, every cell keeps its line (invalid ones at the
// origin) and RecordedScan, as the replay sensor and `ariadne segment` use it, marks exactly the
// invalid cells and carries the valid points unchanged.
TEST(UosWriter, SimulatedScanWithInvalidCellsRoundTripsThroughWriteUosScan) {
    const test::TempDir dir;
    for (unsigned seed : {1u, 2u, 3u}) {
        std::size_t invalid = 0;
        const geometry::Scan3D scan = SimulatedRoomScan(seed, &invalid);
        ASSERT_GT(invalid, 20u);  // the doorway and dropouts are there
        ASSERT_LT(invalid, scan.CellCount() / 2);
        const Eigen::Isometry3d T = geometry::FromXyzRpy(1.5, -0.5, 0.0, 0.0, 0.0, 0.4);
        ASSERT_TRUE(WriteUosScan(dir.path() / "scans", 3, scan, T).ok());
        const auto file = dir.path() / "scans" / "scan003.3d";
        std::ifstream in(file);
        std::string first;
        std::getline(in, first);
        EXPECT_EQ(first, "37 x 24");  // exactly what 3DTK's uosHeaderTest skips

        const UosScan uos = ReadUosScan(file);
        ASSERT_TRUE(uos.ok()) << uos.error;
        EXPECT_EQ(uos.grid_width, 37);
        EXPECT_EQ(uos.grid_height, 24);
        ASSERT_EQ(uos.cloud_scan.size(), scan.CellCount());
        const RecordedScan r = ToRecordedScan(uos, file.string());
        ASSERT_TRUE(r.ok()) << r.error;
        EXPECT_FALSE(r.grid_inferred);
        EXPECT_EQ(r.scan.geometry.points_per_slice, 37);
        EXPECT_EQ(r.scan.geometry.slices, 24);
        EXPECT_EQ(r.invalid_cells, invalid);
        test::ExpectPoseNear(T, r.T_world_robot, 1e-7, 1e-7);
        for (int s = 0; s < 24; ++s) {
            for (int p = 0; p < 37; ++p) {
                const std::size_t i = scan.Index(s, p);
                ASSERT_EQ(r.scan.valid[i], scan.valid[i]) << "slice " << s << " point " << p;
                if (!scan.valid[i]) {
                    EXPECT_EQ(uos.cloud_scan.points[i], Eigen::Vector3d::Zero()) << i;
                    continue;
                }
                const Eigen::Vector3d truth = geometry::CellPointInRobot(scan, s, p);
                EXPECT_LT((r.scan.cell_points_robot[i].cast<double>() - truth).norm(), 1e-5) << i;
                EXPECT_NEAR(r.scan.reflectance[i], scan.reflectance[i], 1e-6) << i;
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
