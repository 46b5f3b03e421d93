// `ariadne scan`: one simulated scan written as PLY (world frame), uos and PNG images, read back
// with the readers of common/io; bad input gets a clear message and a non-zero exit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "geometry/Transform3.hpp"
#include "io/PlyReader.hpp"
#include "io/UosReader.hpp"
#include "support/PoseAssertions.hpp"
#include "CliRun.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

CliOutcome Scan(std::vector<std::string> args) {
    args.insert(args.begin(), "scan");
    return RunAriadne(std::move(args), std::chrono::seconds(60));
}

TEST(ScanCommand, WritesPlyUosAndImagesThatReadBack) {
    const auto dir = TestDataDir();
    const auto ply = dir / "scan.ply";
    const CliOutcome o =
        Scan({"--world", "small_room", "--pose", "2.0,2.5,30", "--resolution", "181x128", "--seed",
              "4", "--out", ply.string(), "--uos", (dir / "uos").string(), "--range-image",
              (dir / "range.png").string(), "--reflectance-image", (dir / "refl.png").string()});
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_THAT(o.out, HasSubstr("23168 of 23168 cells valid"));  // a closed room with a ceiling
    // PLY: the valid cells in the world frame, metres: inside the room (6 x 5 x 2.6 m, 0.2 m
    // walls, the closet beyond x = 6 reaching 7.8 m).
    const io::CloudReadResult cloud = io::ReadPly(ply);
    ASSERT_TRUE(cloud.ok()) << cloud.error;
    ASSERT_EQ(cloud.cloud.size(), 23168u);
    EXPECT_TRUE(cloud.cloud.HasReflectance());
    for (const Eigen::Vector3d& p : cloud.cloud.points) {
        ASSERT_GE(p.x(), -0.11);
        ASSERT_LE(p.x(), 7.91);
        ASSERT_GE(p.y(), -0.11);
        ASSERT_LE(p.y(), 5.11);
        ASSERT_GE(p.z(), -0.05);  // the floor, with 1 cm range noise
        ASSERT_LE(p.z(), 2.65);
    }
    // uos: the organised grid in the robot frame with the pose beside it; placing its points
    // with the pose gives the PLY's world points.
    const io::UosScan uos = io::ReadUosScan(dir / "uos" / "scan000.3d");
    ASSERT_TRUE(uos.ok()) << uos.error;
    EXPECT_EQ(uos.grid_width, 181);
    EXPECT_EQ(uos.grid_height, 128);
    ASSERT_TRUE(uos.T_world_scan);
    ExpectPoseNear(geometry::FromXyzRpy(2.0, 2.5, 0.0, 0.0, 0.0, 30.0 * M_PI / 180.0),
                   *uos.T_world_scan, 1e-7, 1e-7);
    ASSERT_EQ(uos.cloud_scan.size(), cloud.cloud.size());  // every cell valid: same order
    for (std::size_t i = 0; i < uos.cloud_scan.size(); i += 97) {
        const Eigen::Vector3d world = *uos.T_world_scan * uos.cloud_scan.points[i];
        ASSERT_LT((world - cloud.cloud.points[i]).norm(), 1e-5) << i;
    }
    // Images: one row per slice, one column per ray.
    for (const char* name : {"range.png", "refl.png"}) {
        const cv::Mat image = cv::imread((dir / name).string(), cv::IMREAD_UNCHANGED);
        ASSERT_EQ(image.type(), CV_8UC1) << name;
        EXPECT_EQ(image.rows, 128);
        EXPECT_EQ(image.cols, 181);
        EXPECT_EQ(cv::countNonZero(image), 181 * 128) << name << ": every cell valid, none black";
    }
}

TEST(ScanCommand, SameSeedSameScanAndDefaultPoseIsTheWorldStart) {
    const auto dir = TestDataDir();
    for (const char* name : {"a.ply", "b.ply"}) {
        ASSERT_EQ(Scan({"--world", "small_room", "--resolution", "181x128", "--seed", "3", "--out",
                        (dir / name).string()})
                      .status,
                  0);
    }
    const auto a = io::ReadPly(dir / "a.ply"), b = io::ReadPly(dir / "b.ply");
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a.cloud.points, b.cloud.points);
    const CliOutcome o = Scan(
        {"--world", "small_room", "--resolution", "181x128", "--out", (dir / "c.ply").string()});
    EXPECT_THAT(o.out, HasSubstr("from (1.200, 1.500, 0.00 deg)"));
}

TEST(ScanCommand, BadInputIsExplained) {
    const auto out = (TestDataDir() / "x.ply").string();
    CliOutcome o = Scan({"--world", "atlantis", "--out", out});
    EXPECT_NE(o.status, 0);
    EXPECT_THAT(o.err, HasSubstr("atlantis"));
    EXPECT_THAT(o.err, HasSubstr("small_room"));
    o = Scan({"--world", "small_room", "--pose", "1,2", "--out", out});
    EXPECT_NE(o.status, 0);
    EXPECT_THAT(o.err, HasSubstr("--pose: '1,2' is not X,Y,YAW_DEG"));
    o = Scan({"--world", "small_room", "--pose", "0,2.5,0", "--out", out});  // in the west wall
    EXPECT_NE(o.status, 0);
    EXPECT_THAT(o.err, HasSubstr("is not a place for the robot"));
    o = Scan({"--world", "small_room", "--resolution", "180x256", "--out", out});
    EXPECT_NE(o.status, 0);
    EXPECT_THAT(o.err, HasSubstr("--resolution: '180x256'"));
    o = Scan({"--world", "small_room"});
    EXPECT_NE(o.status, 0);
    EXPECT_THAT(o.err, HasSubstr("nothing to write"));
    o = Scan({"--world", "small_room", "--out", "/nonexistent/dir/x.ply"});
    EXPECT_NE(o.status, 0);
    EXPECT_THAT(o.err, HasSubstr("/nonexistent/dir/x.ply: cannot open for writing"));
}

}  // namespace
}  // namespace ariadne::test
