// The whole mission across three hosts: ariadne-sensor in `robot`, ariadne-motor in `pc104`,
// ariadne-mapper in `offboard` (network namespaces, support/Netns.hpp), small_room at 181x128,
// once per discovery mode, then `ariadne evaluate` of the run against the world.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "NetnsDeployment.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;

class NetnsExploration : public ::testing::TestWithParam<Discovery> {};

TEST_P(NetnsExploration, SmallRoomIsExploredWithEachComponentOnItsOwnHost) {
    const auto bin = BinaryDir() / "bin";
    if (!std::filesystem::exists(bin / "ariadne-mapper")) GTEST_SKIP() << "ariadne-mapper not built yet";
    if (!std::filesystem::exists(bin / "ariadne-motor")) GTEST_SKIP() << "ariadne-motor not built yet";
    ARIADNE_REQUIRE_NETNS();
    DomainLease domain(CurrentTestName());
    NetnsDeployment deployment(GetParam(), domain.id());
    const auto out = BinaryDir() / "test-data" / CurrentTestName() / "run";
    std::filesystem::remove_all(out);

    auto sensor = deployment.Start("robot", "sensor", "ariadne-sensor",
                                   {"--backend", "sim", "--world", "small_room", "--time-scale", "0"});
    auto motor = deployment.Start("pc104", "motor", "ariadne-motor",
                                  {"--backend", "sim", "--world", "small_room", "--time-scale", "0"});
    auto mapper = deployment.Start(
        "offboard", "mapper", "ariadne-mapper",
        {"--out", out.string(), "--resolution", "181x128", "--world-name", "small_room",
         "--max-scans", "15", "--startup-timeout-s", "60"});
    const auto status = mapper->WaitForExit(240s);
    ASSERT_TRUE(status) << mapper->Describe();
    ASSERT_EQ(*status, 0) << mapper->Describe() << sensor->Describe() << motor->Describe();
    EXPECT_NE(mapper->Stdout().find("done scans="), std::string::npos) << mapper->Describe();

    std::ifstream in(out / "report.json");
    const nlohmann::json report = nlohmann::json::parse(in, nullptr, false);
    ASSERT_FALSE(report.is_discarded()) << mapper->Describe();
    const nlohmann::json& s = report["summary"];
    ASSERT_GE(s["scans"].get<std::size_t>(), 2u) << s.dump();
    EXPECT_EQ(s["collisions"].get<int>(), 0) << s.dump();
    // The mapper never reads the world: the run is measured against it afterwards, as
    // `ariadne explore` does at its end, by `ariadne evaluate` on the written folder. The
    // standard of the loopback run of the same mission (MissionLoopback, docs/mission.md).
    Process evaluate(ProcessSpec{"evaluate",
                                 bin / "ariadne",
                                 {"evaluate", "--world", "small_room", "--run", out.string()},
                                 {},
                                 TestLogDir()});
    ASSERT_EQ(evaluate.WaitForExit(120s), 0) << evaluate.Describe();
    const nlohmann::json e = nlohmann::json::parse(evaluate.Stdout(), nullptr, false);
    ASSERT_FALSE(e.is_discarded()) << evaluate.Describe();
    ASSERT_TRUE(e["coverage_area"].is_number()) << e.dump();
    EXPECT_GE(e["coverage_area"].get<double>(), 0.90) << e.dump();
    EXPECT_EQ(e["collisions"].get<int>(), 0) << e.dump();
    for (std::size_t i = 0; i < report["scans"].size(); ++i) {
        EXPECT_TRUE(report["scans"][i]["true_pose"].is_object()) << i;  // truth crossed pc104->robot
    }
}

INSTANTIATE_TEST_SUITE_P(Netns, NetnsExploration,
                         ::testing::Values(Discovery::kMulticast, Discovery::kUnicast,
                                           Discovery::kDiscoveryServer),
                         [](const auto& info) { return Name(info.param); });

}  // namespace
}  // namespace ariadne::test
