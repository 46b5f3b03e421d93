// `ariadne plan` as a user meets it: a map file and a pose in, the plan as JSON out.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgcodecs.hpp>

#include "mapping/GeoJson.hpp"
#include "planning/BoxesJson.hpp"
#include "CliRun.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using geometry::EdgeLabel;

CliOutcome Plan(std::vector<std::string> args) {
    args.insert(args.begin(), "plan");
    return RunAriadne(std::move(args), std::chrono::seconds(60));
}

// A 8 x 5 m room seen from (2, 2.5) whose east wall (x = 8) is still unseen: the only
// information left lies east, so the view must face east-ish and lie inside the room.
std::filesystem::path WriteRoomMap(const std::filesystem::path& dir) {
    mapping::MapSnapshot map;
    mapping::SliceMap slice;
    geometry::LabeledPolygon room;
    room.outer.vertices = {{0, 0}, {8, 0}, {8, 5}, {0, 5}};
    room.outer.labels = {EdgeLabel::kSeen, EdgeLabel::kUnseen, EdgeLabel::kSeen, EdgeLabel::kSeen};
    slice.polygons.push_back(room);
    map.slices.push_back(slice);
    map.viewpoints.push_back({{2.0, 2.5}, 0.0, std::numbers::pi});
    const auto path = dir / "map.geojson";
    EXPECT_EQ(mapping::WriteGeoJsonFile(path, map), "");
    return path;
}

TEST(PlanCommand, PlansAViewTowardsTheUnseenEdgeOutsideTheBoxes) {
    const auto dir = TestDataDir();
    const auto map = WriteRoomMap(dir);
    geometry::OrientedBox table;  // a 2 x 5 m block over the west half of the east part
    table.center_xy = {5.0, 1.0};
    table.half_extent = {1.0, 0.6};
    table.z_min_m = 0.0;
    table.z_max_m = 0.75;
    ASSERT_EQ(planning::WriteBoxesJson(dir / "boxes.json", {table}, {"table"}), "");
    const CliOutcome o = Plan({"--map", map.string(), "--pose", "2,2.5,0", "--boxes",
                            (dir / "boxes.json").string(), "--picture", (dir / "plan.png").string(),
                            "--out", (dir / "plan.json").string()});
    ASSERT_EQ(o.status, 0) << o.err;
    const auto plan = nlohmann::json::parse(o.out);
    EXPECT_EQ(plan["format"], "ariadne-plan/1");
    ASSERT_TRUE(plan["has_view"].get<bool>()) << plan["reason"];
    EXPECT_TRUE(plan["reachability_checked"].get<bool>());
    EXPECT_GT(plan["planning_time_ms"].get<double>(), 0.0);
    const double x = plan["view"]["x_m"], y = plan["view"]["y_m"], yaw = plan["view"]["yaw_rad"];
    EXPECT_GT(x, 0.0);
    EXPECT_LT(x, 8.0);
    EXPECT_GT(y, 0.0);
    EXPECT_LT(y, 5.0);
    EXPECT_LT(std::abs(yaw), std::numbers::pi / 2) << "the unseen wall lies east (yaw 0)";
    EXPECT_FALSE(std::abs(x - 5.0) <= 1.0 && std::abs(y - 1.0) <= 0.6) << "view inside the box";
    EXPECT_EQ(plan["slices"][0]["num_candidates"], 200);
    EXPECT_FALSE(plan["slices"][0]["candidates"].empty());
    EXPECT_FALSE(cv::imread((dir / "plan.png").string()).empty());
    std::ifstream written(dir / "plan.json");
    EXPECT_EQ(nlohmann::json::parse(written)["view"], plan["view"]);
}

TEST(PlanCommand, SameSeedSamePlanOtherSeedOtherCandidates) {
    const auto map = WriteRoomMap(TestDataDir());
    const std::vector<std::string> base = {"--map", map.string(), "--pose", "2,2.5,0", "--brief"};
    auto with = [&](std::vector<std::string> extra) {
        extra.insert(extra.begin(), base.begin(), base.end());
        const CliOutcome o = Plan(extra);
        EXPECT_EQ(o.status, 0) << o.err;
        auto j = nlohmann::json::parse(o.out);
        j.erase("planning_time_ms");
        for (auto& s : j["slices"]) s.erase("times_ms");
        return j;
    };
    const auto a = with({"--seed", "5"}), b = with({"--seed", "5"}), c = with({"--seed", "6"});
    EXPECT_EQ(a, b);
    EXPECT_NE(a["view"], c["view"]);
    EXPECT_FALSE(a["slices"][0].contains("candidates")) << "--brief leaves them out";
    EXPECT_EQ(with({"--candidates", "37"})["slices"][0]["num_candidates"], 37);
}

TEST(PlanCommand, NoNextViewIsAnAnswerWithItsReason) {
    const auto dir = TestDataDir();
    const auto map = WriteRoomMap(dir);
    const CliOutcome outside = Plan({"--map", map.string(), "--pose", "20,20,0", "--brief"});
    EXPECT_EQ(outside.status, 0) << outside.err;
    EXPECT_EQ(nlohmann::json::parse(outside.out)["status"], "pose_outside_map");

    mapping::MapSnapshot closed;
    closed.slices.resize(1);
    geometry::LabeledPolygon room;
    room.outer.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
    room.outer.labels.assign(4, EdgeLabel::kSeen);
    closed.slices[0].polygons.push_back(room);
    ASSERT_EQ(mapping::WriteGeoJsonFile(dir / "closed.geojson", closed), "");
    const CliOutcome done =
        Plan({"--map", (dir / "closed.geojson").string(), "--pose", "2,2,0", "--brief"});
    EXPECT_EQ(done.status, 0) << done.err;
    const auto plan = nlohmann::json::parse(done.out);
    EXPECT_FALSE(plan["has_view"].get<bool>());
    EXPECT_EQ(plan["status"], "no_unseen_edges");
}

TEST(PlanCommand, BadInputSaysWhatAndWhereAndExitsNonZero) {
    const auto dir = TestDataDir();
    const auto map = WriteRoomMap(dir);
    CliOutcome o = Plan({"--map", (dir / "missing.geojson").string(), "--pose", "1,1,0"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("missing.geojson"));
    std::ofstream(dir / "broken.geojson") << "{\"type\": \"FeatureCollection\", \"features\": 3}";
    o = Plan({"--map", (dir / "broken.geojson").string(), "--pose", "1,1,0"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("broken.geojson"));
    std::ofstream(dir / "boxes.json") << "{\"format\": \"ariadne-boxes/1\",\n \"boxes\": [\n"
                                         "  {\"center\": [1, 1, 0.5], \"size\": [1, -1, 1]}]}";
    o = Plan({"--map", map.string(), "--pose", "1,1,0", "--boxes", (dir / "boxes.json").string()});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("boxes.json:3"));
    o = Plan({"--map", map.string(), "--pose", "1,1"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("X,Y,YAW_DEG"));
    o = Plan({"--map", map.string(), "--pose", "1,1,0", "--candidates", "0"});
    EXPECT_NE(o.status, 0);
    EXPECT_THAT(o.err, HasSubstr("--candidates"));
    o = Plan({"--pose", "1,1,0"});
    EXPECT_NE(o.status, 0);
    EXPECT_THAT(o.err, HasSubstr("--map"));
}

}  // namespace
}  // namespace ariadne::test
