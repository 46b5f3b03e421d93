// Reads the third-party real scans (../shared/data/real-scans) with every reader and checks the
// counts and conventions their README states. Label: realdata.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/Transform3.hpp"
#include "io/DelimitedTextReader.hpp"
#include "io/PcdReader.hpp"
#include "io/ReadPointCloud.hpp"
#include "io/UosReader.hpp"
#include "io/VtkReader.hpp"
#include "support/PoseAssertions.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::io {
namespace {

TEST(RealScansIo, VelodynePcdBinaryWithOriginPoints) {
    ARIADNE_REQUIRE_REAL_SCANS(dir);
    const auto path = dir / "koide3-velodyne-pair/251370668.pcd";
    const CloudReadResult all = ReadPcd(path);
    ASSERT_TRUE(all.ok()) << all.error;
    EXPECT_EQ(all.stats.points_in_file, 69088u);
    ReaderConfig config;
    config.drop_origin_points = true;
    const CloudReadResult r = ReadPcd(path, config);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_GT(r.stats.dropped_origin, 4000u);  // README: about 5,000 exact zeros
    EXPECT_LT(r.stats.dropped_origin, 6000u);
    EXPECT_EQ(r.cloud.size() + r.stats.dropped_origin + r.stats.dropped_non_finite, 69088u);
    EXPECT_TRUE(r.cloud.HasReflectance());
}

TEST(RealScansIo, LibpointmatcherVtkAndCsv) {
    ARIADNE_REQUIRE_REAL_SCANS(dir);
    const auto lpm = dir / "libpointmatcher-examples";
    const CloudReadResult vtk = ReadVtk(lpm / "cloud.00000.vtk");
    ASSERT_TRUE(vtk.ok()) << vtk.error;
    EXPECT_EQ(vtk.cloud.size(), 24989u);
    EXPECT_EQ(ReadPointCloud(lpm / "cloud.00001.vtk").cloud.size(), 25193u);
    const CloudReadResult with_header = ReadCsv(lpm / "car_cloud400.csv");
    ASSERT_TRUE(with_header.ok()) << with_header.error;
    EXPECT_EQ(with_header.cloud.size(), 24989u);  // the same cloud as cloud.00000, re-posed
    const CloudReadResult headerless = ReadCsv(lpm / "car_cloud401.csv");
    ASSERT_TRUE(headerless.ok()) << headerless.error;
    EXPECT_EQ(headerless.cloud.size(), 25193u);
    // Rigid motion keeps distances: compare two inter-point distances with cloud.00000.
    const auto& a = vtk.cloud.points;
    const auto& b = with_header.cloud.points;
    EXPECT_NEAR((a[0] - a[1000]).norm(), (b[0] - b[1000]).norm(), 2e-3);
    EXPECT_NEAR((a[5] - a[20000]).norm(), (b[5] - b[20000]).norm(), 2e-3);
}

TEST(RealScansIo, ThreeDtkScansPosesAndFrames) {
    ARIADNE_REQUIRE_REAL_SCANS(dir);
    const auto tk = dir / "3dtk-dat";
    const UosScan raw = ReadUosScan(tk / "scan001.3d");
    ASSERT_TRUE(raw.ok()) << raw.error;
    EXPECT_EQ(raw.stats.points_in_file, 81360u);
    const UosScan scan = ReadUosScan(tk / "scan001.3d", Uos3dtkDatRangeFilter());
    ASSERT_TRUE(scan.ok()) << scan.error;
    EXPECT_GT(scan.cloud_scan.size(), 77000u);  // README: 77.6k-77.8k after the filter
    EXPECT_LT(scan.cloud_scan.size(), 78500u);
    // Ours is z-up: the floor lies below the scanner, so the lowest points have negative z and
    // most points are in front (+x), the scanner looking forward.
    double min_z = 0.0, mean_x = 0.0;
    for (const auto& p : scan.cloud_scan.points) {
        min_z = std::min(min_z, p.z());
        mean_x += p.x();
    }
    EXPECT_LT(min_z, -0.3);
    EXPECT_GT(mean_x / static_cast<double>(scan.cloud_scan.size()), 0.5);
    // The .pose reproduces the slam6d frames of commit 89ad9082 (README).
    ASSERT_TRUE(scan.T_world_scan.has_value());
    const UosFramesReadResult frames = ReadUosFrames(tk / "frames-history/89ad9082/scan001.frames");
    ASSERT_TRUE(frames.ok()) << frames.error;
    // The frames hold 6 significant digits: compare entries, not the (ill-conditioned) angle.
    const Eigen::Matrix4d diff = frames.T_world_scan.back().matrix() - scan.T_world_scan->matrix();
    EXPECT_LT((diff.topLeftCorner<3, 3>().cwiseAbs().maxCoeff()), 2e-6);
    EXPECT_LT((diff.topRightCorner<3, 1>().norm()), 1e-5);
    // scan001 stands about 1.57 m ahead of scan000 (3DTK z = 156.9 cm is our x).
    EXPECT_NEAR(scan.T_world_scan->translation().x(), 1.569, 1e-3);
}

}  // namespace
}  // namespace ariadne::io
