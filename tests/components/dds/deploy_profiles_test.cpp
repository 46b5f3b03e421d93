// The deployment's participant profiles (docs/deployment.md): (a) multicast discovery, the
// committed ariadne_profiles.xml; (b) unicast initial peers and (c) Discovery Server clients, the
// files deploy/dds/make-profiles.sh writes. Each must load in our participants with the
// addresses it was given; bad arguments and broken files fail with a clear reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "dds/Participant.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::dds {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// A domain none of the loopback tests lease (they use 100..232); the participants here own no
// topics, so even a collision would be harmless.
constexpr int kDomain = 37;

fs::path Script() { return test::SourceDir() / "deploy" / "dds" / "make-profiles.sh"; }

fs::path OutDir() {
    const fs::path dir = test::BinaryDir() / "test-data" / "deploy_profiles";
    fs::create_directories(dir);
    return dir;
}

struct ScriptRun {
    int status = -1;
    std::string output;  ///< stdout + stderr
};

ScriptRun RunScript(const std::string& args) {
    const std::string command = Script().string() + " " + args + " 2>&1";
    ScriptRun run;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) return run;
    char buffer[512];
    while (fgets(buffer, sizeof buffer, pipe) != nullptr) run.output += buffer;
    const int raw = pclose(pipe);
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return run;
}

fs::path Generate(const std::string& name, const std::string& args) {
    const fs::path out = OutDir() / name;
    fs::remove(out);
    const ScriptRun run = RunScript(args + " --out " + out.string());
    EXPECT_EQ(run.status, 0) << run.output;
    return out;
}

fdds::DomainParticipantQos Create(const fs::path& file, const std::string& profile) {
    Participant participant(ParticipantConfig{kDomain, profile, file.string(), "profile-test"});
    return participant.get().get_qos();
}

TEST(DeployProfiles, MulticastProfilesLoad) {
    const fs::path file = test::SourceDir() / "deploy" / "dds" / "ariadne_profiles.xml";
    for (const std::string profile : {"default", "udp"}) {
        const auto qos = Create(file, profile);
        EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.discoveryProtocol,
                  eprosima::fastrtps::rtps::DiscoveryProtocol::SIMPLE)
            << profile;
        EXPECT_TRUE(qos.wire_protocol().builtin.initialPeersList.empty()) << profile;
    }
}

TEST(DeployProfiles, UnicastProfileLoadsWithEveryPeerAndLocalhost) {
    const fs::path file =
        Generate("unicast.xml", "unicast 192.168.10.2 192.168.10.3 192.168.10.2 10.0.0.9");
    const auto qos = Create(file, "unicast");
    std::vector<std::string> peers;
    for (const auto& locator : qos.wire_protocol().builtin.initialPeersList) {
        peers.push_back(eprosima::fastrtps::rtps::IPLocator::toIPv4string(locator));
    }
    // Duplicates dropped, 127.0.0.1 added first (processes of one host).
    EXPECT_THAT(peers, ::testing::ElementsAre("127.0.0.1", "192.168.10.2", "192.168.10.3",
                                              "10.0.0.9"));
    EXPECT_EQ(qos.wire_protocol().builtin.discovery_config.discoveryProtocol,
              eprosima::fastrtps::rtps::DiscoveryProtocol::SIMPLE);
    // The topic profiles came along unchanged: the generated file is a complete profiles file.
    const ProfilesSummary summary = ReadProfilesSummary(file);
    const ProfilesSummary base =
        ReadProfilesSummary(test::SourceDir() / "deploy" / "dds" / "ariadne_profiles.xml");
    EXPECT_EQ(summary.data_writers, base.data_writers);
    EXPECT_EQ(summary.data_readers, base.data_readers);
    EXPECT_THAT(summary.participants, ::testing::ElementsAre("default", "udp", "unicast"));
}

TEST(DeployProfiles, DiscoveryClientProfileNamesEachServerByIdAndPort) {
    const fs::path file = Generate("client.xml", "discovery-client 10.1.2.3 3@10.1.2.4:11900");
    const auto qos = Create(file, "discovery_client");
    const auto& discovery = qos.wire_protocol().builtin.discovery_config;
    EXPECT_EQ(discovery.discoveryProtocol, eprosima::fastrtps::rtps::DiscoveryProtocol::CLIENT);
    ASSERT_EQ(discovery.m_DiscoveryServers.size(), 2u);
    std::vector<std::string> seen;
    for (const auto& server : discovery.m_DiscoveryServers) {
        std::ostringstream prefix;
        prefix << server.guidPrefix;
        const auto& locator = *server.metatrafficUnicastLocatorList.begin();
        seen.push_back(prefix.str() + "@" +
                       eprosima::fastrtps::rtps::IPLocator::toIPv4string(locator) + ":" +
                       std::to_string(locator.port));
    }
    // `fastdds discovery -i N` serves the prefix 44.53.<N>.5f.45.50.52.4f.53.49.4d.41.
    EXPECT_THAT(seen, ::testing::UnorderedElementsAre(
                          "44.53.00.5f.45.50.52.4f.53.49.4d.41@10.1.2.3:11811",
                          "44.53.03.5f.45.50.52.4f.53.49.4d.41@10.1.2.4:11900"));
}

TEST(DeployProfiles, BadAddressesAreRefusedWithTheReason) {
    struct Case {
        std::string args, message;
    };
    const Case cases[] = {
        {"unicast 10.0.0.256", "'10.0.0.256' is not an IPv4 address"},
        {"unicast robot-pc", "'robot-pc' is not an IPv4 address"},
        {"unicast", "unicast needs at least one address"},
        {"discovery-client 10.0.0.1:70000", "port '70000' is not 1..65535"},
        {"discovery-client x@10.0.0.1", "server id 'x' is not 0..255"},
        {"multicast 10.0.0.1", "unknown mode 'multicast'"},
        {"unicast --base /nonexistent.xml 10.0.0.1", "'/nonexistent.xml' does not exist"},
    };
    for (const auto& c : cases) {
        const ScriptRun run = RunScript(c.args);
        EXPECT_EQ(run.status, 2) << c.args << ": " << run.output;
        EXPECT_THAT(run.output, HasSubstr(c.message)) << c.args;
    }
}

// One broken file per test: ctest runs each test in its own process, so Fast DDS's XML
// profile manager (a process-wide singleton) never holds two files that declare the same
// transport, which made the process crash at exit now and then (after the test had passed).
std::string GoodXml(const std::string& name) {
    const fs::path good = Generate(name, "discovery-client 10.1.2.3");
    std::ifstream in(good);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(DeployProfiles, ABrokenGeneratedFileFailsWithFileAndReason) {
    // A hand edit that Fast DDS's parser refuses: a port that is not a number.
    std::string bad_port = GoodXml("to_break_port.xml");
    bad_port.replace(bad_port.find("<port>11811</port>"), 18, "<port>eleven</port>");
    const fs::path bad_port_file = OutDir() / "bad_port.xml";
    std::ofstream(bad_port_file) << bad_port;
    try {
        Create(bad_port_file, "discovery_client");
        ADD_FAILURE() << "a non-numeric port was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_THAT(e.what(), HasSubstr(bad_port_file.string()));
        EXPECT_THAT(e.what(), HasSubstr("rejected by Fast DDS's XML parser"));
    }
}

TEST(DeployProfiles, ATruncatedFileFailsWithFileAndLine) {
    const std::string xml = GoodXml("to_break_cut.xml");
    const fs::path cut_file = OutDir() / "truncated.xml";
    std::ofstream(cut_file) << xml.substr(0, xml.find("</discoveryServersList>"));
    try {
        Create(cut_file, "discovery_client");
        ADD_FAILURE() << "a truncated file was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_THAT(e.what(), HasSubstr(cut_file.string() + ":"));
        EXPECT_THAT(e.what(), HasSubstr("malformed XML"));
    }
}

TEST(DeployProfiles, AProfileMissingFromItsFileFailsAndNamesTheOnesThere) {
    // The profile a host's environment file names must exist in the file it names.
    const fs::path good = Generate("to_break_profile.xml", "discovery-client 10.1.2.3");
    try {
        Create(good, "unicast");
        ADD_FAILURE() << "a missing profile was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("no DDS participant profile 'unicast'"));
        EXPECT_THAT(e.what(), HasSubstr("discovery_client"));
    }
}

}  // namespace
}  // namespace ariadne::dds
