// The QoS of every topic as deploy/dds/ariadne_profiles.xml gives it, checked against the table
// of docs/interfaces.md (this table): a change to one must be a change to the other.
#include "dds/Profiles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "dds/Participant.hpp"
#include "dds/ReturnCode.hpp"
#include "dds/Topics.hpp"
#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::dds {
namespace {

std::filesystem::path ProfilesFile() {
    return test::SourceDir() / "deploy" / "dds" / "ariadne_profiles.xml";
}

bool Has(const std::vector<std::string>& v, std::string_view name) {
    return std::find(v.begin(), v.end(), name) != v.end();
}

TEST(Profiles, EveryTopicHasAWriterAndAReaderProfile) {
    const ProfilesSummary s = ReadProfilesSummary(ProfilesFile());
    EXPECT_TRUE(Has(s.participants, "default"));
    EXPECT_TRUE(Has(s.participants, "udp"));
    for (std::string_view topic : topics::kAllNames) {
        EXPECT_TRUE(Has(s.data_writers, topic)) << topic;
        EXPECT_TRUE(Has(s.data_readers, topic)) << topic;
    }
    EXPECT_EQ(s.data_writers.size(), topics::kAllNames.size()) << "a profile without a topic";
    EXPECT_EQ(s.data_readers.size(), topics::kAllNames.size()) << "a profile without a topic";
}

struct ExpectedQos {
    std::string_view topic;
    fdds::DurabilityQosPolicyKind durability;
    fdds::HistoryQosPolicyKind history;
    int depth_or_max_samples;   ///< KEEP_LAST depth, or KEEP_ALL writer max_samples
    double deadline_s;          ///< 0 = none
    double liveliness_lease_s;  ///< 0 = none (infinite)
};

// docs/interfaces.md, "Topics and QoS". Every topic is RELIABLE.
const ExpectedQos kTable[] = {
    {"ariadne/scan_request", fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, 1,
     0, 0},
    {"ariadne/scan_status", fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, 20,
     0, 1.0},
    {"ariadne/scan", fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_ALL_HISTORY_QOS, 4, 0, 0},
    {"ariadne/odometry", fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, 100,
     0.2, 0},
    {"ariadne/motion_goal", fdds::VOLATILE_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, 10, 0,
     0.15},
    {"ariadne/motion_status", fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, 20,
     0, 0.5},
    {"ariadne/stop", fdds::VOLATILE_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, 10, 0, 0},
    {"ariadne/ground_truth_pose", fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS,
     100, 0, 0},
    {"ariadne/pose_correction", fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS,
     10, 0, 0},
    {"ariadne/map", fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, 1, 0, 0},
    {"ariadne/plan", fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, 10, 0, 0},
    {"ariadne/objects", fdds::TRANSIENT_LOCAL_DURABILITY_QOS, fdds::KEEP_LAST_HISTORY_QOS, 1, 0, 0},
};

double Seconds(const eprosima::fastrtps::Duration_t& d) {
    return d == eprosima::fastrtps::c_TimeInfinite ? 0.0 : d.seconds + d.nanosec * 1e-9;
}

TEST(Profiles, QosOfEveryTopicIsAsDocumented) {
    test::DomainLease domain(test::CurrentTestName());
    Participant participant({domain.id(), "default", ProfilesFile().string(), "qos-test"});
    ASSERT_EQ(std::size(kTable), topics::kAllNames.size());
    auto& core = *participant.core();
    for (const ExpectedQos& e : kTable) {
        SCOPED_TRACE(std::string(e.topic));
        fdds::DataWriterQos w;
        fdds::DataReaderQos r;
        ASSERT_EQ(core.publisher().get_datawriter_qos_from_profile(std::string(e.topic), w),
                  ReturnCode::RETCODE_OK);
        ASSERT_EQ(core.subscriber().get_datareader_qos_from_profile(std::string(e.topic), r),
                  ReturnCode::RETCODE_OK);
        EXPECT_EQ(w.data_sharing().kind(), fdds::OFF)
            << "transports come from the participant profile";
        EXPECT_EQ(r.data_sharing().kind(), fdds::OFF);
        EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
        EXPECT_EQ(r.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
        EXPECT_EQ(w.durability().kind, e.durability);
        EXPECT_EQ(r.durability().kind, e.durability);
        EXPECT_EQ(w.history().kind, e.history);
        EXPECT_EQ(r.history().kind, e.history);
        if (e.history == fdds::KEEP_LAST_HISTORY_QOS) {
            EXPECT_EQ(w.history().depth, e.depth_or_max_samples);
            EXPECT_EQ(r.history().depth, e.depth_or_max_samples);
        } else {
            EXPECT_EQ(w.resource_limits().max_samples, e.depth_or_max_samples);
            EXPECT_GE(r.resource_limits().max_samples, e.depth_or_max_samples);
            EXPECT_GE(Seconds(w.reliability().max_blocking_time), 3.4)
                << "a KEEP_ALL writer must be able to wait longer than a scan takes";
        }
        EXPECT_NEAR(Seconds(w.deadline().period), e.deadline_s, 1e-9);
        EXPECT_NEAR(Seconds(r.deadline().period), e.deadline_s, 1e-9);
        EXPECT_NEAR(Seconds(w.liveliness().lease_duration), e.liveliness_lease_s, 1e-9);
        EXPECT_NEAR(Seconds(r.liveliness().lease_duration), e.liveliness_lease_s, 1e-9);
        if (e.topic == "ariadne/scan" || e.topic == "ariadne/map") {
            // Unbounded types: a preallocated pool fails silently for large samples.
            EXPECT_EQ(w.endpoint().history_memory_policy,
                      eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE);
            EXPECT_EQ(r.endpoint().history_memory_policy,
                      eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE);
        }
        if (e.liveliness_lease_s > 0.0) {
            // scan_status: MANUAL_BY_TOPIC, asserted by ariadne-sensor itself (Fast-DDS#4373).
            EXPECT_EQ(w.liveliness().kind, e.topic == "ariadne/scan_status"
                                               ? fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS
                                               : fdds::AUTOMATIC_LIVELINESS_QOS)
                << e.topic;
            EXPECT_EQ(r.liveliness().kind, w.liveliness().kind) << e.topic;
            EXPECT_LT(Seconds(w.liveliness().announcement_period), e.liveliness_lease_s);
        }
    }
}

TEST(Profiles, MalformedFilesAreReportedWithFileAndLine) {
    const auto dir = test::TestLogDir();
    const auto file = dir / "bad.xml";
    std::ofstream(file)
        << "<dds>\n<profiles>\n<participant>\n</participant>\n</profiles>\n</dds>\n";
    try {
        ReadProfilesSummary(file);
        FAIL() << "accepted a participant without profile_name";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(
            std::string(e.what()).find(file.string() + ":3: <participant> has no profile_name"),
            std::string::npos)
            << e.what();
    }
    std::ofstream(file) << "<dds>\n<profiles>\n<data_writer profile_name=\"a\"/>\n"
                           "<data_writer profile_name=\"a\"/>\n</profiles>\n</dds>\n";
    EXPECT_THROW(ReadProfilesSummary(file), std::runtime_error);
    std::ofstream(file) << "<dds><profiles>\n<participant profile_name=\"x\">\n</dds>\n";
    EXPECT_THROW(ReadProfilesSummary(file), std::runtime_error);
    std::ofstream(file) << "<something_else/>\n";
    EXPECT_THROW(ReadProfilesSummary(file), std::runtime_error);
}

TEST(Profiles, DefaultFileFollowsTheEnvironment) {
    ::setenv("ARIADNE_DDS_PROFILES_FILE", "/some/where.xml", 1);
    EXPECT_EQ(DefaultProfilesFile(), "/some/where.xml");
    ::unsetenv("ARIADNE_DDS_PROFILES_FILE");
    EXPECT_EQ(DefaultProfilesFile().filename(), "ariadne_profiles.xml");
    EXPECT_EQ(DefaultProfilesFile().parent_path().filename(), "dds");
}

TEST(Profiles, ConfigValidation) {
    EXPECT_TRUE(Validate(ParticipantConfig{}).empty());
    EXPECT_TRUE(Validate(ParticipantConfig{232, "udp", "", "x"}).empty());
    const auto errors = Validate(ParticipantConfig{233, "", "", "x"});
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_NE(errors[0].find("domain id 233 is out of range 0..232"), std::string::npos);
    // Refused before Fast DDS sees it (Fast DDS 2.9 would exit(1) inside create_participant).
    EXPECT_THROW(Participant(ParticipantConfig{233, "default", ProfilesFile().string(), "x"}),
                 std::runtime_error);
    EXPECT_THROW(Participant(ParticipantConfig{-1, "default", ProfilesFile().string(), "x"}),
                 std::runtime_error);
}

}  // namespace
}  // namespace ariadne::dds
