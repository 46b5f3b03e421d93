#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "TempFile.hpp"
#include "io/UosFrame.hpp"
#include "io/UosReader.hpp"
#include "support/PoseAssertions.hpp"

namespace ariadne::io {
namespace {

using test::TempFile;
using ::testing::HasSubstr;

TEST(UosReader, HeaderlessScanInOurFrameWithPose) {
    const TempFile f("scan001.3d", "10.1 0 0\n0 100 200\n0 0 5000\n");
    f.Sibling("scan001.pose", "-3.1 -7.5 156.9\n1.36 -0.85 -0.56\n");
    const UosScan scan = ReadUosScan(f.path());
    ASSERT_TRUE(scan.ok()) << scan.error;
    ASSERT_EQ(scan.cloud_scan.size(), 3u);
    EXPECT_TRUE(scan.cloud_scan.points[1].isApprox(Eigen::Vector3d(2.0, 0.0, 1.0)));  // z fwd, y up
    EXPECT_TRUE(scan.cloud_scan.points[0].isApprox(Eigen::Vector3d(0.0, -0.101, 0.0)));  // x right
    EXPECT_EQ(scan.grid_width, 0);
    ASSERT_TRUE(scan.T_world_scan.has_value());
    const Eigen::Isometry3d expected = UosPoseToOurs({-3.1, -7.5, 156.9}, {1.36, -0.85, -0.56});
    EXPECT_TRUE(expected.isApprox(*scan.T_world_scan, 1e-12));
    EXPECT_NEAR(scan.T_world_scan->translation().x(), 1.569, 1e-12);
}

TEST(UosReader, OldGridHeaderReflectanceAndRangeFilter) {
    const TempFile f("scan000.3d", "2 x 2\n0 0 100 0.5\n0 0 20 0.1\n0 0 3276 0.2\n0 0 300 1\n");
    const UosScan scan = ReadUosScan(f.path(), Uos3dtkDatRangeFilter());
    ASSERT_TRUE(scan.ok()) << scan.error;
    EXPECT_EQ(scan.grid_width, 2);
    EXPECT_EQ(scan.grid_height, 2);
    EXPECT_EQ(scan.stats.points_in_file, 4u);
    EXPECT_EQ(scan.stats.dropped_range, 2u);  // 20 cm < 48 cm, 3276 cm > 3270 cm
    ASSERT_EQ(scan.cloud_scan.size(), 2u);
    ASSERT_TRUE(scan.cloud_scan.HasReflectance());
    EXPECT_FLOAT_EQ(scan.cloud_scan.reflectance[0], 0.5f);
    EXPECT_FALSE(scan.T_world_scan.has_value());
}

TEST(UosReader, ErrorsNameFileAndLine) {
    const TempFile f("scan002.3d", "1 2 3\n4 5\n");
    EXPECT_THAT(ReadUosScan(f.path()).error,
                HasSubstr("scan002.3d:2: expected 3 numbers, found 2"));
    const TempFile g("scan003.3d", "1 2 3\n");
    g.Sibling("scan003.pose", "1 2 3\n4 5 six\n");
    EXPECT_THAT(ReadUosScan(g.path()).error,
                HasSubstr("scan003.pose:2: 'six' is not a finite number"));
    const TempFile p("p.pose", "1 2 3\n");
    EXPECT_THAT(ReadUosPose(p.path()).error, HasSubstr("expected 2 lines, found 1"));
}

TEST(UosReader, FramesAreColumnMajorInCentimetres) {
    const Eigen::Matrix4d M = EulerToMatrix4({10, 20, 300}, {0.1, -0.2, 0.05});
    std::string line;
    char buffer[64];
    for (double v : ToColumnMajor(M)) {
        std::snprintf(buffer, sizeof(buffer), "%.17g ", v);
        line += buffer;
    }
    const TempFile f("scan001.frames", line + "2\n" + line + "1\n");
    const UosFramesReadResult frames = ReadUosFrames(f.path());
    ASSERT_TRUE(frames.ok()) << frames.error;
    ASSERT_EQ(frames.T_world_scan.size(), 2u);
    EXPECT_EQ(frames.tags[0], 2);
    EXPECT_TRUE(UosTransformToOurs(M).isApprox(frames.T_world_scan.back(), 1e-12));
    const TempFile bad("bad.frames", "1 2 3\n");
    EXPECT_THAT(ReadUosFrames(bad.path()).error,
                HasSubstr("bad.frames:1: expected 17 numbers, found 3"));
}

}  // namespace
}  // namespace ariadne::io
