// Reading a run folder: a good one reads and evaluates; every broken file gets a message that
// names it (and the line or JSON field).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <fstream>

#include "EvaluationFixtures.hpp"
#include "evaluation/Evaluation.hpp"
#include "evaluation/ReportUpdate.hpp"
#include "evaluation/RunFiles.hpp"
#include "mapping/GeoJson.hpp"

namespace ariadne::evaluation::test {
namespace {

using ::testing::HasSubstr;

// A run folder with a consistent report.json, map.geojson, cloud.ply and trajectory.csv.
class RunFolder : public ::testing::Test {
  protected:
    void SetUp() override {
        static std::atomic<int> counter{0};
        dir_ = std::filesystem::temp_directory_path() /
               ("ariadne_eval_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        std::filesystem::remove_all(dir_);
        std::filesystem::create_directories(dir_);
        Write("report.json", kReport);
        mapping::MapSnapshot map;
        map.slices.push_back({mapping::SliceSpec{}, {Polygon(Rect(1, 1, 6, 5))}});
        ASSERT_EQ(mapping::WriteGeoJsonFile(dir_ / "map.geojson", map), "");
        // 1 m^2 of the west wall's inner face (x = 0.1), a point every 5 cm.
        std::string ply =
            "ply\nformat ascii 1.0\nelement vertex 441\nproperty float x\nproperty float y\n"
            "property float z\nproperty float reflectance\nend_header\n";
        for (int i = 0; i <= 20; ++i) {
            for (int k = 0; k <= 20; ++k) {
                ply += "0.1 " + std::to_string(2.0 + 0.05 * i) + " " +
                       std::to_string(1.0 + 0.05 * k) + " 0.5\n";
            }
        }
        Write("cloud.ply", ply);
        Write("trajectory.csv", std::string(kHeader) +
                                    "0,2,2,0,2,2,0,2.03,1.96,0\n"
                                    "1,2.5,2,0,2.5,2,0,2.53,1.96,0\n");
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    void Write(const std::string& name, const std::string& text) const {
        std::ofstream(dir_ / name, std::ios::binary) << text;
    }
    static std::string Joined(const std::vector<std::string>& errors) {
        std::string all;
        for (const auto& e : errors) all += e + "\n";
        return all;
    }

    static constexpr const char* kHeader =
        "stamp_s,true_x_m,true_y_m,true_yaw_rad,odom_x_m,odom_y_m,odom_yaw_rad,corrected_x_m,"
        "corrected_y_m,corrected_yaw_rad\n";
    static constexpr const char* kReport = R"({"format": "ariadne-report/1", "summary": {},
      "scans": [
        {"index": 0, "registered_pose": {"x_m": 2.03, "y_m": 1.96, "yaw_rad": 0},
         "true_pose": {"x_m": 2, "y_m": 2, "yaw_rad": 0}},
        {"index": 1, "registered_pose": {"x_m": 2.53, "y_m": 1.96, "yaw_rad": 0},
         "true_pose": {"x_m": 2.5, "y_m": 2, "yaw_rad": 0}}]})";
    std::filesystem::path dir_;
};

TEST_F(RunFolder, GoodFolderReadsAndEvaluates) {
    const RunFilesResult r = ReadRunFiles(dir_);
    ASSERT_TRUE(r.ok()) << Joined(r.errors);
    EXPECT_EQ(r.files.scans.size(), 2u);
    EXPECT_EQ(r.files.cloud.size(), 441u);
    EXPECT_EQ(r.files.trajectory.size(), 2u);
    EvaluationConfig config;
    config.surface.sample_spacing_m = 0.2;
    config.surface.viewpoint_spacing_m = 1.0;
    const EvaluationResult e = Evaluate(LoadOrDie(TwoRoomWorld()), r.files, config);
    ASSERT_TRUE(e.ok()) << Joined(e.errors);
    EXPECT_NEAR(e.coverage_area, 20.0 / kRoomFreeM2, 1e-9);
    EXPECT_NEAR(e.ate.translation_m, 0.05, 1e-9);
    EXPECT_NEAR(e.trajectory_ate.translation_m, 0.05, 1e-9);
    EXPECT_TRUE(e.collisions.collisions.empty());
    EXPECT_GT(e.surface.covered_samples, 0u);
    const nlohmann::json j = ToJson(e, config);
    EXPECT_EQ(j.at("format"), kEvaluationFormat);
    EXPECT_DOUBLE_EQ(j.at("coverage_area").get<double>(), e.coverage_area);
    EXPECT_DOUBLE_EQ(j.at("coverage_surface").get<double>(), e.surface.coverage);
}

TEST_F(RunFolder, MissingFolderAndFilesAreNamed) {
    EXPECT_THAT(Joined(ReadRunFiles(dir_ / "nope").errors), HasSubstr("nope: not a folder"));
    std::filesystem::remove(dir_ / "cloud.ply");
    std::filesystem::remove(dir_ / "trajectory.csv");
    const RunFilesResult r = ReadRunFiles(dir_);
    ASSERT_EQ(r.errors.size(), 2u) << Joined(r.errors);
    EXPECT_THAT(r.errors[0], HasSubstr("cloud.ply"));
    EXPECT_THAT(r.errors[1], HasSubstr("trajectory.csv: cannot open"));
}

TEST_F(RunFolder, MalformedJsonNamesTheFileAndLine) {
    Write("report.json", "{\n  \"summary\": {},\n  \"scans\": [1, 2,,]\n}\n");
    const RunFilesResult r = ReadRunFiles(dir_);
    ASSERT_EQ(r.errors.size(), 1u) << Joined(r.errors);
    EXPECT_THAT(r.errors[0], HasSubstr("report.json: not valid JSON"));
    EXPECT_THAT(r.errors[0], HasSubstr("line 3"));
}

TEST_F(RunFolder, MissingReportFieldIsNamedByPointer) {
    Write("report.json", R"({"summary": {}, "scans": [
        {"index": 0, "registered_pose": {"x_m": 1, "y_m": 1, "yaw_rad": 0}, "true_pose": null},
        {"index": 1, "registered_pose": {"x_m": 1, "yaw_rad": 0}, "true_pose": null}]})");
    const RunFilesResult r = ReadRunFiles(dir_);
    ASSERT_EQ(r.errors.size(), 1u) << Joined(r.errors);
    EXPECT_THAT(r.errors[0], HasSubstr("report.json: /scans/1/registered_pose/y_m: missing"));
    Write("report.json", R"({"scans": []})");
    EXPECT_THAT(Joined(ReadRunFiles(dir_).errors), HasSubstr("report.json: /summary: missing"));
}

TEST_F(RunFolder, BadCsvLineIsNamedWithItsNumber) {
    Write("trajectory.csv",
          std::string(kHeader) + "0,2,2,0,2,2,0,2,2,0\n" + "0.1,2,abc,0,2,2,0,2,2,0\n");
    RunFilesResult r = ReadRunFiles(dir_);
    ASSERT_EQ(r.errors.size(), 1u) << Joined(r.errors);
    EXPECT_THAT(r.errors[0], HasSubstr("trajectory.csv:3: column true_y_m: 'abc'"));
    Write("trajectory.csv", std::string(kHeader) + "0,2,2,0,2,2,0,2,2\n");
    EXPECT_THAT(Joined(ReadRunFiles(dir_).errors),
                HasSubstr("trajectory.csv:2: expected 10 comma-separated numbers, found 9"));
    Write("trajectory.csv", "stamp_s,x\n");
    EXPECT_THAT(Joined(ReadRunFiles(dir_).errors),
                HasSubstr("trajectory.csv:1: header: column 2 must be 'true_x_m'"));
    Write("trajectory.csv", std::string(kHeader) + "1,2,2,0,2,2,0,2,2,0\n0.5,2,2,0,2,2,0,2,2,0\n");
    EXPECT_THAT(Joined(ReadRunFiles(dir_).errors),
                HasSubstr("trajectory.csv:3: stamp_s decreases"));
}

TEST_F(RunFolder, BrokenMapAndCloudAreNamed) {
    Write("map.geojson", "{\"type\": \"FeatureCollection\"}");
    Write("cloud.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nend_header\n");
    const RunFilesResult r = ReadRunFiles(dir_);
    ASSERT_EQ(r.errors.size(), 2u) << Joined(r.errors);
    EXPECT_THAT(r.errors[0], HasSubstr("map.geojson: "));
    EXPECT_THAT(r.errors[1], HasSubstr("cloud.ply"));
}

TEST_F(RunFolder, FinalizeRunFillsTheSummaryOfReportJson) {
    Write("report.json", std::string(R"({"format": "ariadne-report/1", "scans": [],
        "summary": {"coverage_area": null, "coverage_surface": null, "coverage_note": "later",
                    "scans": 0}})"));
    EvaluationConfig config;
    config.surface.sample_spacing_m = 0.2;
    config.surface.viewpoint_spacing_m = 1.0;
    const FinalizeResult f = FinalizeRun(LoadOrDie(TwoRoomWorld()), dir_, config);
    ASSERT_EQ(f.error, "");
    ASSERT_TRUE(f.evaluation.ok()) << Joined(f.evaluation.errors);
    std::ifstream in(dir_ / "report.json");
    const nlohmann::json report = nlohmann::json::parse(in);
    const nlohmann::json& s = report.at("summary");
    EXPECT_DOUBLE_EQ(s.at("coverage_area").get<double>(), f.evaluation.coverage_area);
    EXPECT_DOUBLE_EQ(s.at("coverage_surface").get<double>(), f.evaluation.surface.coverage);
    EXPECT_DOUBLE_EQ(s.at("false_free_area_m2").get<double>(), 0.0);
    EXPECT_FALSE(s.contains("coverage_note"));
    EXPECT_EQ(s.at("scans"), 0);  // the rest of the summary is kept
}

TEST_F(RunFolder, FailedEvaluationLeavesNullsAndSaysWhy) {
    EvaluationResult failed;
    failed.errors.push_back("surface: no viewpoint fits into the reachable free space");
    nlohmann::json report = {{"summary", {{"coverage_area", 0.5}}}};
    MergeIntoSummary(report, failed);
    EXPECT_TRUE(report["summary"]["coverage_area"].is_null());
    EXPECT_THAT(report["summary"]["coverage_note"].get<std::string>(),
                HasSubstr("evaluation failed: surface: no viewpoint"));
}

}  // namespace
}  // namespace ariadne::evaluation::test
