#include "scan_processing/Export.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>

#include "common/scan_processing/SyntheticScene.hpp"
#include "scan_processing/ExportImage.hpp"
#include "scan_processing/ScanProcessor.hpp"

namespace ariadne::scan_processing {
namespace {

class ExportOfOffice : public ::testing::Test {
  protected:
    void SetUp() override {
        scan_ =
            test::MakeOfficeScene().Scan(geometry::ScannerGeometry{}, {0.0, 0.0, 0.0}, 0.01, 42u);
        result_ = ProcessScan(scan_, ScanProcessingConfig{});
        ASSERT_TRUE(result_.ok);
        ASSERT_FALSE(result_.objects.empty());
    }
    geometry::Scan3D scan_;
    ScanProcessingResult result_;
};

TEST_F(ExportOfOffice, JsonHoldsEverySurfaceAndBox) {
    const nlohmann::json j = ToJson(result_);
    EXPECT_EQ(j["format"], "ariadne.segment/1");
    EXPECT_EQ(j["frame"], "level");
    ASSERT_EQ(j["objects"].size(), result_.objects.size());
    ASSERT_EQ(j["surfaces"].size(), result_.surfaces.size());
    EXPECT_EQ(j["lines"].size(), result_.lines.size());
    EXPECT_EQ(j["T_level_robot_row_major"].size(), 16u);
    const auto& box = j["objects"][0]["box"];
    EXPECT_DOUBLE_EQ(box["center_xy_m"][0].get<double>(), result_.objects[0].box.center_xy.x());
    EXPECT_DOUBLE_EQ(box["z_max_m"].get<double>(), result_.objects[0].box.z_max_m);
    EXPECT_TRUE(j["floor"]["found"].get<bool>());
    int walls = 0;
    for (const auto& s : j["surfaces"]) walls += s["class"] == "wall" ? 1 : 0;
    EXPECT_GT(walls, 0);
    ExportConfig no_lines;
    no_lines.include_lines = false;
    EXPECT_FALSE(ToJson(result_, no_lines).contains("lines"));
}

TEST_F(ExportOfOffice, FigureShowsBoxesAndLines) {
    ExportConfig config;
    config.image_width_px = 800;
    const cv::Mat image = RenderFigure(result_, config);
    ASSERT_EQ(image.cols, 800);
    ASSERT_EQ(image.rows, 400);
    int red = 0, grey = 0;
    for (int y = 0; y < image.rows; ++y) {
        for (int x = 0; x < image.cols; ++x) {
            const cv::Vec3b c = image.at<cv::Vec3b>(y, x);
            red += (c[2] > 200 && c[1] < 80 && c[0] < 80) ? 1 : 0;
            grey += (c[0] == 170 && c[1] == 170 && c[2] == 170) ? 1 : 0;
        }
    }
    EXPECT_GT(red, 500) << "boxes drawn";
    EXPECT_GT(grey, 1000) << "floor lines drawn";
}

TEST_F(ExportOfOffice, RunSegmentWritesBothFilesAndSummarises) {
    const std::filesystem::path out =
        std::filesystem::path(::testing::TempDir()) / "scan_processing_export_test";
    std::filesystem::remove_all(out);
    const SegmentReport report = RunSegment(scan_, out / "nested");
    ASSERT_TRUE(report.ok);
    EXPECT_TRUE(std::filesystem::exists(out / "nested" / "segment.json"));
    EXPECT_TRUE(std::filesystem::exists(out / "nested" / "segment.png"));
    std::ifstream file(out / "nested" / "segment.json");
    const nlohmann::json j = nlohmann::json::parse(file);
    EXPECT_EQ(j["objects"].size(), report.result.objects.size());
    ASSERT_GE(report.summary.size(), 4u);
    EXPECT_NE(report.summary[3].find("objects: " + std::to_string(report.result.objects.size())),
              std::string::npos);
}

TEST_F(ExportOfOffice, UnwritableFolderIsAnErrorNamingThePath) {
    const std::filesystem::path blocker =
        std::filesystem::path(::testing::TempDir()) / "scan_processing_blocker";
    std::ofstream(blocker) << "a file where a folder should go";
    const ExportResult r = WriteOutputs(result_, blocker / "out");
    EXPECT_FALSE(r.ok);
    ASSERT_FALSE(r.errors.empty());
    EXPECT_NE(r.errors.front().find((blocker / "out").string()), std::string::npos);
    const ExportResult also = WriteOutputs(result_, blocker);
    EXPECT_FALSE(also.ok);
}

TEST(Export, RejectedInputStillGetsFilesAndAClearSummary) {
    const std::filesystem::path out =
        std::filesystem::path(::testing::TempDir()) / "scan_processing_export_bad";
    const SegmentReport report = RunSegment(geometry::Scan3D{}, out);
    EXPECT_FALSE(report.ok);
    EXPECT_TRUE(report.files.ok);
    bool named = false;
    for (const auto& line : report.summary)
        named = named || line.rfind("error: scan.range_m has 0 values", 0) == 0;
    EXPECT_TRUE(named);
}

TEST(Export, CloudInputGivesTheSameObjectsAsTheScan) {
    // A PLY of one scan (an unorganised robot-frame cloud) is put back on the scanner's grid.
    const geometry::Scan3D scan = test::MakeOfficeScene().Scan({}, {0.0, 0.0, 0.0}, 0.01, 42u);
    const ScanProcessingResult from_scan = ProcessScan(scan, {});
    const std::filesystem::path out =
        std::filesystem::path(::testing::TempDir()) / "scan_processing_export_cloud";
    const SegmentReport report = RunSegment(geometry::ToRobotCloud(scan), scan.geometry, out);
    ASSERT_TRUE(report.ok);
    EXPECT_EQ(report.result.objects.size(), from_scan.objects.size());
    // The sideways rays (azimuth +-90 deg) are one ray for every pitch: they collapse into a
    // few cells; everything else comes back.
    EXPECT_GT(report.result.stats.valid_returns, from_scan.stats.valid_returns - 2 * 256);
}

}  // namespace
}  // namespace ariadne::scan_processing
