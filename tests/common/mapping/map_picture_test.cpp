#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "mapping/MapPicture.hpp"

namespace ariadne::mapping {
namespace {

using geometry::EdgeLabel;

SliceMap RoomWithPillar() {
    SliceMap map;
    geometry::LabeledPolygon room;
    room.outer.vertices = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
    room.outer.labels = {EdgeLabel::kSeen, EdgeLabel::kUnseen, EdgeLabel::kSeen, EdgeLabel::kSeen};
    room.holes.push_back(
        {{{1, 1}, {1, 2}, {2, 2}, {2, 1}}, std::vector<EdgeLabel>(4, EdgeLabel::kSeen)});
    map.polygons.push_back(room);
    return map;
}

TEST(MapPicture, SvgHasTheAreaTheEdgesAndTheViewpoint) {
    const std::string svg = RenderSvg(RoomWithPillar(), {{{3, 1.5}, 3.14, 3.14}});
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("fill-rule=\"evenodd\""), std::string::npos);
    std::size_t dashed = 0, pos = 0;
    while ((pos = svg.find("stroke-dasharray", pos)) != std::string::npos) ++dashed, ++pos;
    EXPECT_EQ(dashed, 1u);  // the one unseen edge
    EXPECT_NE(svg.find("<circle"), std::string::npos);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(MapPicture, ImageFillsFreeSpaceAndLeavesThePillarAndOutsideWhite) {
    PictureOptions options;
    options.pixels_per_m = 40.0;
    options.margin_m = 0.5;
    const cv::Mat image = RenderImage(RoomWithPillar(), {}, options);
    ASSERT_EQ(image.cols, 200);  // (4 + 2 * 0.5) m * 40 px/m
    ASSERT_EQ(image.rows, 160);
    const auto at = [&](double x, double y) {  // map metres to the pixel's grey value
        const int col = static_cast<int>((x + 0.5) * 40),
                  row = static_cast<int>((3.0 - y + 0.5) * 40);
        return image.at<cv::Vec3b>(row, col)[1];
    };
    EXPECT_EQ(at(3.0, 2.5), 221);   // free space
    EXPECT_EQ(at(1.5, 1.5), 255);   // pillar
    EXPECT_EQ(at(-0.3, 1.5), 255);  // outside
    EXPECT_LT(at(2.0, 0.0), 60);    // a seen wall is drawn dark
}

TEST(MapPicture, PngAndSvgFilesAreWritten) {
    const auto dir = std::filesystem::temp_directory_path();
    const auto png = dir / "ariadne_mapping_picture_test.png";
    const auto svg = dir / "ariadne_mapping_picture_test.svg";
    ASSERT_EQ(WritePng(png, RenderImage(RoomWithPillar(), {})), "");
    ASSERT_EQ(WriteTextFile(svg, RenderSvg(RoomWithPillar(), {})), "");
    const cv::Mat back = cv::imread(png.string());
    EXPECT_FALSE(back.empty());
    EXPECT_GT(std::filesystem::file_size(svg), 200u);
    std::filesystem::remove(png);
    std::filesystem::remove(svg);
    EXPECT_NE(WritePng(dir / "no-such-dir" / "x.png", RenderImage(RoomWithPillar(), {})), "");
}

}  // namespace
}  // namespace ariadne::mapping
