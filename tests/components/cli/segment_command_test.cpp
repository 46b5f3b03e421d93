// `ariadne segment`: `ariadne scan` of small_room written as uos, then segmented; the JSON
// holds the floor, the ceiling, and boxes around the standing table (its whole top, from the
// floor up) and the cabinet, none around a wall; the scans/ of an `ariadne explore` run
// segment without options; --grid gives the grid of a headerless file and is checked against
// the header and the point count; bad input gets a clear message, non-zero.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "CliRun.hpp"
#include "geometry/OrientedBox.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

CliOutcome Ariadne(std::vector<std::string> args) {
    return RunAriadne(std::move(args), std::chrono::seconds(120));
}

std::vector<geometry::OrientedBox> Boxes(const nlohmann::json& j) {
    std::vector<geometry::OrientedBox> boxes;
    for (const auto& o : j.at("objects")) {
        const auto& b = o.at("box");
        geometry::OrientedBox box;
        box.center_xy = {b.at("center_xy_m")[0].get<double>(), b.at("center_xy_m")[1].get<double>()};
        box.half_extent = {b.at("half_extent_m")[0].get<double>(),
                           b.at("half_extent_m")[1].get<double>()};
        box.yaw_rad = b.at("yaw_rad").get<double>();
        box.z_min_m = b.at("z_min_m").get<double>();
        box.z_max_m = b.at("z_max_m").get<double>();
        boxes.push_back(box);
    }
    return boxes;
}

// The level frame of the result is the robot frame levelled onto the floor: on small_room's
// flat floor it equals the robot frame to within the floor fit (sub-cm).
Eigen::Vector3d WorldToRobot(const geometry::Pose2& T_world_robot, double x, double y, double z) {
    const Eigen::Vector3d p = geometry::ToIsometry3(T_world_robot).inverse() * Eigen::Vector3d(x, y, z);
    return p;
}

TEST(SegmentCommand, SegmentsAScanOfSmallRoom) {
    const auto dir = TestDataDir();
    const CliOutcome scan = Ariadne({"scan", "--world", "small_room", "--resolution", "181x256",
                                  "--seed", "5", "--uos", (dir / "uos").string()});
    ASSERT_EQ(scan.status, 0) << scan.err;
    const CliOutcome o = Ariadne(
        {"segment", (dir / "uos" / "scan000.3d").string(), "--out", (dir / "seg").string()});
    ASSERT_EQ(o.status, 0) << o.out << o.err;
    EXPECT_THAT(o.out, HasSubstr("floor: "));
    EXPECT_THAT(o.out, HasSubstr("wrote " + (dir / "seg" / "segment.json").string()));

    std::ifstream in(dir / "seg" / "segment.json");
    ASSERT_TRUE(in) << "no segment.json";
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("format"), "ariadne.segment/1");
    EXPECT_TRUE(j.at("ok").get<bool>());
    EXPECT_TRUE(j.at("floor").at("found").get<bool>());
    EXPECT_NEAR(j.at("floor").at("height_at_origin_m").get<double>(), 0.0, 0.01);
    ASSERT_TRUE(j.at("ceiling").at("found").get<bool>());
    EXPECT_NEAR(j.at("ceiling").at("z_m").get<double>(), 2.6, 0.03);
    int walls = 0;
    for (const auto& g : j.at("vertical_groups")) walls += g.at("is_wall").get<bool>() ? 1 : 0;
    EXPECT_GE(walls, 3);  // the robot at (1.2, 1.5) facing east sees the south, east, north walls

    const geometry::Pose2 start{1.2, 1.5, 0.0};  // small_room's robot start
    const std::vector<geometry::OrientedBox> boxes = Boxes(j);
    ASSERT_FALSE(boxes.empty());
    // The standing table (centre (4.0, 1.5), 0.7 x 0.7 m top, yaw 15 deg, 1.10 m high): one box
    // holds the corners of its top at the floor and at the top.
    bool table_in_one_box = false;
    for (const auto& box : boxes) {
        bool all = true;
        for (double cx : {-0.35, 0.35}) {
            for (double cy : {-0.35, 0.35}) {
                const double c = std::cos(15.0 * M_PI / 180.0), s = std::sin(15.0 * M_PI / 180.0);
                for (double z : {0.02, 1.08}) {
                    all = all && geometry::Contains(box, WorldToRobot(start, 4.0 + c * cx - s * cy,
                                                                      1.5 + s * cx + c * cy, z),
                                                    0.02);
                }
            }
        }
        table_in_one_box = table_in_one_box || all;
    }
    EXPECT_TRUE(table_in_one_box) << o.out;
    // The cabinet (centre (5.5, 4.55), 1.8 m high) is inside a box.
    EXPECT_TRUE(std::any_of(boxes.begin(), boxes.end(), [&](const auto& box) {
        return geometry::Contains(box, WorldToRobot(start, 5.5, 4.4, 0.8));
    }));
    // No box is a wall: every box's centre lies inside the room or the closet, and none is
    // longer than the largest object (the desk, 1.4 m) plus the extensions into unseen space.
    for (const auto& box : boxes) {
        const Eigen::Vector2d c = geometry::TransformPoint(start, box.center_xy);
        const bool in_room = c.x() > 0.1 && c.x() < 5.9 && c.y() > 0.1 && c.y() < 4.9;
        const bool in_closet = c.x() > 6.1 && c.x() < 7.7 && c.y() > 0.1 && c.y() < 2.3;
        EXPECT_TRUE(in_room || in_closet) << c.transpose();
        EXPECT_LT(2.0 * box.half_extent.maxCoeff(), 2.5) << c.transpose();
    }
    const cv::Mat png = cv::imread((dir / "seg" / "segment.png").string(), cv::IMREAD_COLOR);
    EXPECT_FALSE(png.empty());
}

std::vector<std::string> ReadLines(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

void WriteLines(const std::filesystem::path& file, const std::vector<std::string>& lines) {
    std::ofstream out(file);
    for (const std::string& line : lines) out << line << "\n";
}

// The bug this guards against: explore wrote only the valid points without a header, and
// segment could not tell the grid (azimuth resets uneven). Now scans/ keeps the organised grid:
// small_room (the reported case; every cell valid) and castle_hall (hundreds of no-returns,
// which keep their line as 0 0 0 and come back as the invalid cells).
TEST(SegmentCommand, SegmentsTheScansOfAnExploreRunWithoutOptions) {
    const auto dir = TestDataDir();
    struct Case {
        const char* world;
        const char* scans;
        double ceiling_m;
        bool has_invalid;
    };
    for (const Case& c :
         {Case{"small_room", "2", 2.6, false}, Case{"castle_hall", "1", 6.5, true}}) {
        const auto run = dir / c.world;
        const CliOutcome explore =
            Ariadne({"explore", "--inprocess", "--world", c.world, "--seed", "1", "--out",
                     run.string(), "--max-scans", c.scans, "--resolution", "181x128"});
        ASSERT_EQ(explore.status, 0) << explore.out << explore.err;
        const auto file = run / "scans" / "scan000.3d";
        const std::vector<std::string> lines = ReadLines(file);
        ASSERT_FALSE(lines.empty()) << c.world;
        EXPECT_EQ(lines.front(), "181 x 128") << c.world;      // 3DTK's header form
        EXPECT_EQ(lines.size(), 1u + 181u * 128u) << c.world;  // one line per cell
        const auto zero_lines = static_cast<std::size_t>(std::count_if(
            lines.begin(), lines.end(),
            [](const std::string& l) { return l.rfind("0.0000 0.0000 0.0000 ", 0) == 0; }));
        EXPECT_EQ(zero_lines > 0, c.has_invalid) << c.world << ": " << zero_lines;

        const CliOutcome o =
            Ariadne({"segment", file.string(), "--out", (dir / "seg" / c.world).string()});
        ASSERT_EQ(o.status, 0) << o.out << o.err;
        EXPECT_THAT(o.out, HasSubstr(std::to_string(181 * 128 - zero_lines) +
                                     " valid returns in 23168 cells"));
        std::ifstream in(dir / "seg" / c.world / "segment.json");
        ASSERT_TRUE(in) << c.world;
        const nlohmann::json j = nlohmann::json::parse(in);
        EXPECT_TRUE(j.at("floor").at("found").get<bool>()) << c.world;
        EXPECT_NEAR(j.at("floor").at("height_at_origin_m").get<double>(), 0.0, 0.02) << c.world;
        ASSERT_TRUE(j.at("ceiling").at("found").get<bool>()) << c.world;
        EXPECT_NEAR(j.at("ceiling").at("z_m").get<double>(), c.ceiling_m, 0.03) << c.world;
    }
}

TEST(SegmentCommand, GridOptionGivesAndChecksTheGrid) {
    const auto dir = TestDataDir();
    const CliOutcome scan = Ariadne({"scan", "--world", "small_room", "--resolution", "181x128",
                                     "--seed", "3", "--uos", (dir / "uos").string()});
    ASSERT_EQ(scan.status, 0) << scan.err;
    const auto organised = dir / "uos" / "scan000.3d";
    std::vector<std::string> lines = ReadLines(organised);
    ASSERT_EQ(lines.size(), 1u + 181u * 128u);
    ASSERT_EQ(lines.front(), "181 x 128");
    const auto seg = [&](std::vector<std::string> args) {
        args.insert(args.begin(), "segment");
        args.insert(args.end(), {"--out", (dir / "seg").string()});
        return Ariadne(std::move(args));
    };

    // A headerless organised file (as 3DTK writes its recordings) with its .pose.
    lines.erase(lines.begin());
    const auto headerless = dir / "scan001.3d";
    WriteLines(headerless, lines);
    std::filesystem::copy_file(dir / "uos" / "scan000.pose", dir / "scan001.pose");
    CliOutcome o = seg({headerless.string(), "--grid", "181x128"});
    EXPECT_EQ(o.status, 0) << o.out << o.err;
    EXPECT_THAT(o.out, HasSubstr("floor: "));
    o = seg({headerless.string(), "--grid", "181x256"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("--grid 181x256: " + headerless.string() +
                                 " holds 23168 points, not the 46336 cells of a 181 x 256 grid"));

    // A header and a --grid that disagree; one that agrees is accepted.
    o = seg({organised.string(), "--grid", "361x128"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("--grid 361x128: " + organised.string() +
                                 " says it is a 181 x 128 grid (its header), not 361 x 128"));
    o = seg({organised.string(), "--grid", "181x128"});
    EXPECT_EQ(o.status, 0) << o.err;

    // Bad syntax names the option and the text.
    for (const char* bad : {"181", "181x", "181x128x2", "181*128", "1x128"}) {
        o = seg({organised.string(), "--grid", bad});
        EXPECT_EQ(o.status, 2) << bad;
        EXPECT_THAT(o.err, HasSubstr(std::string("ariadne segment: error: --grid: '") + bad + "'"))
            << bad;
    }

    // Only some points of a grid, no header (what explore wrote before): the grid cannot be
    // inferred, and the message says which option gives it; with --grid the count is refused.
    std::vector<std::string> valid_only;
    for (const std::string& line : lines) {
        if (line.rfind("0.0000 0.0000 0.0000", 0) != 0) valid_only.push_back(line);
    }
    valid_only.erase(valid_only.begin() + 60, valid_only.begin() + 65);  // uneven slices for sure
    const auto partial = dir / "scan002.3d";
    WriteLines(partial, valid_only);
    std::filesystem::copy_file(dir / "uos" / "scan000.pose", dir / "scan002.pose");
    o = seg({partial.string()});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr(partial.string() + ": cannot infer the scan grid from " +
                                 std::to_string(valid_only.size()) + " points"));
    EXPECT_THAT(o.err, HasSubstr("give it with --grid POINTSxSLICES"));
    o = seg({partial.string(), "--grid", "181x128"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("--grid 181x128: " + partial.string() + " holds " +
                                 std::to_string(valid_only.size()) + " points, not the 23168"));

    // --grid is for .3d files only.
    const auto ply = (dir / "x.ply").string();
    std::ofstream(ply) << "ply\n";
    o = seg({ply, "--grid", "181x128"});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("--grid is for uos .3d files"));
}

TEST(SegmentCommand, BadInputIsExplained) {
    const auto dir = TestDataDir();
    const std::string missing = (dir / "nothing_here.3d").string();
    CliOutcome o = Ariadne({"segment", missing, "--out", (dir / "seg").string()});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("ariadne segment: error: SCAN_FILE '" + missing +
                                 "' does not exist"));
    EXPECT_FALSE(std::filesystem::exists(dir / "seg" / "segment.json"));

    const auto garbage = dir / "garbage.3d";
    std::ofstream(garbage) << "1 2 3\n4 five 6\n";
    o = Ariadne({"segment", garbage.string(), "--out", (dir / "seg").string()});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr(garbage.string() + ":2"));

    const auto short_grid = dir / "short.3d";
    std::ofstream(short_grid) << "181 x 256\n100 0 0\n";
    o = Ariadne({"segment", short_grid.string(), "--out", (dir / "seg").string()});
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("1 points do not fill its 181 x 256 header grid"));

    o = Ariadne({"segment"});
    EXPECT_NE(o.status, 0);
    EXPECT_THAT(o.err, HasSubstr("SCAN_FILE"));
}

}  // namespace
}  // namespace ariadne::test
