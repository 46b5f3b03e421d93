// The process harness itself: output capture, waits, exit codes, teardown of the whole group.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <optional>
#include <thread>

#include "support/Process.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;

ProcessSpec Shell(const std::string& name, const std::string& script) {
    return {name, "/bin/sh", {"-c", script}, {{"ARIADNE_HARNESS_TEST", "42"}}, TestLogDir()};
}

bool Alive(pid_t pid) { return ::kill(pid, 0) == 0; }

TEST(ProcessHarness, CapturesOutputEnvironmentAndExitStatus) {
    Process p(Shell("sh", "echo ready value=$ARIADNE_HARNESS_TEST; echo oops >&2; exit 3"));
    const auto line = p.WaitForLine("ready", 10s);
    ASSERT_TRUE(line) << p.Describe();
    EXPECT_EQ(*line, "ready value=42");
    EXPECT_EQ(p.WaitForExit(10s), 3);
    EXPECT_EQ(p.Stderr(), "oops\n");
    EXPECT_NE(p.Describe().find("exited with status 3"), std::string::npos);
    EXPECT_FALSE(p.WaitForLine("never printed", 100ms)) << "an exited process cannot print more";
}

TEST(ProcessHarness, DestructorEndsTheWholeProcessGroup) {
    pid_t child = 0, grandchild = 0;
    {
        // The shell ignores SIGTERM, so the destructor must escalate to SIGKILL.
        Process p(Shell("tree", "trap '' TERM; sleep 60 & echo grandchild=$!; wait"));
        const auto line = p.WaitForLine("grandchild=", 10s);
        ASSERT_TRUE(line) << p.Describe();
        grandchild = std::stoi(ParseFields(*line)["grandchild"]);
        child = p.pid();
        EXPECT_TRUE(Alive(child));
        EXPECT_TRUE(Alive(grandchild));
    }
    // The grandchild was reparented to init, which reaps it; give it a moment.
    for (int i = 0; i < 200 && Alive(grandchild); ++i) std::this_thread::sleep_for(10ms);
    EXPECT_FALSE(Alive(child));
    EXPECT_FALSE(Alive(grandchild));
}

TEST(ProcessHarness, KillReportsTheSignal) {
    Process p(Shell("sleeper", "echo up; sleep 60"));
    ASSERT_TRUE(p.WaitForLine("up", 10s));
    p.Kill();
    EXPECT_EQ(p.WaitForExit(1s), 128 + SIGKILL);
    EXPECT_FALSE(p.Running());
}

TEST(ProcessHarness, ParseFieldsReadsPlainAndQuotedValues) {
    auto f =
        ParseFields("RESULT topic=ariadne/scan received=4 first_error=\"a b=c\" last=\"\" x=1");
    EXPECT_EQ(f["topic"], "ariadne/scan");
    EXPECT_EQ(f["received"], "4");
    EXPECT_EQ(f["first_error"], "a b=c");
    EXPECT_EQ(f["last"], "");
    EXPECT_EQ(f["x"], "1");
    EXPECT_EQ(f.count("RESULT"), 0u);
}

TEST(ProcessHarness, DomainLeasesAreExclusive) {
    std::optional<DomainLease> a;
    a.emplace("same-name");
    DomainLease b("same-name");
    EXPECT_NE(a->id(), b.id());
    for (int id : {a->id(), b.id()}) {
        EXPECT_GE(id, 100);
        EXPECT_LE(id, 232);
    }
    const int released = a->id();
    a.reset();
    a.emplace("same-name");
    EXPECT_EQ(a->id(), released) << "a released id is free again";
}

}  // namespace
}  // namespace ariadne::test
