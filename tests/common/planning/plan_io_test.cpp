#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "PlanningFixtures.hpp"
#include "planning/BoxesJson.hpp"
#include "planning/NextBestView.hpp"
#include "planning/PlanImage.hpp"
#include "planning/PlanJson.hpp"

namespace ariadne::planning {
namespace {

PlanningInput Room() {
    return test::OneSlice({test::RoomWithUnseenGap()}, {5.0, 2.0, 0.3},
                          {test::Box(2.0, 8.0, 1.0, 1.0)});
}

std::filesystem::path TempDir() {
    const auto dir =
        std::filesystem::temp_directory_path() /
        ("ariadne_planning_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir);
    return dir;
}

TEST(PlanJson, CarriesTheViewTheCandidatesAndWhyOthersWereRejected) {
    const PlanningInput input = Room();
    const auto plan =
        PlanNextBestView(input, PlanningConfig{}, test::StraightSegmentCheck::For(input));
    ASSERT_TRUE(plan.has_view) << plan.reason;
    const nlohmann::json j = PlanToJson(plan);
    EXPECT_EQ(j["format"], "ariadne-plan/1");
    EXPECT_EQ(j["status"], "ok");
    EXPECT_DOUBLE_EQ(j["view"]["x_m"].get<double>(), plan.T_map_view.x_m);
    EXPECT_NEAR(j["view"]["yaw_deg"].get<double>(), geometry::RadToDeg(plan.T_map_view.yaw_rad),
                1e-12);
    EXPECT_GT(j["planning_time_ms"].get<double>(), 0.0);
    const auto& candidates = j["slices"][0]["candidates"];
    ASSERT_EQ(candidates.size(), plan.slices[0].candidates.size());
    int chosen = 0;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const auto& c = candidates[i];
        EXPECT_EQ(c["gain_rays"].get<int>(), plan.slices[0].candidates[i].gain_rays);
        EXPECT_FALSE(c["reason"].get<std::string>().empty())
            << "candidate " << i << " has no reason";
        chosen += c["status"] == "chosen";
        if (c["status"] == "footprint_hits_box") {
            EXPECT_TRUE(c["score"].is_null());  // NaN -> null
        }
    }
    EXPECT_EQ(chosen, 1);
    EXPECT_FALSE(PlanToJson(plan, false)["slices"][0].contains("candidates"));
}

TEST(PlanJson, NoViewIsNullWithAReason) {
    PlanningInput input = Room();
    input.T_map_robot.x_m = 50.0;
    const auto j = PlanToJson(PlanNextBestView(input, PlanningConfig{}));
    EXPECT_EQ(j["status"], "pose_outside_map");
    EXPECT_TRUE(j["view"].is_null());
    EXPECT_NE(j["reason"].get<std::string>().find("outside"), std::string::npos);
}

TEST(PlanJson, WritesAFileAndSaysWhenItCannot) {
    const auto dir = TempDir();
    const auto plan = PlanNextBestView(Room(), PlanningConfig{});
    EXPECT_EQ(WritePlanJson(dir / "plan.json", plan), "");
    std::ifstream in(dir / "plan.json");
    EXPECT_EQ(nlohmann::json::parse(in)["seed"], 1);
    EXPECT_NE(WritePlanJson(dir / "missing" / "plan.json", plan).find("cannot open"),
              std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST(BoxesJson, ReadsTheWorldFormatConventions) {
    const auto result = ParseBoxesJson(R"({"format": "ariadne-boxes/1", "boxes": [
        {"name": "desk", "center": [12.0, 8.0, 0.38], "size": [1.6, 0.8, 0.76], "yaw": 90},
        {"center": [1, 2, 3], "size": [1, 1, 1]}]})",
                                       "boxes.json");
    ASSERT_TRUE(result.Ok()) << result.errors.front();
    ASSERT_EQ(result.boxes.size(), 2u);
    EXPECT_EQ(result.names[0], "desk");
    EXPECT_EQ(result.names[1], "");
    EXPECT_DOUBLE_EQ(result.boxes[0].half_extent.x(), 0.8);
    EXPECT_DOUBLE_EQ(result.boxes[0].z_min_m, 0.0);
    EXPECT_DOUBLE_EQ(result.boxes[0].z_max_m, 0.76);
    EXPECT_NEAR(result.boxes[0].yaw_rad, std::numbers::pi / 2, 1e-15);
    EXPECT_DOUBLE_EQ(result.boxes[1].yaw_rad, 0.0);
}

TEST(BoxesJson, BadFilesSayWhatIsWrongAndWhere) {
    const auto expect = [](const std::string& text, const std::string& words) {
        const auto result = ParseBoxesJson(text, "b.json");
        ASSERT_FALSE(result.Ok()) << text;
        EXPECT_TRUE(result.boxes.empty());
        EXPECT_NE(result.errors.front().find(words), std::string::npos) << result.errors.front();
    };
    expect("{\"format\": \"ariadne-boxes/1\", \"boxes\": [\n",
           "b.json: [json.exception.parse_error");
    expect("[]", "b.json:1: expected an object");
    expect(R"({"format": "other", "boxes": []})", "format: expected");
    expect(R"({"format": "ariadne-boxes/1"})", "boxes: expected an array");
    expect(R"({"format": "ariadne-boxes/1", "boxes": [], "extra": 1})",
           "unknown top-level key 'extra'");
    expect(
        "{\"format\": \"ariadne-boxes/1\", \"boxes\": [\n"
        "  {\"name\": \"a {\\\"quoted\\\" [brace]\", \"center\": [0, 0, 0], \"size\": [1, 1, 1]},\n"
        "  {\"center\": [0, 0, 0], \"size\": [1, -1, 1]}]}",
        "b.json:3: boxes[1].size: expected 3 numbers > 0");
    expect(R"({"format": "ariadne-boxes/1", "boxes": [{"center": [0, 0], "size": [1, 1, 1]}]})",
           "boxes[0].center: expected 3 finite numbers");
    expect(
        R"({"format": "ariadne-boxes/1", "boxes": [{"center": [0, 0, 0], "size": [1, 1, 1], "colour": 1}]})",
        "boxes[0]: unknown key 'colour'");
    expect(
        R"({"format": "ariadne-boxes/1", "boxes": [{"center": [0, 0, 0], "size": [1, 1, 1], "yaw": "x"}]})",
        "boxes[0].yaw");
    const auto missing = ReadBoxesJson("/nonexistent/boxes.json");
    ASSERT_FALSE(missing.Ok());
    EXPECT_NE(missing.errors.front().find("/nonexistent/boxes.json: cannot open"),
              std::string::npos);
}

TEST(PlanImage, DrawsTheChosenViewAndWritesAPng) {
    const PlanningInput input = Room();
    const auto plan =
        PlanNextBestView(input, PlanningConfig{}, test::StraightSegmentCheck::For(input));
    ASSERT_TRUE(plan.has_view);
    PlanImageConfig config;
    const cv::Mat image = RenderPlan(input, plan, 0, config);
    ASSERT_EQ(image.type(), CV_8UC3);
    EXPECT_EQ(image.cols, 10 * 40 + 2 * config.margin_px);
    // The pixel at the chosen view is drawn in the view's green, the unseen gap in red.
    const auto px = [&](const Eigen::Vector2d& p) {
        return image.at<cv::Vec3b>(
            image.rows - config.margin_px - static_cast<int>(std::lround(p.y() * 40)),
            config.margin_px + static_cast<int>(std::lround(p.x() * 40)));
    };
    const cv::Vec3b at_view = px(plan.T_map_view.Translation());
    EXPECT_GT(at_view[1], at_view[0]);
    EXPECT_GT(at_view[1], at_view[2]);
    const cv::Vec3b at_gap = px({4.1, 10.0});
    EXPECT_GT(at_gap[2], 150);
    EXPECT_LT(at_gap[1], 100);
    const auto dir = TempDir();
    EXPECT_EQ(WritePng(dir / "plan.png", image), "");
    EXPECT_EQ(cv::imread((dir / "plan.png").string()).size(), image.size());
    EXPECT_NE(WritePng(dir / "missing" / "plan.png", image), "");
    std::filesystem::remove_all(dir);
    EXPECT_FALSE(RenderPlan(input, plan, 3).empty());  // no such slice: a picture saying so
}

}  // namespace
}  // namespace ariadne::planning
