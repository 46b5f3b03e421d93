// The `ariadne` command line as a user meets it: help, version, clear errors, exit codes.
#include <chrono>

#include <gtest/gtest.h>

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
    Process p(ProcessSpec{"ariadne", BinaryDir() / "bin" / "ariadne", std::move(args), {}, TestLogDir()});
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

TEST(Cli, ExploreSaysItIsNotAvailableYet) {
    const Outcome o = Ariadne({"explore", "--world", "castle_hall"});
    EXPECT_EQ(o.status, 69);
    EXPECT_NE(o.err.find("not yet available"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("issue 9"), std::string::npos) << o.err;
}

TEST(Cli, ErrorsAreClearAndNonZero) {
    Outcome o = Ariadne({});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("subcommand is required"), std::string::npos) << o.err;
    o = Ariadne({"fly"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("unknown subcommand 'fly' (available: explore)"), std::string::npos) << o.err;
    o = Ariadne({"--bogus", "explore"});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("--bogus"), std::string::npos) << o.err;
    o = Ariadne({"--domain", "233", "explore"});
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("not in range"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace ariadne::test
