// Bad input to a DDS executable: a clear message on stderr and a non-zero exit, never a crash
// or a silent default.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "ProbeRun.hpp"

namespace ariadne::test {
namespace {

using namespace std::chrono_literals;

struct Outcome {
    int status;
    std::string err;
    std::string out;
};

Outcome RunProbe(std::vector<std::string> args,
                 std::vector<std::pair<std::string, std::string>> env = {}) {
    const auto logs = TestLogDir();
    Process p(ProcessSpec{"probe", BinaryDir() / "bin" / "ariadne-dds-probe", std::move(args),
                          std::move(env), logs});
    const auto status = p.WaitForExit(20s);
    EXPECT_TRUE(status) << p.Describe();
    return {status.value_or(-1), p.Stderr(), p.Stdout()};
}

TEST(DdsBadInput, MalformedXmlProfileNamesFileAndLine) {
    const auto file = TestLogDir().parent_path() / "broken_profiles.xml";
    std::ofstream(file) << "<?xml version=\"1.0\"?>\n<dds>\n  <profiles>\n    <participant "
                           "profile_name=\"default\">\n  </profiles>\n</dds>\n";
    const Outcome o = RunProbe({"sub", "--domain", "120", "--dds-profiles-file", file.string()});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find(file.string() + ":"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("malformed XML"), std::string::npos) << o.err;
}

TEST(DdsBadInput, XmlThatFastDdsRejectsIsReported) {
    const auto file = TestLogDir().parent_path() / "bad_element_profiles.xml";
    std::ofstream(file)
        << "<?xml version=\"1.0\"?>\n<dds xmlns=\"http://www.eprosima.com/XMLSchemas/"
           "fastRTPS_Profiles\">\n<profiles>\n<participant profile_name=\"default\">\n<rtps>"
           "<no_such_element>1</no_such_element></rtps>\n</participant>\n</profiles>\n</dds>\n";
    const Outcome o = RunProbe({"sub", "--domain", "120", "--dds-profiles-file", file.string()});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("rejected by Fast DDS's XML parser: XMLPARSER: Invalid element"),
              std::string::npos)
        << o.err;
    EXPECT_NE(o.err.find("no_such_element"), std::string::npos) << "names the element: " << o.err;
}

TEST(DdsBadInput, MissingProfilesFileAndUnknownProfile) {
    Outcome o = RunProbe({"sub", "--dds-profiles-file", "/nonexistent/profiles.xml"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("/nonexistent/profiles.xml does not exist"), std::string::npos) << o.err;

    o = RunProbe({"sub", "--domain", "121", "--dds-profile", "no_such_profile"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.err.find("no DDS participant profile 'no_such_profile'"), std::string::npos)
        << o.err;
    EXPECT_NE(o.err.find("default, udp"), std::string::npos) << "lists what exists: " << o.err;
}

TEST(DdsBadInput, OutOfRangeDomainIdByFlagAndByEnvironment) {
    for (const char* id : {"233", "-1", "1000"}) {
        const Outcome o = RunProbe({"sub", "--domain", id});
        EXPECT_EQ(o.status, 2) << id;
        EXPECT_NE((o.err + o.out).find("--domain"), std::string::npos) << o.err << o.out;
        EXPECT_NE((o.err + o.out).find("232"), std::string::npos) << o.err << o.out;
    }
    const Outcome env = RunProbe({"sub"}, {{"ARIADNE_DOMAIN_ID", "233"}});
    EXPECT_EQ(env.status, 2);
    EXPECT_NE((env.err + env.out).find("232"), std::string::npos) << env.err << env.out;
    const Outcome junk = RunProbe({"sub"}, {{"ARIADNE_DOMAIN_ID", "seven"}});
    EXPECT_EQ(junk.status, 2);
}

TEST(DdsBadInput, UnknownFlagAndSubcommand) {
    Outcome o = RunProbe({"sub", "--no-such-flag"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE((o.err + o.out).find("--no-such-flag"), std::string::npos) << o.err << o.out;
    o = RunProbe({"fly"});
    EXPECT_EQ(o.status, 2);
    o = RunProbe({"pub", "--topic", "lidar"});
    EXPECT_EQ(o.status, 2);
    EXPECT_NE((o.err + o.out).find("lidar"), std::string::npos) << o.err << o.out;
}

}  // namespace
}  // namespace ariadne::test
