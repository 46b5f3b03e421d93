#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TempFile.hpp"
#include "io/PlyReader.hpp"

namespace ariadne::io {
namespace {

using test::AppendBytes;
using test::TempFile;
using ::testing::HasSubstr;

TEST(PlyReader, AsciiWithIntensityAndFaces) {
    const TempFile f(
        "a.ply",
        "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\nproperty uchar intensity\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "1 2 3 255\n4 5 6 0\n-1.5 0.5 2e-1 51\n3 0 1 2\n");
    const CloudReadResult r = ReadPly(f.path());
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_EQ(r.cloud.size(), 3u);
    EXPECT_TRUE(r.cloud.points[2].isApprox(Eigen::Vector3d(-1.5, 0.5, 0.2)));
    ASSERT_TRUE(r.cloud.HasReflectance());
    EXPECT_FLOAT_EQ(r.cloud.reflectance[0], 1.0f);  // uchar scaled by 1/255
    EXPECT_FLOAT_EQ(r.cloud.reflectance[2], 0.2f);
    EXPECT_DOUBLE_EQ(r.stats.reflectance_scale, 1.0 / 255.0);
}

TEST(PlyReader, BinaryLittleEndianWithDoubleAndExtraProperty) {
    std::string s =
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty double x\n"
        "property double y\nproperty double z\nproperty float nx\nend_header\n";
    for (double v : {1.0, 2.0, 3.0}) AppendBytes(s, v);
    AppendBytes(s, 0.5f);
    for (double v : {-4.0, 5.5, 6.25}) AppendBytes(s, v);
    AppendBytes(s, 0.5f);
    const TempFile f("b.ply", s);
    const CloudReadResult r = ReadPly(f.path());
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_EQ(r.cloud.size(), 2u);
    EXPECT_TRUE(r.cloud.points[1].isApprox(Eigen::Vector3d(-4.0, 5.5, 6.25)));
    EXPECT_FALSE(r.cloud.HasReflectance());
}

TEST(PlyReader, BinaryBigEndianSkipsListElementBeforeVertices) {
    std::string s =
        "ply\nformat binary_big_endian 1.0\nelement meta 1\nproperty list uchar short ids\n"
        "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    s += '\x02';
    s += std::string("\x00\x07\x00\x08", 4);
    for (float v : {1.0f, -2.0f, 0.5f}) {
        std::string b(reinterpret_cast<const char*>(&v), 4);
        s += std::string(b.rbegin(), b.rend());
    }
    const TempFile f("c.ply", s);
    const CloudReadResult r = ReadPly(f.path());
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_EQ(r.cloud.size(), 1u);
    EXPECT_TRUE(r.cloud.points[0].isApprox(Eigen::Vector3d(1.0, -2.0, 0.5)));
}

TEST(PlyReader, ErrorsNameFileAndLine) {
    const TempFile bad_number("n.ply",
                              "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                              "property float y\nproperty float z\nend_header\n1 2 3\n4 five 6\n");
    const CloudReadResult r = ReadPly(bad_number.path());
    EXPECT_FALSE(r.ok());
    EXPECT_THAT(r.error, HasSubstr("n.ply:9: 'five' is not a number (property y)"));
    EXPECT_TRUE(r.cloud.empty());

    const TempFile short_line("s.ply",
                              "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                              "property float y\nproperty float z\nend_header\n1 2\n");
    EXPECT_THAT(ReadPly(short_line.path()).error,
                HasSubstr("s.ply:8: expected 3 vertex values, found 2"));

    const TempFile no_z("z.ply",
                        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                        "y\nend_header\n1 2\n");
    EXPECT_THAT(ReadPly(no_z.path()).error, HasSubstr("no scalar property 'z'"));

    const TempFile truncated(
        "t.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n0123456789ab");
    EXPECT_THAT(ReadPly(truncated.path()).error, HasSubstr("truncated in vertex 1 of 2"));

    const TempFile not_ply("x.ply", "solid stl\n");
    EXPECT_THAT(ReadPly(not_ply.path()).error, HasSubstr("x.ply:1: not a PLY file"));
    EXPECT_THAT(ReadPly("/nonexistent/none.ply").error, HasSubstr("none.ply: no such file"));
}

TEST(PlyReader, FiltersAreCountedNotSilent) {
    const TempFile f("f.ply",
                     "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                     "property float z\nend_header\n0 0 0\n10 0 0\n1 0 0\nnan 1 1\n");
    ReaderConfig config;
    config.drop_origin_points = true;
    config.max_range_m = 5.0;
    const CloudReadResult r = ReadPly(f.path(), config);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.cloud.size(), 1u);
    EXPECT_EQ(r.stats.points_in_file, 4u);
    EXPECT_EQ(r.stats.dropped_origin, 1u);
    EXPECT_EQ(r.stats.dropped_range, 1u);
    EXPECT_EQ(r.stats.dropped_non_finite, 1u);
}

}  // namespace
}  // namespace ariadne::io
