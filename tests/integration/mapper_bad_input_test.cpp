// ariadne-mapper refuses bad input with a clear message and a non-zero exit, and never hangs
// when the components it needs do not come up.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "RunFiles.hpp"
#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;

struct Outcome {
    std::optional<int> status;
    std::string err;
};

Outcome Mapper(std::vector<std::string> args, const std::filesystem::path& logs,
               std::chrono::seconds timeout = 30s) {
    Process p(ProcessSpec{"mapper", BinaryDir() / "bin" / "ariadne-mapper", std::move(args), {}, logs});
    Outcome o;
    o.status = p.WaitForExit(timeout);
    o.err = p.Stderr();
    return o;
}

TEST(MapperBadInput, RefusesBadFlagsAndAnUnwritableOutputFolder) {
    const auto logs = TestLogDir();
    Outcome o = Mapper({"--out", "/proc/ariadne-cannot-write"}, logs);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("--out: output folder /proc/ariadne-cannot-write"), std::string::npos) << o.err;
    o = Mapper({"--bogus"}, logs);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("--bogus"), std::string::npos) << o.err;
    o = Mapper({"--resolution", "100x100"}, logs);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("--resolution: '100x100'"), std::string::npos) << o.err;
    o = Mapper({"--slices", "0.5,abc"}, logs);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("--slices"), std::string::npos) << o.err;
    o = Mapper({"--reconnect-timeout-s", "0"}, logs);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("reconnect timeout must be > 0 s"), std::string::npos) << o.err;
    o = Mapper({"--planner", "greedy"}, logs);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("--planner"), std::string::npos) << o.err;
    o = Mapper({"--domain", "233"}, logs);
    EXPECT_NE(o.status, 0);
    EXPECT_NE(o.err.find("not in range"), std::string::npos) << o.err;
}

TEST(MapperBadInput, ComponentsThatDoNotComeUpAreNamedWithTheirTopics) {
    DomainLease domain(CurrentTestName());
    const auto logs = TestLogDir();
    const auto out = TestDataDir("run", false);
    const auto t0 = std::chrono::steady_clock::now();
    const Outcome o = Mapper({"--out", out.string(), "--startup-timeout-s", "2", "--domain",
                              std::to_string(domain.id())},
                             logs);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, 20s);  // no hang
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.err.find("startup_failed: components did not come up within 2 s"),
              std::string::npos)
        << o.err;
    EXPECT_NE(o.err.find("ariadne-sensor on ariadne/scan_request"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("ariadne-motor on ariadne/motion_goal"), std::string::npos) << o.err;
    // Even then the run's folder holds a report saying why it ended.
    const nlohmann::json report = ReadJsonFile(out / "report.json");
    ASSERT_FALSE(report.is_discarded());
    EXPECT_EQ(report["summary"]["terminated"].get<std::string>().rfind("startup_failed", 0), 0u);
    EXPECT_EQ(report["summary"]["scans"], 0);
}

}  // namespace
}  // namespace ariadne::test
