// PlyWriter: binary PLY that the existing reader (and so CloudCompare, Open3D, 3DTK's ply
// reader) reads back to the same points within float precision.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>

#include "TempDir.hpp"
#include "io/PlyReader.hpp"
#include "io/PlyWriter.hpp"

namespace ariadne::io {
namespace {

using ::testing::HasSubstr;

geometry::PointCloud RandomCloud(std::size_t n, bool with_reflectance, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coord(-40.0, 40.0);
    std::uniform_real_distribution<float> refl(0.0F, 1.0F);
    geometry::PointCloud cloud;
    for (std::size_t i = 0; i < n; ++i) {
        cloud.points.emplace_back(coord(rng), coord(rng), coord(rng) / 10.0);
        if (with_reflectance) cloud.reflectance.push_back(refl(rng));
    }
    return cloud;
}

void ExpectSameWithinFloat(const geometry::PointCloud& expected,
                           const geometry::PointCloud& actual) {
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            const double v = expected.points[i][k];
            // float32 keeps 24 bits: relative error below 6e-8.
            ASSERT_NEAR(actual.points[i][k], v, 6e-8 * std::max(1.0, std::abs(v))) << i;
        }
    }
}

TEST(PlyWriter, RoundTripWithReflectanceThroughTheReader) {
    const test::TempDir dir;
    for (unsigned seed : {1u, 2u, 3u}) {
        const geometry::PointCloud cloud = RandomCloud(5000, true, seed);
        const auto file = dir.path() / "cloud.ply";
        PlyWriteOptions options;
        options.comments = {"frame world (x east, y north, z up), metres",
                            "seed " + std::to_string(seed)};
        ASSERT_TRUE(WritePly(file, cloud, options).ok());
        const CloudReadResult read = ReadPly(file);
        ASSERT_TRUE(read.ok()) << read.error;
        ExpectSameWithinFloat(cloud, read.cloud);
        ASSERT_TRUE(read.cloud.HasReflectance());
        EXPECT_EQ(read.stats.reflectance_scale, 1.0);
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            ASSERT_EQ(read.cloud.reflectance[i], cloud.reflectance[i]) << i;  // float -> float
        }
    }
}

TEST(PlyWriter, HeaderIsBinaryLittleEndianWithNamedProperties) {
    const test::TempDir dir;
    const auto file = dir.path() / "two.ply";
    geometry::PointCloud cloud;
    cloud.points = {{1.0, 2.0, 3.0}, {-1.5, 0.25, 0.0}};
    cloud.reflectance = {0.5F, 1.0F};
    ASSERT_TRUE(WritePly(file, cloud, {{"hello"}, true}).ok());
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string header =
        "ply\nformat binary_little_endian 1.0\ncomment hello\nelement vertex 2\nproperty float "
        "x\nproperty float y\nproperty float z\nproperty float reflectance\nend_header\n";
    ASSERT_EQ(bytes.substr(0, header.size()), header);
    EXPECT_EQ(bytes.size(), header.size() + 2 * 16);
    float x = 0.0F;
    std::memcpy(&x, bytes.data() + header.size() + 16, 4);  // second point's x (host is LE)
    EXPECT_EQ(x, -1.5F);
}

TEST(PlyWriter, WithoutReflectance) {
    const test::TempDir dir;
    const geometry::PointCloud cloud = RandomCloud(100, false, 7);
    const auto file = dir.path() / "xyz.ply";
    ASSERT_TRUE(WritePly(file, cloud).ok());
    const CloudReadResult read = ReadPly(file);
    ASSERT_TRUE(read.ok()) << read.error;
    EXPECT_FALSE(read.cloud.HasReflectance());
    ExpectSameWithinFloat(cloud, read.cloud);
    // A cloud with reflectance written without it.
    const geometry::PointCloud with = RandomCloud(10, true, 8);
    ASSERT_TRUE(WritePly(file, with, {{}, false}).ok());
    EXPECT_FALSE(ReadPly(file).cloud.HasReflectance());
}

TEST(PlyWriter, BadInputIsAnErrorNamingTheFile) {
    const test::TempDir dir;
    geometry::PointCloud cloud = RandomCloud(3, true, 9);
    cloud.reflectance.pop_back();
    EXPECT_THAT(WritePly(dir.path() / "a.ply", cloud).error,
                HasSubstr("2 reflectances for 3 points"));
    EXPECT_THAT(
        WritePly(dir.path() / "b.ply", RandomCloud(3, false, 9), {{"two\nlines"}, true}).error,
        HasSubstr("line break"));
    EXPECT_THAT(WritePly(dir.path() / "no/such/dir/c.ply", RandomCloud(3, false, 9)).error,
                HasSubstr("no/such/dir/c.ply: cannot open for writing"));
}

}  // namespace
}  // namespace ariadne::io
