#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TempFile.hpp"
#include "io/DelimitedTextReader.hpp"
#include "io/ReadPointCloud.hpp"

namespace ariadne::io {
namespace {

using test::TempFile;
using ::testing::HasSubstr;

TEST(CsvReader, HeaderPicksColumnsByName) {
    const TempFile f("a.csv", "nx,z,y,x,intensity\n0, 3 , 2 , 1 ,0.5\n0,6,5,4,1\n");
    const CloudReadResult r = ReadCsv(f.path());
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_EQ(r.cloud.size(), 2u);
    EXPECT_TRUE(r.cloud.points[0].isApprox(Eigen::Vector3d(1, 2, 3)));
    EXPECT_FLOAT_EQ(r.cloud.reflectance[0], 0.5f);
}

TEST(CsvReader, CloudCompareStyleHeaderAndSemicolons) {
    const TempFile f("b.csv", "//X;Y;Z\n1;2;3\n");
    const CloudReadResult r = ReadCsv(f.path());
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(r.cloud.points[0].isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST(CsvReader, HeaderlessWhitespaceAndOptionalReflectanceColumn) {
    const TempFile f("c.csv", "   2.6e+00   5.2e-02  -1.0e+00  7\n1 2 3 9\n");
    const CloudReadResult plain = ReadCsv(f.path());
    ASSERT_TRUE(plain.ok()) << plain.error;
    EXPECT_TRUE(plain.cloud.points[0].isApprox(Eigen::Vector3d(2.6, 0.052, -1.0)));
    EXPECT_FALSE(plain.cloud.HasReflectance());
    ReaderConfig config;
    config.headerless_reflectance_column = 3;
    const CloudReadResult with_r = ReadCsv(f.path(), config);
    ASSERT_TRUE(with_r.cloud.HasReflectance());
    EXPECT_FLOAT_EQ(with_r.cloud.reflectance[1], 1.0f);  // scaled by 1/max = 1/9
}

TEST(CsvReader, Errors) {
    const TempFile short_line("d.csv", "x,y,z\n1,2,3\n\n4,5\n");
    EXPECT_THAT(ReadCsv(short_line.path()).error,
                HasSubstr("d.csv:4: expected 3 numbers, found 2"));
    const TempFile bad("e.csv", "x,y,z\n1,2,abc\n");
    EXPECT_THAT(ReadCsv(bad.path()).error, HasSubstr("e.csv:2: 'abc' is not a number (column z)"));
    const TempFile no_y("f.csv", "x,q,z\n1,2,3\n");
    EXPECT_THAT(ReadCsv(no_y.path()).error, HasSubstr("f.csv:1: header has no column 'y'"));
    const TempFile empty("g.csv", "# only a comment\n");
    EXPECT_THAT(ReadCsv(empty.path()).error, HasSubstr("no points"));
}

TEST(XyzReader, CommentsAndExtraColumns) {
    const TempFile f("a.xyz", "# x y z\n1 2 3 0 0 1\n\t4\t5\t6\n");
    const CloudReadResult r = ReadXyz(f.path());
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_EQ(r.cloud.size(), 2u);
    EXPECT_TRUE(r.cloud.points[1].isApprox(Eigen::Vector3d(4, 5, 6)));
    const TempFile bad("b.xyz", "1 2 3\n1 2\n");
    EXPECT_THAT(ReadXyz(bad.path()).error, HasSubstr("b.xyz:2: expected 3 numbers, found 2"));
}

TEST(ReadPointCloud, DispatchesByExtension) {
    const TempFile f("A.XYZ", "1 2 3\n");
    EXPECT_EQ(ReadPointCloud(f.path()).cloud.size(), 1u);
    const TempFile unknown("a.las", "");
    EXPECT_THAT(ReadPointCloud(unknown.path()).error,
                HasSubstr("unknown point cloud extension '.las'"));
}

}  // namespace
}  // namespace ariadne::io
