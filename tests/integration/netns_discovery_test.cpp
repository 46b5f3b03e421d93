// Ariadne across three hosts: network namespaces robot, pc104 and offboard on a private LAN
// (support/Netns.hpp), once per discovery mode of docs/deployment.md: (a) multicast, (b) unicast
// initial peers and (c) a Discovery Server; for (b) and (c) the LAN drops multicast. Every
// process runs with the environment a host's systemd unit gives it. Root only (skips otherwise).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <thread>

#include "NetnsDeployment.hpp"
#include "SensorHarness.hpp"
#include "geometry/Angles.hpp"
#include "laser_sim/LaserSimulator.hpp"
#include "world/WorldLoader.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

double WallNow() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}

laser_sim::SimulatedScan Reference(const geometry::Pose2& truth, const geometry::Pose2& odom,
                                   std::uint64_t sequence, std::uint64_t seed) {
    const auto loaded = world::LoadWorldFile(SourceDir() / "deploy/worlds/small_room.yaml");
    EXPECT_TRUE(loaded.ok()) << loaded.ErrorText();
    laser_sim::LaserSimConfig config;
    config.seed = seed;
    auto sim = laser_sim::LaserSimulator::Create(*loaded.world, config);
    return sim.simulator->Simulate(truth, odom, sequence, 0.0);
}

/// Fields of every stdout line of `p` that starts with `tag`.
std::vector<std::map<std::string, std::string>> Lines(const Process& p, const std::string& tag) {
    std::vector<std::map<std::string, std::string>> out;
    std::istringstream in(p.Stdout());
    for (std::string line; std::getline(in, line);) {
        if (line.rfind(tag + " ", 0) == 0) out.push_back(ParseFields(line));
    }
    return out;
}

/// The probe's RESULT for a topic: everything expected arrived once, checked, nothing else.
void ExpectCompleteResult(Process& sub, const std::string& topic) {
    const auto exit = sub.WaitForExit(60s);
    ASSERT_TRUE(exit) << sub.Describe();
    EXPECT_EQ(*exit, 0) << sub.Describe();
    const auto results = Lines(sub, "RESULT");
    ASSERT_EQ(results.size(), 1u) << sub.Describe();
    const auto& r = results.front();
    EXPECT_EQ(r.at("topic"), topic);
    for (const char* key : {"missing", "duplicates", "unexpected", "mismatched", "rejected"}) {
        EXPECT_EQ(r.at(key), "0") << key << "\n" << sub.Describe();
    }
}

class NetnsDiscovery : public ::testing::TestWithParam<Discovery> {
  protected:
    void SetUp() override {
        ARIADNE_REQUIRE_NETNS();
        domain_ = std::make_unique<DomainLease>(CurrentTestName());
        deployment_ = std::make_unique<NetnsDeployment>(GetParam(), domain_->id());
    }
    void TearDown() override {
        if (deployment_) {
            EXPECT_EQ(deployment_->ServerProblem(), "");
        }
    }
    // Namespaces go after the processes in them (members are destroyed in reverse order).
    std::unique_ptr<DomainLease> domain_;
    std::unique_ptr<NetnsDeployment> deployment_;
};

// The real ariadne-sensor on the robot PC, started by the robot PC's launch script from an
// environment file (as its systemd unit does); this test process plays motor and mapper from
// the offboard namespace: a 181x256 scan request, the full scan back, bit for bit.
TEST_P(NetnsDiscovery, FullScanCrossesFromTheRobotToTheOffboardHost) {
    auto sensor = deployment_->StartLaunchScript(
        "robot", "robot-pc/ariadne-robot-pc.sh", "ARIADNE_SENSOR_ARGS",
        "--backend sim --world small_room --time-scale 0 --seed 9");
    ASSERT_TRUE(sensor->WaitForLine("READY", 60s)) << sensor->Describe();
    EXPECT_NE(sensor->Stdout().find("profile " + deployment_->profile() + " of"),
              std::string::npos)
        << sensor->Describe();

    ScopedNetns offboard(deployment_->lab().Namespace("offboard"));
    SensorTestSide side(*domain_, deployment_->profile(), deployment_->profiles_file().string());
    ASSERT_TRUE(side.WaitForSensor(true)) << sensor->Describe();
    const geometry::Pose2 truth{2.0, 2.5, geometry::DegToRad(30.0)};
    const geometry::Pose2 odom{2.04, 2.46, geometry::DegToRad(31.0)};
    side.PublishTruth(truth, 12.0);
    side.PublishOdometry(odom, 12.0);
    side.Request(7, 12.0);
    const auto statuses = side.StatusesUntilFinal(7, 60s);
    ASSERT_FALSE(statuses.empty()) << sensor->Describe();
    ASSERT_EQ(statuses.back().state(), idl::SCAN_COMPLETED) << statuses.back().reason();
    const auto scan = side.NextScan(30s);
    ASSERT_TRUE(scan) << sensor->Describe();
    EXPECT_EQ(scan->request_id, 7u);
    ASSERT_EQ(scan->scan.geometry.points_per_slice, 181);
    ASSERT_EQ(scan->scan.geometry.slices, 256);
    EXPECT_EQ(std::count(scan->scan.valid.begin(), scan->scan.valid.end(), 1), 181 * 256);
    const auto expected = Reference(truth, odom, 0, 9);
    EXPECT_EQ(scan->scan.range_m, expected.scan.range_m);
    EXPECT_EQ(scan->scan.reflectance, expected.scan.reflectance);
    EXPECT_TRUE(sensor->WaitForLine("SCAN request=7 sequence=0", 5s)) << sensor->Describe();
}

// Odometry pc104 -> offboard and goals offboard -> pc104 with the probe, every sample checked;
// meanwhile a probe on the machine's own network, same domain, multicast discovery, finds no one.
TEST_P(NetnsDiscovery, OdometryAndGoalsFlowBetweenPc104AndOffboardAndStayInside) {
    // Started first: it must not discover the lab's participants while they run. It uses the
    // host's multicast discovery on the same domain (in every mode: the unicast and server
    // addresses of the lab are not to be sent into the machine's real network).
    ProcessSpec outside_spec = deployment_->HostSpec(
        "outside-sub", "ariadne-dds-probe",
        {"sub", "--topic", "odometry,goal", "--expect", "1", "--match-timeout-ms", "6000"});
    outside_spec.env = {
        {"ARIADNE_DOMAIN_ID", std::to_string(domain_->id())},
        {"ARIADNE_DDS_PROFILE", "udp"},
        {"ARIADNE_DDS_PROFILES_FILE",
         (SourceDir() / "deploy" / "dds" / "ariadne_profiles.xml").string()}};
    Process outside(outside_spec);
    auto odom_sub = deployment_->Start("offboard", "odom-sub", "ariadne-dds-probe",
                                       {"sub", "--topic", "odometry", "--expect", "100",
                                        "--match-timeout-ms", "30000", "--timeout-ms", "30000"});
    auto goal_sub = deployment_->Start("pc104", "goal-sub", "ariadne-dds-probe",
                                       {"sub", "--topic", "goal", "--expect", "20",
                                        "--match-timeout-ms", "30000", "--timeout-ms", "30000"});
    auto odom_pub = deployment_->Start(
        "pc104", "odom-pub", "ariadne-dds-probe",
        {"pub", "--topic", "odometry", "--count", "100", "--rate-hz", "50", "--linger-ms", "3000",
         "--match-timeout-ms", "30000", "--timeout-ms", "30000"});
    auto goal_pub = deployment_->Start(
        "offboard", "goal-pub", "ariadne-dds-probe",
        {"pub", "--topic", "goal", "--count", "20", "--rate-hz", "10", "--linger-ms", "3000",
         "--match-timeout-ms", "30000", "--timeout-ms", "30000"});
    ExpectCompleteResult(*odom_sub, "ariadne/odometry");
    ExpectCompleteResult(*goal_sub, "ariadne/motion_goal");
    for (auto* pub : {odom_pub.get(), goal_pub.get()}) {
        const auto exit = pub->WaitForExit(30s);
        ASSERT_TRUE(exit) << pub->Describe();
        EXPECT_EQ(*exit, 0) << pub->Describe();
    }
    const auto outside_exit = outside.WaitForExit(30s);
    ASSERT_TRUE(outside_exit) << outside.Describe();
    EXPECT_EQ(*outside_exit, 1) << "a participant of the lab was discovered from the host's "
                                   "own network:\n"
                                << outside.Describe();
    EXPECT_THAT(outside.Stdout(), HasSubstr("ERROR sub: discovery did not complete"));
}

struct LivelinessTimes {
    double lost_s = -1.0, regained_s = -1.0;  ///< after the cut / after the restore
};

/// Wall times [start, end] of the `ip` commands that cut and restored the link.
struct LinkEvents {
    double cut_start_s, cut_end_s, restore_start_s, restore_end_s;
};

/// The first liveliness loss after the cut began and the first regain after the restore began,
/// timed from the end of each command (when the link was surely down / up).
LivelinessTimes Liveliness(const Process& sub, const LinkEvents& e) {
    LivelinessTimes t;
    for (const auto& f : Lines(sub, "LIVELINESS")) {
        const double wall = std::stod(f.at("wall"));
        if (f.at("alive") == "0" && t.lost_s < 0.0 && wall >= e.cut_start_s)
            t.lost_s = wall - e.cut_end_s;
        if (f.at("alive") == "1" && t.regained_s < 0.0 && wall >= e.restore_start_s)
            t.regained_s = wall - e.restore_end_s;
    }
    return t;
}

// While goals (offboard -> pc104) and odometry (pc104 -> offboard) flow, the offboard link is
// cut for 2 s. The motor's goal reader must report the goal writer's liveliness lost within
// the 150 ms lease (the robot stops: the 200 ms watchdog), regain it once the link is back, and
// both RELIABLE streams must end complete: no sample lost, none twice. The rates keep each
// stream's writer history (goals: 10, odometry: 100) larger than what the cut piles up until
// the data flows again (with the Discovery Server that was up to ~1 s after the restore: at
// 4 goals/s, 4 of 28 goals were overwritten once); the real mapper sends one goal at a time.
TEST_P(NetnsDiscovery, OffboardLinkCutFor2sLosesLivelinessThenResumesWithoutLoss) {
    auto goal_sub = deployment_->Start("pc104", "goal-sub", "ariadne-dds-probe",
                                       {"sub", "--topic", "goal", "--expect", "14",
                                        "--match-timeout-ms", "30000", "--timeout-ms", "40000"});
    auto odom_sub = deployment_->Start("offboard", "odom-sub", "ariadne-dds-probe",
                                       {"sub", "--topic", "odometry", "--expect", "175",
                                        "--match-timeout-ms", "30000", "--timeout-ms", "40000"});
    auto goal_pub = deployment_->Start(
        "offboard", "goal-pub", "ariadne-dds-probe",
        {"pub", "--topic", "goal", "--count", "14", "--rate-hz", "2", "--linger-ms", "2000",
         "--match-timeout-ms", "30000", "--timeout-ms", "30000"});
    auto odom_pub = deployment_->Start(
        "pc104", "odom-pub", "ariadne-dds-probe",
        {"pub", "--topic", "odometry", "--count", "175", "--rate-hz", "25", "--linger-ms", "2000",
         "--match-timeout-ms", "30000", "--timeout-ms", "30000"});
    for (auto* p : {goal_sub.get(), odom_sub.get(), goal_pub.get(), odom_pub.get()}) {
        ASSERT_TRUE(p->WaitForLine("MATCHED", 40s)) << p->Describe();
    }
    // Both streams run (the goal reader saw its writer alive) before the cut.
    std::this_thread::sleep_for(1500ms);
    ASSERT_FALSE(Lines(*goal_sub, "LIVELINESS").empty()) << goal_sub->Describe();

    // The link is down somewhere between the start and the end of the `ip` command (a fork of
    // a shell and of ip: tens of ms on the loaded test machine); the lease is timed from the end.
    LinkEvents e{};
    e.cut_start_s = WallNow();
    deployment_->lab().Cut("offboard");
    e.cut_end_s = WallNow();
    std::this_thread::sleep_for(2s);
    e.restore_start_s = WallNow();
    deployment_->lab().Restore("offboard");
    e.restore_end_s = WallNow();

    ExpectCompleteResult(*goal_sub, "ariadne/motion_goal");
    ExpectCompleteResult(*odom_sub, "ariadne/odometry");
    const LivelinessTimes t = Liveliness(*goal_sub, e);
    RecordProperty("liveliness_lost_ms", std::to_string(static_cast<int>(t.lost_s * 1e3)));
    RecordProperty("liveliness_regained_ms", std::to_string(static_cast<int>(t.regained_s * 1e3)));
    std::printf("[ %s ] liveliness lost %.0f ms after the cut (ip took %.0f ms), regained %.0f ms "
                "after the restore\n",
                Name(GetParam()).c_str(), t.lost_s * 1e3, (e.cut_end_s - e.cut_start_s) * 1e3,
                t.regained_s * 1e3);
    ASSERT_GE(t.lost_s, 0.0) << "liveliness was never lost\n" << goal_sub->Describe();
    EXPECT_LT(t.lost_s, 0.2) << "liveliness lost too late for the 200 ms stop";
    ASSERT_GE(t.regained_s, 0.0) << "liveliness was never regained\n" << goal_sub->Describe();
    EXPECT_LT(t.regained_s, 5.0);
}

INSTANTIATE_TEST_SUITE_P(Netns, NetnsDiscovery,
                         ::testing::Values(Discovery::kMulticast, Discovery::kUnicast,
                                           Discovery::kDiscoveryServer),
                         [](const auto& info) { return Name(info.param); });

}  // namespace
}  // namespace ariadne::test
