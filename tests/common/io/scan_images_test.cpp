// ScanImages: range and reflectance images, one row per slice (paper's figure 5 layout).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "TempDir.hpp"
#include "io/ScanImages.hpp"

namespace ariadne::io {
namespace {

geometry::Scan3D SmallScan() {
    geometry::ScannerGeometry g;
    g.points_per_slice = 4;
    g.slices = 3;
    geometry::Scan3D scan = geometry::MakeEmptyScan(g);
    for (std::size_t i = 0; i < scan.CellCount(); ++i) {
        scan.valid[i] = 1;
        scan.range_m[i] = static_cast<float>(i);  // 0 .. 11 m
        scan.reflectance[i] = static_cast<float>(i) / 11.0F;
    }
    scan.valid[scan.Index(1, 2)] = 0;
    return scan;
}

TEST(ScanImages, TopRowIsTheHighestSliceAndLeftColumnTheLeftmostRay) {
    const geometry::Scan3D scan = SmallScan();
    EXPECT_EQ(CellPixel(scan.geometry, 0, 0), std::make_pair(2, 3));  // first slice, rightmost ray
    EXPECT_EQ(CellPixel(scan.geometry, 2, 3), std::make_pair(0, 0));
    const GreyImage image = MakeReflectanceImage(scan);
    ASSERT_EQ(image.width, 4);
    ASSERT_EQ(image.height, 3);
    EXPECT_EQ(image.At(2, 3), 1);    // cell 0: reflectance 0
    EXPECT_EQ(image.At(0, 0), 255);  // cell 11: reflectance 1
    const auto [row, column] = CellPixel(scan.geometry, 1, 2);
    EXPECT_EQ(image.At(row, column), 0);  // invalid: black
}

TEST(ScanImages, RangeScaleFromNearToFarAndAutomaticFar) {
    const geometry::Scan3D scan = SmallScan();
    GreyImage image = MakeRangeImage(scan, {1.0, 6.0});
    EXPECT_EQ(image.At(2, 3), 1);    // 0 m, below near: clamped
    EXPECT_EQ(image.At(2, 1), 52);   // cell 2: 2 m, 1/5 of the way: 1 + round(254 / 5)
    EXPECT_EQ(image.At(1, 0), 255);  // cell 7: 7 m, beyond far: clamped
    // Automatic far: the 99th percentile of the 11 valid ranges = the 10th smallest (10 m).
    image = MakeRangeImage(scan);
    EXPECT_EQ(image.At(0, 1), 1 + 254);  // cell 10
    EXPECT_EQ(image.At(2, 3), 1);
    EXPECT_TRUE(Validate(RangeImageConfig{}).empty());
    EXPECT_FALSE(Validate(RangeImageConfig{5.0, 2.0}).empty());
}

TEST(ScanImages, PngReadsBackPixelForPixel) {
    const test::TempDir dir;
    const GreyImage image = MakeRangeImage(SmallScan(), {0.0, 11.0});
    const auto file = dir.path() / "range.png";
    ASSERT_TRUE(WritePng(file, image).ok());
    const cv::Mat read = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(read.type(), CV_8UC1);
    ASSERT_EQ(read.rows, 3);
    ASSERT_EQ(read.cols, 4);
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) EXPECT_EQ(read.at<std::uint8_t>(r, c), image.At(r, c));
    }
    EXPECT_THAT(WritePng(dir.path() / "no/dir/x.png", image).error,
                ::testing::HasSubstr("cannot open"));
    EXPECT_FALSE(WritePng(file, GreyImage{}).ok());
}

}  // namespace
}  // namespace ariadne::io
