// The whole mission across three hosts: ariadne-sensor in `robot`, ariadne-motor in `pc104`,
// ariadne-mapper in `offboard` (network namespaces, support/Netns.hpp), small_room at 181x128,
// once per discovery mode, then `ariadne evaluate` of the run against the world. And the same
// mission with the offboard link cut for 2 s while the robot drives (docs/deployment.md, "Link
// faults").
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "NetnsDeployment.hpp"
#include "RunFiles.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;

class NetnsExploration : public ::testing::TestWithParam<Discovery> {};

TEST_P(NetnsExploration, SmallRoomIsExploredWithEachComponentOnItsOwnHost) {
    const auto bin = BinaryDir() / "bin";
    if (!std::filesystem::exists(bin / "ariadne-mapper"))
        GTEST_SKIP() << "ariadne-mapper not built yet";
    if (!std::filesystem::exists(bin / "ariadne-motor"))
        GTEST_SKIP() << "ariadne-motor not built yet";
    ARIADNE_REQUIRE_NETNS();
    DomainLease domain(CurrentTestName());
    NetnsDeployment deployment(GetParam(), domain.id());
    const auto out = TestDataDir("run", false);

    auto sensor =
        deployment.Start("robot", "sensor", "ariadne-sensor",
                         {"--backend", "sim", "--world", "small_room", "--time-scale", "0"});
    auto motor =
        deployment.Start("pc104", "motor", "ariadne-motor",
                         {"--backend", "sim", "--world", "small_room", "--time-scale", "0"});
    auto mapper =
        deployment.Start("offboard", "mapper", "ariadne-mapper",
                         {"--out", out.string(), "--resolution", "181x128", "--world-name",
                          "small_room", "--max-scans", "15", "--startup-timeout-s", "60"});
    const auto status = mapper->WaitForExit(240s);
    ASSERT_TRUE(status) << mapper->Describe();
    ASSERT_EQ(*status, 0) << mapper->Describe() << sensor->Describe() << motor->Describe();
    EXPECT_NE(mapper->Stdout().find("done scans="), std::string::npos) << mapper->Describe();

    const nlohmann::json report = ReadJsonFile(out / "report.json");
    ASSERT_FALSE(report.is_discarded()) << mapper->Describe();
    const nlohmann::json& s = report["summary"];
    ASSERT_GE(s["scans"].get<std::size_t>(), 2u) << s.dump();
    EXPECT_EQ(s["collisions"].get<int>(), 0) << s.dump();
    // The mapper never reads the world: the run is measured against it afterwards, as
    // `ariadne explore` does at its end, by `ariadne evaluate` on the written folder. The
    // standard of the loopback run of the same mission (MissionLoopback, docs/mission.md).
    // Its own log folder: TestLogDir() would empty the hosts' logs.
    const RunEvaluation evaluation =
        EvaluateRun("small_room", out, out.parent_path() / "evaluate-logs");
    ASSERT_EQ(evaluation.status, 0) << evaluation.describe;
    const nlohmann::json& e = evaluation.json;
    ASSERT_FALSE(e.is_discarded()) << evaluation.describe;
    ASSERT_TRUE(e["coverage_area"].is_number()) << e.dump();
    EXPECT_GE(e["coverage_area"].get<double>(), 0.90) << e.dump();
    EXPECT_EQ(e["collisions"].get<int>(), 0) << e.dump();
    for (std::size_t i = 0; i < report["scans"].size(); ++i) {
        EXPECT_TRUE(report["scans"][i]["true_pose"].is_object())
            << i;  // truth crossed pc104->robot
    }
}

double WallNow() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

/// Lines of `text` that contain `needle`.
std::vector<std::string> LinesWith(const std::string& text, const std::string& needle) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.find(needle) != std::string::npos) out.push_back(line);
    }
    return out;
}

/// The number after `key=` in `line`, or -1.
double Field(const std::string& line, const std::string& key) {
    const auto at = line.find(key + "=");
    if (at == std::string::npos) return -1.0;
    return std::stod(line.substr(at + key.size() + 1));
}

/// Wall time (epoch s) of a spdlog line "[YYYY-mm-dd HH:MM:SS.mmm] ..." (local time), or -1.
double LogTime(const std::string& line) {
    std::tm tm{};
    int ms = 0;
    if (std::sscanf(line.c_str(), "[%d-%d-%d %d:%d:%d.%d]", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                    &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &ms) != 7) {
        return -1.0;
    }
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    tm.tm_isdst = -1;
    return static_cast<double>(std::mktime(&tm)) + ms / 1000.0;
}

struct Cut {
    double start_s = 0, end_s = 0, restore_start_s = 0, restore_end_s = 0;
};

// small_room across the three hosts, the motor at time scale 1 (drives take wall seconds). When
// the motor starts a goal, the offboard host's link goes down for 2 s: the motor's watchdog
// must stop the robot within 200 ms, the mapper must ride the outage out (Stop, wait, resume)
// and finish the mission normally, with every scan the sensor served registered once. Retried
// on the next goal (up to 3 cuts) when the goal ended before the cut took effect.
class NetnsLinkFault : public ::testing::TestWithParam<Discovery> {};

TEST_P(NetnsLinkFault, OffboardLinkCutFor2sWhileDrivingStopsTheRobotAndTheMissionGoesOn) {
    const auto bin = BinaryDir() / "bin";
    ARIADNE_REQUIRE_NETNS();
    DomainLease domain(CurrentTestName());
    NetnsDeployment deployment(GetParam(), domain.id());
    const auto out = TestDataDir("run", false);
    auto sensor =
        deployment.Start("robot", "sensor", "ariadne-sensor",
                         {"--backend", "sim", "--world", "small_room", "--time-scale", "0"});
    auto motor =
        deployment.Start("pc104", "motor", "ariadne-motor",
                         {"--backend", "sim", "--world", "small_room", "--time-scale", "1"});
    auto mapper =
        deployment.Start("offboard", "mapper", "ariadne-mapper",
                         {"--out", out.string(), "--resolution", "181x128", "--world-name",
                          "small_room", "--max-scans", "15", "--startup-timeout-s", "60"});

    std::vector<Cut> cuts;
    std::vector<std::string> watchdog;  // the motor's watchdog lines after a cut
    std::size_t goals_seen = 0;
    const auto give_up = std::chrono::steady_clock::now() + 200s;
    while (watchdog.empty() && cuts.size() < 3 && mapper->Running() &&
           std::chrono::steady_clock::now() < give_up) {
        const std::size_t started = LinesWith(motor->Stdout(), " (map) from writer").size();
        if (started <= goals_seen) {
            std::this_thread::sleep_for(5ms);
            continue;
        }
        goals_seen = started;
        std::this_thread::sleep_for(250ms);  // the robot accelerates: it drives when cut
        Cut c;
        c.start_s = WallNow();
        deployment.lab().Cut("offboard");
        c.end_s = WallNow();
        std::this_thread::sleep_for(2s);
        c.restore_start_s = WallNow();
        deployment.lab().Restore("offboard");
        c.restore_end_s = WallNow();
        cuts.push_back(c);
        for (const auto& w : LinesWith(motor->Stdout(), "watchdog: goal")) {
            if (Field(w, "stopped_wall") >= c.start_s) watchdog.push_back(w);
        }
        // Whatever the goal did, let the goal counter see only goals sent after the outage.
        goals_seen = LinesWith(motor->Stdout(), " (map) from writer").size();
    }
    ASSERT_FALSE(cuts.empty()) << "no goal was ever started" << mapper->Describe()
                               << motor->Describe();
    ASSERT_FALSE(watchdog.empty())
        << "no cut landed while the robot drove (" << cuts.size() << " cuts)" << motor->Describe();
    const Cut& c = cuts.back();
    const double stopped_s = Field(watchdog.front(), "stopped_wall");
    const double lost_s = Field(watchdog.front(), "lost_wall");
    std::printf(
        "[ link fault ] %zu cut(s); robot stopped %.0f ms after the cut command ended "
        "(%.0f ms after it began; ip took %.0f ms), liveliness lost noticed %.0f ms after\n",
        cuts.size(), (stopped_s - c.end_s) * 1e3, (stopped_s - c.start_s) * 1e3,
        (c.end_s - c.start_s) * 1e3, (lost_s - c.end_s) * 1e3);
    RecordProperty("stop_after_cut_ms",
                   std::to_string(static_cast<int>((stopped_s - c.end_s) * 1e3)));
    EXPECT_LT(stopped_s - c.end_s, 0.2) << watchdog.front();

    const auto status = mapper->WaitForExit(240s);
    ASSERT_TRUE(status) << mapper->Describe();
    ASSERT_EQ(*status, 0) << mapper->Describe() << sensor->Describe() << motor->Describe();
    // The mapper noticed the outage, stopped the robot, and resumed once the link was back.
    const auto outages = LinesWith(mapper->Stderr(), "OUTAGE ");
    const auto resumed = LinesWith(mapper->Stderr(), "RESUMED after ");
    EXPECT_GE(outages.size(), 1u) << mapper->Describe();
    EXPECT_EQ(resumed.size(), outages.size()) << mapper->Describe();
    for (const auto& r : resumed) {
        std::printf("[ link fault %s ] mapper: %s\n", Name(GetParam()).c_str(), r.c_str());
    }
    if (!outages.empty() && !resumed.empty()) {
        const double outage_s = LogTime(outages.back()) - c.end_s;
        const double resumed_s = LogTime(resumed.back()) - c.restore_end_s;
        std::printf(
            "[ link fault ] mapper declared the outage %.2f s after the cut, resumed "
            "%.2f s after the restore\n",
            outage_s, resumed_s);
        RecordProperty("resumed_after_restore_ms",
                       std::to_string(static_cast<int>(resumed_s * 1e3)));
        EXPECT_GT(resumed_s, 0.0);
        EXPECT_LT(resumed_s, 10.0);
    }
    EXPECT_TRUE(resumed.empty() || resumed.back().find("NOT acknowledged") == std::string::npos);

    const nlohmann::json report = ReadJsonFile(out / "report.json");
    ASSERT_FALSE(report.is_discarded()) << mapper->Describe();
    const nlohmann::json& s = report["summary"];
    const std::string terminated = s["terminated"];
    EXPECT_TRUE(terminated == "no_unseen_edges" || terminated == "gain_below_threshold" ||
                terminated == "no_reachable_view" || terminated == "max_scans")
        << terminated;
    // Every scan the sensor served was registered, once, in order.
    const std::size_t served = LinesWith(sensor->Stdout(), "SCAN request=").size();
    const nlohmann::json& scans = report["scans"];
    EXPECT_EQ(scans.size(), served) << sensor->Describe();
    EXPECT_EQ(s["scans"].get<std::size_t>(), scans.size());
    std::size_t interrupted = 0;
    for (std::size_t i = 0; i < scans.size(); ++i) {
        EXPECT_EQ(scans[i]["index"].get<std::size_t>(), i);
        if (i > 0) {
            EXPECT_GT(scans[i]["stamp_start_s"].get<double>(),
                      scans[i - 1]["stamp_end_s"].get<double>() - 1e-9)
                << i;
        }
        const std::string reason = scans[i]["drive"]["reason"].is_string()
                                       ? scans[i]["drive"]["reason"].get<std::string>()
                                       : "";
        // The watchdog's abort (writer_lost) ended this route; the next scan was taken there.
        interrupted += scans[i]["drive"]["status"] == "aborted" &&
                       reason.find("liveliness of the goal's writer lost") != std::string::npos;
    }
    EXPECT_GE(interrupted, 1u) << "no drive in report.json ended by the watchdog";
    std::printf("[ link fault %s ]", Name(GetParam()).c_str());
    std::printf(" scans=%zu served=%zu terminated=%s\n", scans.size(), served, terminated.c_str());

    // Its own log folder: TestLogDir() would empty the hosts' logs.
    const RunEvaluation evaluation =
        EvaluateRun("small_room", out, out.parent_path() / "evaluate-logs");
    ASSERT_EQ(evaluation.status, 0) << evaluation.describe;
    const nlohmann::json& e = evaluation.json;
    ASSERT_FALSE(e.is_discarded()) << evaluation.describe;
    ASSERT_TRUE(e["coverage_area"].is_number()) << e.dump();
    std::printf("[ link fault %s ]", Name(GetParam()).c_str());
    std::printf(" coverage_area=%.3f collisions=%d\n", e["coverage_area"].get<double>(),
                e["collisions"].get<int>());
    EXPECT_GE(e["coverage_area"].get<double>(), 0.90) << e.dump();  // as the uncut run
    EXPECT_EQ(e["collisions"].get<int>(), 0) << e.dump();
    EXPECT_EQ(deployment.ServerProblem(), "");
}

// Multicast and the Discovery Server (whose data flowed again only ~1 s after a restore in 2 of
// 9 probe runs, section 8 of docs/deployment.md); unicast peers behave like multicast there.
INSTANTIATE_TEST_SUITE_P(Netns, NetnsLinkFault,
                         ::testing::Values(Discovery::kMulticast, Discovery::kDiscoveryServer),
                         [](const auto& info) { return Name(info.param); });

INSTANTIATE_TEST_SUITE_P(Netns, NetnsExploration,
                         ::testing::Values(Discovery::kMulticast, Discovery::kUnicast,
                                           Discovery::kDiscoveryServer),
                         [](const auto& info) { return Name(info.param); });

}  // namespace
}  // namespace ariadne::test
