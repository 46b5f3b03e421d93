// The `ariadne` command line as a user meets it: help, version, clear errors, exit codes.
#include <gtest/gtest.h>

#include <chrono>

#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {
namespace {

struct Outcome {
    int status;
    std::string out;
    std::string err;
};

Outcome Ariadne(std::vector<std::string> args) {
    Process p(
        ProcessSpec{"ariadne", BinaryDir() / "bin" / "ariadne", std::move(args), {}, TestLogDir()});
    const auto status = p.WaitForExit(std::chrono::seconds(20));
    EXPECT_TRUE(status) << p.Describe();
    return {status.value_or(-1), p.Stdout(), p.Stderr()};
}

TEST(Cli, HelpListsSubcommandsAndDdsOptions) {
    const Outcome o = Ariadne({"--help"});
    EXPECT_EQ(o.status, 0);
    EXPECT_NE(o.out.find("explore"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("--domain"), std::string::npos) << o.out;
    EXPECT_NE(o.out.find("ARIADNE_DOMAIN_ID"), std::string::npos) << o.out;
    const Outcome sub = Ariadne({"explore", "--help"});
    EXPECT_EQ(sub.status, 0);
    EXPECT_NE(sub.out.find("Usage: ariadne explore"), std::string::npos) << sub.out;
}

TEST(Cli, VersionIsTheProjectVersion) {
    const Outcome o = Ariadne({"--version"});
    EXPECT_EQ(o.status, 0);
    EXPECT_EQ(o.out, "ariadne " ARIADNE_TEST_VERSION "\n");
}

TEST(Cli, ExploreRefusesBadInputClearly) {
    Outcome o = Ariadne({"explore", "--world", "no_such_world", "--out", "/tmp/ariadne-cli-x"});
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
    Outcome o = Ariadne({});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("subcommand is required"), std::string::npos) << o.err;
    o = Ariadne({"fly"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("unknown subcommand 'fly' (available: "), std::string::npos) << o.err;
    for (const char* sub : {"explore", "register", "scan"}) {
        EXPECT_NE(o.err.find(sub, o.err.find("available:")), std::string::npos) << sub << o.err;
    }
    o = Ariadne({"--bogus", "explore"});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("--bogus"), std::string::npos) << o.err;
    o = Ariadne({"--domain", "233", "explore"});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("not in range"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace ariadne::test
