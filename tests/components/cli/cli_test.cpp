// The `ariadne` command line as a user meets it: help, version, clear errors, exit codes.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "CliRun.hpp"

namespace ariadne::test {
namespace {

CliOutcome Ariadne(std::vector<std::string> args) {
    return RunAriadne(std::move(args), std::chrono::seconds(20));
}

TEST(Cli, HelpListsSubcommandsAndDdsOptions) {
    const CliOutcome o = Ariadne({"--help"});
    EXPECT_EQ(o.status, 0);
    EXPECT_NE(o.out.find("explore"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("drive"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("--domain"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("ARIADNE_DOMAIN_ID"), std::string::npos) << o.out;
    const CliOutcome sub = Ariadne({"explore", "--help"});
    EXPECT_EQ(sub.status, 0);
    EXPECT_NE(sub.out.find("Usage: ariadne explore"), std::string::npos) << sub.out;
}

TEST(Cli, VersionIsTheProjectVersion) {
    const CliOutcome o = Ariadne({"--version"});
    EXPECT_EQ(o.status, 0);
    EXPECT_EQ(o.out, "ariadne " ARIADNE_TEST_VERSION "\n");
}

TEST(Cli, ExploreRefusesBadInputClearly) {
    CliOutcome o = Ariadne({"explore", "--world", "no_such_world", "--out", "/tmp/ariadne-cli-x"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("no_such_world"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("castle_hall"), std::string::npos) << o.err;  // lists the known worlds
    o = Ariadne({"explore", "--world", "small_room", "--out", "/proc/ariadne-cannot-write"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("output folder /proc/ariadne-cannot-write"), std::string::npos) << o.err;
    o = Ariadne({"explore", "--planner", "greedy"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("--planner: 'greedy' is not one of nbv, random, frontier"),
              std::string::npos)
        << o.err;
    o = Ariadne({"explore", "--resolution", "100x100"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("--resolution"), std::string::npos) << o.err;
    o = Ariadne({"explore", "--slices", "0.5,abc"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("slice height 'abc'"), std::string::npos) << o.err;
}

TEST(Cli, ErrorsAreClearAndNonZero) {
    CliOutcome o = Ariadne({});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("subcommand is required"), std::string::npos) << o.err;
    o = Ariadne({"fly"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("unknown subcommand 'fly' (available: "), std::string::npos) << o.err;
    for (const char* sub : {"drive", "evaluate", "explore", "plan", "register", "scan", "segment"}) {
        EXPECT_NE(o.err.find(sub, o.err.find("available:")), std::string::npos) << sub << o.err;
    }
    o = Ariadne({"--bogus", "explore"});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("--bogus"), std::string::npos) << o.err;
    o = Ariadne({"--domain", "233", "explore"});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("not in range"), std::string::npos) << o.err;
}

// `ariadne drive`: one simulated drive in a shipped world, JSON out. small_room (deploy/worlds):
// the robot starts at (1.2, 1.5, 0); a standing table stands at (4.0, 1.5), the desk at (1.2, 4.3).
TEST(CliDrive, ReachedDriveReportsErrorsPathAndRotation) {
    const CliOutcome o =
        Ariadne({"drive", "--world", "small_room", "--from", "1.2,1.5,0", "--to", "2.8,2.6,90"});
    ASSERT_EQ(o.status, 0) << o.err << o.out;
    const auto j = nlohmann::json::parse(o.out);
    EXPECT_EQ(j["world"], "small_room");
    EXPECT_EQ(j["backend"], "sim");
    EXPECT_EQ(j["reached"], true);
    EXPECT_EQ(j["status"], "succeeded");
    EXPECT_LT(j["final_error"]["position_m"].get<double>(), 0.03);
    EXPECT_LT(std::abs(j["final_error"]["yaw_deg"].get<double>()), 2.0);
    // Longer than the straight line, and it turned by at least the 90 deg asked for.
    EXPECT_GT(j["path_length_m"].get<double>(), std::hypot(1.6, 1.1));
    EXPECT_GE(j["rotation_deg"].get<double>(), 89.0);
    EXPECT_EQ(j["num_collisions"], 0);
    EXPECT_GT(j["odometry_error"]["position_m"].get<double>(), 0.0) << "sim: odometry drifts";
    const CliOutcome ideal = Ariadne({"drive", "--world", "small_room", "--from", "1.2,1.5,0", "--to",
                                   "2.8,2.6,90", "--backend", "ideal"});
    ASSERT_EQ(ideal.status, 0) << ideal.err;
    EXPECT_EQ(nlohmann::json::parse(ideal.out)["odometry_error"]["position_m"].get<double>(), 0.0);
}

TEST(CliDrive, DriveIntoATableStopsThereAndNamesIt) {
    const CliOutcome o =
        Ariadne({"drive", "--world", "small_room", "--from", "1.2,1.5,0", "--to", "4.5,3.0,90"});
    EXPECT_EQ(o.status, 1) << "not reached";
    const auto j = nlohmann::json::parse(o.out);
    EXPECT_EQ(j["reached"], false);
    EXPECT_EQ(j["reason"], "collision");
    ASSERT_EQ(j["num_collisions"], 1);
    EXPECT_EQ(j["collisions"][0]["object"], "standing_table");
    EXPECT_GT(j["final_error"]["position_m"].get<double>(), 1.0);
}

TEST(CliDrive, BadInputIsRefusedWithAClearMessage) {
    CliOutcome o = Ariadne({"drive", "--world", "small_room", "--from", "1.2,1.5,0"});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("--to is required"), std::string::npos) << o.err;
    o = Ariadne({"drive", "--world", "small_room", "--from", "1.2,1.5", "--to", "2,2,0"});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("'1.2,1.5' is not a pose X,Y,YAW_DEG"), std::string::npos) << o.err;
    o = Ariadne({"drive", "--world", "atlantis", "--from", "0,0,0", "--to", "1,0,0"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("unknown world 'atlantis'; available worlds:"), std::string::npos)
        << o.err;
    o = Ariadne({"drive", "--world", "small_room", "--from", "1.2,4.3,0", "--to", "2,2,0"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("--from 1.2,4.3,0: the robot's 0.8 x 0.6 m footprint"), std::string::npos)
        << o.err;
    EXPECT_NE(o.err.find("'desk'"), std::string::npos) << o.err;
    o = Ariadne({"drive", "--world", "small_room", "--from", "1.2,1.5,0", "--to", "2,2,0",
                 "--backend", "warp"});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("--backend: warp not in {sim,ideal}"), std::string::npos) << o.err;
    EXPECT_TRUE(o.out.empty()) << "no JSON on bad input";
    o = Ariadne(
        {"drive", "--world", "small_room", "--from", "1.2,1.5,0", "--to", "2,2,0", "--speed", "2"});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("--speed"), std::string::npos) << o.err;
    // A world file that is not valid YAML: the message names the file and the line.
    const auto dir = BinaryDir() / "test-worlds";  // not TestLogDir(): each run empties that
    std::filesystem::create_directories(dir);
    const auto file = dir / "broken_world.yaml";
    {
        std::ofstream out(file);
        out << "name: broken\nwalls:\n  - [0, 0]\n  - [1, 0\n";
    }
    o = Ariadne({"drive", "--world", file.string(), "--from", "0,0,0", "--to", "1,0,0"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("--world " + file.string() + ": " + file.string() + ":"),
              std::string::npos)
        << o.err;
    EXPECT_NE(o.err.find("invalid YAML"), std::string::npos) << o.err;
    EXPECT_TRUE(o.out.empty()) << "no JSON on bad input";
}

}  // namespace
}  // namespace ariadne::test
