// Two real processes exchange checked samples over the real topics and QoS profiles:
// every value is compared against what the sender generated, every sample is counted.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <string>

#include "ProbeRun.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;

struct Pair {
    std::unique_ptr<Process> sub;
    std::unique_ptr<Process> pub;
    std::string Describe() const {
        return (sub ? sub->Describe() : "") + (pub ? pub->Describe() : "");
    }
};

// Starts the subscriber, then the publisher held back by --go-signal; lets it go only when
// BOTH sides report the match (a writer may match before its reader does).
Pair StartMatched(const DomainLease& domain, std::vector<std::string> sub_args,
                  std::vector<std::string> pub_args) {
    const auto logs = TestLogDir();
    Pair p;
    sub_args.insert(sub_args.begin(), "sub");
    pub_args.insert(pub_args.begin(), "pub");
    pub_args.push_back("--go-signal");
    p.sub = std::make_unique<Process>(ProbeSpec("sub", sub_args, domain, logs));
    p.pub = std::make_unique<Process>(ProbeSpec("pub", pub_args, domain, logs));
    EXPECT_TRUE(p.sub->WaitForLine("MATCHED", 15s)) << p.Describe();
    EXPECT_TRUE(p.pub->WaitForLine("MATCHED", 15s)) << p.Describe();
    p.pub->Signal(SIGUSR1);
    return p;
}

void ExpectAllArrived(Pair& p, const std::string& topic, const std::string& expected) {
    const auto line = p.sub->WaitForLine("RESULT topic=" + topic, 25s);
    ASSERT_TRUE(line) << p.Describe();
    auto f = ParseFields(*line);
    EXPECT_EQ(f["received"], expected) << *line << p.Describe();
    EXPECT_EQ(f["missing"], "0") << *line;
    EXPECT_EQ(f["mismatched"], "0") << *line;
    EXPECT_EQ(f["duplicates"], "0") << *line;
    EXPECT_EQ(f["unexpected"], "0") << *line;
    EXPECT_EQ(f["dds_lost"], "0") << *line;
}

void ScansOdometryAndGoalsCrossIntact(const std::string& profile) {
    DomainLease domain(CurrentTestName());
    const std::vector<std::string> common{
        "--topic", "scan,odometry,goal", "--points", "721", "--slices",
        "256",     "--dds-profile",      profile};
    // Odometry at twice the motor's 50 Hz, goals far faster than a mission sends them (one per
    // planning round); both stay within what their KEEP_LAST depth absorbs (docs/interfaces.md).
    const std::string counts = "scan=4,odometry=200,goal=20";
    auto sub_args = common;
    sub_args.insert(sub_args.end(), {"--expect", counts});
    auto pub_args = common;
    pub_args.insert(pub_args.end(),
                    {"--count", counts, "--rate-hz", "scan=5,odometry=100,goal=10"});
    Pair p = StartMatched(domain, sub_args, pub_args);
    ExpectAllArrived(p, "ariadne/scan", "4");
    ExpectAllArrived(p, "ariadne/odometry", "200");
    ExpectAllArrived(p, "ariadne/motion_goal", "20");
    EXPECT_EQ(p.sub->WaitForExit(10s), 0) << p.Describe();
    EXPECT_EQ(p.pub->WaitForExit(10s), 0) << p.Describe();
    const auto sent = p.pub->WaitForLine("SENT topic=ariadne/scan", 1s);
    ASSERT_TRUE(sent);
    EXPECT_EQ(ParseFields(*sent)["bytes"], "1663424") << "a 721x256 scan is about 1.7 MB";
}

TEST(DdsLoopback, ScansOdometryAndGoalsCrossIntactOverSharedMemory) {
    ScansOdometryAndGoalsCrossIntact("default");
}

TEST(DdsLoopback, ScansOdometryAndGoalsCrossIntactOverUdpOnly) {
    ScansOdometryAndGoalsCrossIntact("udp");
}

TEST(DdsLoopback, MalformedSamplesAreRejectedCountedAndTheReaderKeepsRunning) {
    DomainLease domain(CurrentTestName());
    // The probe sends a malformed sample after each of the first good ones (grid sizes that
    // disagree, NaN in a valid cell; NaN poses for odometry and goals) and more good ones after.
    const std::vector<std::string> common{"--topic", "scan,odometry,goal", "--points",
                                          "181",     "--slices",           "128"};
    auto sub_args = common;
    sub_args.insert(sub_args.end(), {"--expect", "5", "--expect-rejected", "2"});
    auto pub_args = common;
    pub_args.insert(pub_args.end(), {"--count", "5", "--rate-hz", "50", "--malformed", "size,nan"});
    Pair p = StartMatched(domain, sub_args, pub_args);
    for (const std::string topic : {"ariadne/scan", "ariadne/odometry", "ariadne/motion_goal"}) {
        const auto line = p.sub->WaitForLine("RESULT topic=" + topic, 25s);
        ASSERT_TRUE(line) << p.Describe();
        auto f = ParseFields(*line);
        EXPECT_EQ(f["received"], "5") << *line;  // the good samples after the bad ones arrived
        EXPECT_EQ(f["rejected"], "2") << *line;
        EXPECT_EQ(f["unexpected"], "0") << *line << " (a malformed sample was accepted)";
    }
    auto scan = ParseFields(*p.sub->WaitForLine("RESULT topic=ariadne/scan", 1s));
    EXPECT_NE(scan["last_rejection"].find("non-finite"), std::string::npos)
        << scan["last_rejection"];
    // The rejection is logged once, the second one only counted.
    const std::string out = p.sub->Stderr();  // the probe logs to stderr
    EXPECT_NE(out.find("values for a 128 x 181 grid"), std::string::npos) << p.Describe();
    EXPECT_EQ(p.sub->WaitForExit(10s), 0) << p.Describe();
}

TEST(DdsLoopback, LateReaderGetsTheLatestScansFromTransientLocalHistory) {
    DomainLease domain(CurrentTestName());
    const auto logs = TestLogDir();
    Process pub(
        ProbeSpec("pub",
                  {"pub", "--topic", "scan", "--points", "181", "--slices", "128", "--count", "3",
                   "--rate-hz", "0", "--readers", "0", "--linger-ms", "20000"},
                  domain, logs));
    ASSERT_TRUE(pub.WaitForLine("LINGER", 15s)) << pub.Describe();
    Process sub(ProbeSpec(
        "sub", {"sub", "--topic", "scan", "--points", "181", "--slices", "128", "--expect", "3"},
        domain, logs));
    const auto line = sub.WaitForLine("RESULT", 20s);
    ASSERT_TRUE(line) << sub.Describe() << pub.Describe();
    EXPECT_EQ(ParseFields(*line)["received"], "3") << *line;
    EXPECT_EQ(ParseFields(*line)["mismatched"], "0") << *line;
}

TEST(DdsLoopback, ReaderSeesGoalWriterLivelinessLostWhenItsProcessIsKilled) {
    DomainLease domain(CurrentTestName());
    const auto logs = TestLogDir();
    Process sub(
        ProbeSpec("sub", {"sub", "--topic", "goal", "--expect", "1000000", "--timeout-ms", "20000"},
                  domain, logs));
    Process pub(ProbeSpec("pub", {"pub", "--topic", "goal", "--count", "1000000", "--rate-hz", "5"},
                          domain, logs));
    ASSERT_TRUE(sub.WaitForLine("LIVELINESS topic=ariadne/motion_goal alive=1", 15s))
        << sub.Describe() << pub.Describe();
    pub.Kill();
    const auto killed_at =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    const auto line = sub.WaitForLine("LIVELINESS topic=ariadne/motion_goal alive=0", 5s);
    ASSERT_TRUE(line) << sub.Describe();
    const double detected_at = std::stod(ParseFields(*line)["wall"]);
    const double delay_ms = (detected_at - killed_at) * 1e3;
    std::printf("liveliness lost reported %.1f ms after SIGKILL (lease 150 ms)\n", delay_ms);
    // Loose bound: the 150 ms lease plus scheduling on a loaded 2-core machine.
    EXPECT_LT(delay_ms, 1000.0) << *line;
}

}  // namespace
}  // namespace ariadne::test
