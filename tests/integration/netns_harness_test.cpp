// The netns harness itself (support/Netns.hpp): what it makes, that it removes everything, that
// it sweeps what a killed run left, and that "no multicast" really stops multicast discovery
// (the unicast and Discovery Server tests rely on it). Root only (skips otherwise).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include "NetnsDeployment.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;

std::string NamespaceList() {
    std::string out;
    FILE* pipe = ::popen("ip netns list 2>&1", "r");
    char buffer[256];
    while (pipe != nullptr && std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
    if (pipe != nullptr) ::pclose(pipe);
    return out;
}

TEST(NetnsHarness, MakesHostsOnOneSubnetAndRemovesEverything) {
    ARIADNE_REQUIRE_NETNS();
    std::vector<std::string> names;
    {
        NetnsLab lab;
        for (const auto& host : lab.hosts()) names.push_back(lab.Namespace(host));
        const std::string list = NamespaceList();
        for (const auto& n : names) EXPECT_NE(list.find(n), std::string::npos) << n;
        EXPECT_EQ(lab.Address("offboard").substr(0, 6), "10.77.");
        // Every host reaches the others through the bridge and nothing else: no default route.
        Process route(lab.In("robot", ProcessSpec{"route", "/usr/sbin/ip", {"route"}, {},
                                                  TestLogDir()}));
        ASSERT_EQ(route.WaitForExit(10s), 0) << route.Describe();
        EXPECT_EQ(route.Stdout().find("default"), std::string::npos) << route.Stdout();
        EXPECT_NE(route.Stdout().find("dev eth0"), std::string::npos) << route.Stdout();
    }
    const std::string list = NamespaceList();
    for (const auto& n : names) EXPECT_EQ(list.find(n), std::string::npos) << n << " left behind";
}

TEST(NetnsHarness, SweepsTheNamespacesOfADeadRunOnly) {
    ARIADNE_REQUIRE_NETNS();
    // A pid that is surely dead: a child we reaped.
    const pid_t dead = ::fork();
    if (dead == 0) ::_exit(0);
    ASSERT_GT(dead, 0);
    ::waitpid(dead, nullptr, 0);
    const std::string stale = "ariadne-t" + std::to_string(dead) + "-1-robot";
    const std::string alive = "ariadne-t" + std::to_string(::getpid()) + "-99-robot";
    Ip({"netns", "add", stale});
    Ip({"netns", "add", alive});
    EXPECT_GE(SweepStaleNamespaces(), 1);
    const std::string list = NamespaceList();
    EXPECT_EQ(list.find(stale), std::string::npos) << "stale namespace not swept";
    EXPECT_NE(list.find(alive), std::string::npos) << "a live run's namespace was swept";
    Ip({"netns", "del", alive});
}

TEST(NetnsHarness, RemovesItsNamespacesWhenTheTestProcessIsTerminated) {
    ARIADNE_REQUIRE_NETNS();
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    if (child == 0) {  // a test process that makes a lab and is then killed by SIGTERM
        ::close(ready[0]);
        NetnsLab lab;
        const char ok = 1;
        (void)!::write(ready[1], &ok, 1);
        ::pause();
        ::_exit(0);
    }
    ::close(ready[1]);
    char ok = 0;
    ASSERT_EQ(::read(ready[0], &ok, 1), 1) << "the child could not make its lab";
    ::close(ready[0]);
    const std::string prefix = "ariadne-t" + std::to_string(child) + "-";
    EXPECT_NE(NamespaceList().find(prefix), std::string::npos);
    ::kill(child, SIGTERM);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
    EXPECT_EQ(NamespaceList().find(prefix), std::string::npos) << NamespaceList();
}

// The negative control of the unicast / Discovery Server tests: with multicast off, two
// multicast-discovery probes on pc104 and offboard must NOT find each other.
TEST(NetnsHarness, WithoutMulticastMulticastDiscoveryFails) {
    ARIADNE_REQUIRE_NETNS();
    DomainLease domain(CurrentTestName());
    NetnsDeployment deployment(Discovery::kMulticast, domain.id());
    deployment.lab().SetMulticast(false);
    auto sub = deployment.Start("offboard", "sub", "ariadne-dds-probe",
                                {"sub", "--topic", "odometry", "--expect", "1",
                                 "--match-timeout-ms", "5000"});
    auto pub = deployment.Start("pc104", "pub", "ariadne-dds-probe",
                                {"pub", "--topic", "odometry", "--count", "1",
                                 "--match-timeout-ms", "5000"});
    EXPECT_EQ(sub->WaitForExit(30s), 1) << sub->Describe();
    EXPECT_EQ(pub->WaitForExit(30s), 1) << pub->Describe();
    EXPECT_NE(sub->Stdout().find("ERROR sub: discovery did not complete"), std::string::npos)
        << sub->Describe();
}

}  // namespace
}  // namespace ariadne::test
