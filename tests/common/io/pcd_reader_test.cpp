#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "TempFile.hpp"
#include "io/PcdReader.hpp"
#include "io/detail/Lzf.hpp"

namespace ariadne::io {
namespace {

using test::AppendBytes;
using test::TempFile;
using ::testing::HasSubstr;

std::string Header(const std::string& data, int points,
                   const std::string& fields = "x y z intensity",
                   const std::string& size = "4 4 4 4", const std::string& type = "F F F F",
                   const std::string& count = "1 1 1 1") {
    return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " +
           size + "\nTYPE " + type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(points) +
           "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(points) + "\nDATA " +
           data + "\n";
}

TEST(PcdReader, Ascii) {
    const TempFile f("a.pcd", Header("ascii", 2) + "1 2 3 10\n-1 -2 -3 20\n");
    const CloudReadResult r = ReadPcd(f.path());
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_EQ(r.cloud.size(), 2u);
    EXPECT_TRUE(r.cloud.points[1].isApprox(Eigen::Vector3d(-1, -2, -3)));
    ASSERT_TRUE(r.cloud.HasReflectance());
    EXPECT_FLOAT_EQ(r.cloud.reflectance[0], 0.5f);  // float intensity above 1: scaled by 1/max
}

TEST(PcdReader, BinaryWithOriginPointsAndNaN) {
    std::string s = Header("binary", 4);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (float v :
         {1.f, 2.f, 3.f, 0.25f, 0.f, 0.f, 0.f, 0.f, nan, nan, nan, 0.f, 4.f, 5.f, 6.f, 0.5f})
        AppendBytes(s, v);
    const TempFile f("b.pcd", s);
    const CloudReadResult kept = ReadPcd(f.path());
    ASSERT_TRUE(kept.ok()) << kept.error;
    EXPECT_EQ(kept.cloud.size(), 3u);  // NaN always dropped, origin kept by default
    EXPECT_EQ(kept.stats.dropped_non_finite, 1u);
    ReaderConfig config;
    config.drop_origin_points = true;
    const CloudReadResult r = ReadPcd(f.path(), config);
    ASSERT_EQ(r.cloud.size(), 2u);
    EXPECT_EQ(r.stats.dropped_origin, 1u);
    EXPECT_TRUE(r.cloud.points[1].isApprox(Eigen::Vector3d(4, 5, 6)));
    EXPECT_FLOAT_EQ(r.cloud.reflectance[1], 0.5f);
}

TEST(PcdReader, BinaryMixedTypesAndPadding) {
    std::string s = Header("binary", 1, "x y z rgb _", "8 8 8 4 1", "F F F U U", "1 1 1 1 3");
    for (double v : {0.5, 1.5, 2.5}) AppendBytes(s, v);
    AppendBytes(s, std::uint32_t{0xffffff});
    s += std::string(3, '\0');
    const TempFile f("m.pcd", s);
    const CloudReadResult r = ReadPcd(f.path());
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_EQ(r.cloud.size(), 1u);
    EXPECT_TRUE(r.cloud.points[0].isApprox(Eigen::Vector3d(0.5, 1.5, 2.5)));
    EXPECT_FALSE(r.cloud.HasReflectance());
}

TEST(PcdReader, LzfDecodesLiteralsAndOverlappingBackReferences) {
    // literal "abc", then a back reference of 6 bytes starting 3 bytes back: "abcabcabc".
    const std::string stream = std::string(
                                   "\x02"
                                   "abc",
                                   4) +
                               std::string("\x80\x02", 2);
    std::vector<unsigned char> out;
    ASSERT_TRUE(detail::LzfDecompress(stream, 9, out));
    EXPECT_EQ(std::string(out.begin(), out.end()), "abcabcabc");
    EXPECT_FALSE(detail::LzfDecompress(stream, 10, out));  // wrong size
    EXPECT_FALSE(
        detail::LzfDecompress(std::string("\x80\x05", 2), 4, out));  // reference before start
}

TEST(PcdReader, BinaryCompressed) {
    // Structure of arrays: all x, then all y, all z, all intensity; stored as LZF literal runs.
    std::string soa;
    for (float v : {1.f, 4.f, 2.f, 5.f, 3.f, 6.f, 0.1f, 0.2f}) AppendBytes(soa, v);
    std::string lzf =
        std::string(1, static_cast<char>(soa.size() - 1)) + soa;  // one literal run (32 bytes)
    std::string s = Header("binary_compressed", 2);
    AppendBytes(s, static_cast<std::uint32_t>(lzf.size()));
    AppendBytes(s, static_cast<std::uint32_t>(soa.size()));
    s += lzf;
    const TempFile f("c.pcd", s);
    const CloudReadResult r = ReadPcd(f.path());
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_EQ(r.cloud.size(), 2u);
    EXPECT_TRUE(r.cloud.points[0].isApprox(Eigen::Vector3d(1, 2, 3)));
    EXPECT_TRUE(r.cloud.points[1].isApprox(Eigen::Vector3d(4, 5, 6)));
    EXPECT_NEAR(r.cloud.reflectance[1], 0.2f, 1e-6);
}

TEST(PcdReader, ErrorsNameFileAndLine) {
    const TempFile short_line("a.pcd", Header("ascii", 2) + "1 2 3 4\n1 2 3\n");
    EXPECT_THAT(ReadPcd(short_line.path()).error,
                HasSubstr("a.pcd:13: expected 4 numbers, found 3"));
    const TempFile bad("b.pcd", Header("ascii", 1) + "1 2 x 4\n");
    EXPECT_THAT(ReadPcd(bad.path()).error, HasSubstr("b.pcd:12: 'x' is not a number (field z)"));
    const TempFile few("c.pcd", Header("ascii", 3) + "1 2 3 4\n");
    EXPECT_THAT(ReadPcd(few.path()).error, HasSubstr("file ends after 1 of 3 points"));
    const TempFile truncated("d.pcd", Header("binary", 2) + std::string(20, '\0'));
    EXPECT_THAT(ReadPcd(truncated.path()).error, HasSubstr("binary data truncated"));
    const TempFile no_z("e.pcd", Header("ascii", 1, "x y", "4 4", "F F", "1 1") + "1 2\n");
    EXPECT_THAT(ReadPcd(no_z.path()).error, HasSubstr("no scalar field 'z'"));
    const TempFile mismatch("f.pcd",
                            Header("ascii", 1, "x y z", "4 4", "F F F", "1 1 1") + "1 2 3\n");
    EXPECT_THAT(ReadPcd(mismatch.path()).error,
                HasSubstr("f.pcd:4: SIZE has 2 entries for 3 FIELDS"));
}

}  // namespace
}  // namespace ariadne::io
