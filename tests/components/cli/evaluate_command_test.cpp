// `ariadne evaluate` on a real `ariadne explore --inprocess` run of small_room: the JSON has every
// metric, agrees with what explore wrote into report.json's summary, and bad input is refused
// with the file named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "CliRun.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

TEST(EvaluateCommand, AgreesWithTheSummaryExploreWrote) {
    const auto run = TestDataDir() / "run";
    const CliOutcome explore = RunAriadne({"explore", "--inprocess", "--world", "small_room", "--out",
                                     run.string(), "--resolution", "181x128", "--seed", "3"},
                                    240s);
    ASSERT_EQ(explore.status, 0) << explore.err;
    EXPECT_THAT(explore.out, HasSubstr("evaluation coverage_area="));
    std::ifstream in(run / "report.json");
    const nlohmann::json summary = nlohmann::json::parse(in).at("summary");
    ASSERT_TRUE(summary.at("coverage_area").is_number()) << summary.dump(1);
    ASSERT_TRUE(summary.at("coverage_surface").is_number()) << summary.dump(1);
    EXPECT_FALSE(summary.contains("coverage_note"));

    const CliOutcome o = RunAriadne({"evaluate", "--world", "small_room", "--run", run.string()}, 120s);
    ASSERT_EQ(o.status, 0) << o.err;
    const nlohmann::json j = nlohmann::json::parse(o.out);
    EXPECT_EQ(j.at("format"), "ariadne-evaluation/1");
    for (const char* key : {"coverage_area", "coverage_surface", "false_free_area_m2",
                            "false_free_share", "ate_translation_m", "ate_rotation_deg"}) {
        ASSERT_TRUE(j.at(key).is_number()) << key;
    }
    // Deterministic (seeded samples, same files): exactly what explore wrote.
    EXPECT_DOUBLE_EQ(j.at("coverage_area").get<double>(),
                     summary.at("coverage_area").get<double>());
    EXPECT_DOUBLE_EQ(j.at("coverage_surface").get<double>(),
                     summary.at("coverage_surface").get<double>());
    EXPECT_DOUBLE_EQ(j.at("false_free_area_m2").get<double>(),
                     summary.at("false_free_area_m2").get<double>());
    EXPECT_NEAR(j.at("ate_translation_m").get<double>(),
                summary.at("ate_translation_m").get<double>(), 1e-9);
    EXPECT_EQ(j.at("collisions"), summary.at("collisions"));  // swept truth vs the simulator's
    // A finished exploration of a small furnished room: sanity bounds, not tuned values.
    EXPECT_GT(j.at("coverage_area").get<double>(), 0.5);
    EXPECT_LE(j.at("coverage_area").get<double>(), 1.0);
    EXPECT_GT(j.at("coverage_surface").get<double>(), 0.3);
    EXPECT_LT(j.at("false_free_share").get<double>(), 0.05);
    EXPECT_LT(j.at("ate_translation_m").get<double>(), 0.2);
}

TEST(EvaluateCommand, RefusesMissingAndMalformedFilesNamingThem) {
    const auto dir = TestDataDir();
    CliOutcome o =
        RunAriadne({"evaluate", "--world", "small_room", "--run", (dir / "none").string()}, 30s);
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("none: not a folder"));
    std::ofstream(dir / "report.json") << "{\"summary\": {}, \"scans\": [\n}";
    std::ofstream(dir / "trajectory.csv") << "stamp_s\n";
    o = RunAriadne({"evaluate", "--world", "small_room", "--run", dir.string()}, 30s);
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("report.json: not valid JSON"));
    EXPECT_THAT(o.err, HasSubstr("line 2"));
    EXPECT_THAT(o.err, HasSubstr("map.geojson: cannot open"));
    EXPECT_THAT(o.err, HasSubstr("cloud.ply"));
    EXPECT_THAT(o.err, HasSubstr("trajectory.csv:1: header"));
    o = RunAriadne({"evaluate", "--world", "no_such_world", "--run", dir.string()}, 30s);
    EXPECT_EQ(o.status, 2);
    EXPECT_THAT(o.err, HasSubstr("no_such_world"));
}

}  // namespace
}  // namespace ariadne::test
