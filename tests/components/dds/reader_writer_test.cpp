// Writer and Reader in one process (Fast DDS delivers intra-process): both reader modes,
// decoding, rejection counting, matching.
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>

#include "conversions/MotionConversions.hpp"
#include "conversions/PoseConversions.hpp"
#include "conversions/ScanConversions.hpp"
#include "dds/Reader.hpp"
#include "dds/Writer.hpp"
#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::dds {
namespace {

using namespace std::chrono_literals;

ParticipantConfig Config(const test::DomainLease& domain) {
    return {domain.id(), "default",
            (test::SourceDir() / "deploy" / "dds" / "ariadne_profiles.xml").string(), "rw-test"};
}

idl::Odometry Odom(std::uint64_t i, double x) {
    idl::Odometry o;
    o.sequence_number(i);
    o.stamp(conversions::ToIdlTime(0.02 * static_cast<double>(i)));
    o.odom_pose(conversions::ToIdl(geometry::Pose2{x, 0.0, 0.0}));
    return o;
}

TEST(ReaderWriter, WaitsetReaderGetsEverySampleInOrder) {
    test::DomainLease domain(test::CurrentTestName());
    Participant participant(Config(domain));
    Writer writer(participant, topics::kOdometry);
    Reader reader(participant, topics::kOdometry);
    ASSERT_TRUE(writer.WaitForMatch(1, 5s));
    ASSERT_TRUE(reader.WaitForMatch(1, 5s));
    for (std::uint64_t i = 0; i < 50; ++i)
        ASSERT_TRUE(writer.Write(Odom(i, static_cast<double>(i))));
    std::vector<std::uint64_t> got;
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (got.size() < 50 && std::chrono::steady_clock::now() < deadline) {
        for (auto& r : reader.Wait(500ms)) got.push_back(r.value.sequence_number());
    }
    ASSERT_EQ(got.size(), 50u);
    for (std::uint64_t i = 0; i < 50; ++i) EXPECT_EQ(got[i], i);
    EXPECT_EQ(reader.Counters().accepted, 50u);
    EXPECT_EQ(reader.Counters().rejected, 0u);
    EXPECT_TRUE(reader.Wait(50ms).empty()) << "nothing left";
}

TEST(ReaderWriter, DecoderRejectionsAreCountedAndTheReaderGoesOn) {
    test::DomainLease domain(test::CurrentTestName());
    Participant participant(Config(domain));
    Writer writer(participant, topics::kOdometry);
    ReaderOptions<idl::Odometry, idl::Odometry> options;
    options.decode = [](const idl::Odometry& o) { return conversions::Validated(o); };
    Reader<idl::OdometryPubSubType> reader(participant, topics::kOdometry, options);
    ASSERT_TRUE(writer.WaitForMatch(1, 5s));
    ASSERT_TRUE(reader.WaitForMatch(1, 5s));
    ASSERT_TRUE(writer.Write(Odom(0, 1.0)));
    ASSERT_TRUE(writer.Write(Odom(1, std::nan(""))));
    ASSERT_TRUE(writer.Write(Odom(2, std::nan(""))));
    ASSERT_TRUE(writer.Write(Odom(3, 2.0)));
    std::vector<std::uint64_t> got;
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (got.size() < 2 && std::chrono::steady_clock::now() < deadline) {
        for (auto& r : reader.Wait(500ms)) got.push_back(r.value.sequence_number());
    }
    EXPECT_EQ(got, (std::vector<std::uint64_t>{0, 3}));
    EXPECT_EQ(reader.Counters().rejected, 2u);
    EXPECT_EQ(reader.LastRejection(), "Odometry 2: odom_pose is not finite");
}

TEST(ReaderWriter, CallbackReaderAndWake) {
    test::DomainLease domain(test::CurrentTestName());
    Participant participant(Config(domain));
    std::mutex mutex;
    std::condition_variable cv;
    std::vector<double> xs;
    ReaderOptions<idl::Odometry, geometry::Pose2> options;
    options.decode = [](const idl::Odometry& o) {
        return Decoded<geometry::Pose2>::Ok(conversions::FromIdl(o.odom_pose()));
    };
    options.on_value = [&](const geometry::Pose2& pose, const SampleMeta& meta) {
        EXPECT_GT(meta.writer_sequence, 0);
        std::lock_guard lock(mutex);
        xs.push_back(pose.x_m);
        cv.notify_all();
    };
    Reader<idl::OdometryPubSubType, geometry::Pose2> reader(participant, topics::kOdometry,
                                                            options);
    Writer writer(participant, topics::kOdometry);
    ASSERT_TRUE(writer.WaitForMatch(1, 5s));
    for (int i = 0; i < 10; ++i)
        ASSERT_TRUE(writer.Write(Odom(static_cast<std::uint64_t>(i), 0.5 * i)));
    std::unique_lock lock(mutex);
    ASSERT_TRUE(cv.wait_for(lock, 10s, [&] { return xs.size() == 10; }));
    EXPECT_DOUBLE_EQ(xs[9], 4.5);
}

TEST(ReaderWriter, MakeReaderDeliversConvertedScans) {
    test::DomainLease domain(test::CurrentTestName());
    Participant participant(Config(domain));
    auto scans = MakeReader(participant, topics::kScan,
                            [](const idl::Scan3D& s) { return conversions::FromIdl(s); });
    Writer writer(participant, topics::kScan);
    ASSERT_TRUE(writer.WaitForMatch(1, 5s));
    conversions::ScanMessage m{geometry::MakeEmptyScan({}), 7, "test"};
    m.scan.range_m[5] = 2.5f;
    m.scan.valid[5] = 1;
    ASSERT_TRUE(writer.Write(conversions::ToIdl(m)));
    std::vector<Received<conversions::ScanMessage>> got;
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (got.empty() && std::chrono::steady_clock::now() < deadline) got = scans->Wait(500ms);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].value.request_id, 7u);
    EXPECT_EQ(got[0].value.scan.range_m[5], 2.5f);
    EXPECT_EQ(got[0].value.scan.CellCount(), 181u * 256u);
}

TEST(ReaderWriter, WakeEndsAWaitEarly) {
    test::DomainLease domain(test::CurrentTestName());
    Participant participant(Config(domain));
    Reader reader(participant, topics::kStop);
    std::thread waker([&] {
        std::this_thread::sleep_for(100ms);
        reader.Wake();
    });
    const auto start = std::chrono::steady_clock::now();
    EXPECT_TRUE(reader.Wait(20s).empty());
    waker.join();
    EXPECT_LT(std::chrono::steady_clock::now() - start, 10s) << "Wake() did not end the wait";
}

TEST(ReaderWriter, TopicTypeClashAndMissingProfileAreClearErrors) {
    test::DomainLease domain(test::CurrentTestName());
    Participant participant(Config(domain));
    Writer writer(participant, topics::kOdometry);
    const TopicDef<idl::StopPubSubType> clash{"ariadne/odometry"};
    try {
        Writer<idl::StopPubSubType> bad(participant, clash);
        FAIL() << "a topic with two types was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("is used with type ariadne::idl::Odometry"),
                  std::string::npos)
            << e.what();
    }
    const TopicDef<idl::StopPubSubType> unknown{"ariadne/no_such_topic"};
    try {
        Writer<idl::StopPubSubType> bad(participant, unknown);
        FAIL() << "a topic without a profile was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("no data_writer profile 'ariadne/no_such_topic'"),
                  std::string::npos)
            << e.what();
    }
}

// The motor's watchdog needs to know which writer sent its goal and which one's liveliness
// changed: the sample's WriterId and the liveliness event's must agree. Deleting the writer (a
// graceful exit, not a crash) must be reported as a loss of that writer too.
TEST(ReaderWriter, LivelinessEventsNameTheWriterThatSentTheSample) {
    test::DomainLease domain(test::CurrentTestName());
    Participant reader_side(Config(domain));
    Participant writer_side(Config(domain));
    std::mutex mutex;
    std::condition_variable changed;
    std::vector<LivelinessChange> changes;
    std::vector<WriterId> senders;
    ReaderOptions<idl::MotionGoal, idl::MotionGoal> options;
    options.on_value = [&](const idl::MotionGoal&, const SampleMeta& meta) {
        std::lock_guard lock(mutex);
        senders.push_back(meta.writer);
        changed.notify_all();
    };
    options.on_liveliness_change = [&](const LivelinessChange& c) {
        std::lock_guard lock(mutex);
        changes.push_back(c);
        changed.notify_all();
    };
    Reader<idl::MotionGoalPubSubType> reader(reader_side, topics::kMotionGoal, options);
    auto writer = std::make_unique<Writer<idl::MotionGoalPubSubType>>(writer_side,
                                                                      topics::kMotionGoal);
    ASSERT_TRUE(writer->WaitForMatch(1, 5s));
    ASSERT_TRUE(reader.WaitForMatch(1, 5s));
    idl::MotionGoal goal;
    goal.goal_id(1);
    goal.max_speed_mps(0.5);
    ASSERT_TRUE(writer->Write(goal));
    std::unique_lock lock(mutex);
    ASSERT_TRUE(changed.wait_for(lock, 5s, [&] { return !senders.empty() && !changes.empty(); }));
    EXPECT_EQ(changes.front().alive_change, 1);
    EXPECT_EQ(changes.front().writer, senders.front());
    EXPECT_NE(senders.front(), WriterId{});
    lock.unlock();
    const auto deleted = std::chrono::system_clock::now();
    writer.reset();
    lock.lock();
    ASSERT_TRUE(changed.wait_for(lock, 5s, [&] { return changes.size() >= 2; }))
        << "no liveliness event when the writer was deleted";
    EXPECT_EQ(changes[1].alive_change, -1);
    EXPECT_EQ(changes[1].alive_writers, 0);
    EXPECT_EQ(changes[1].writer, senders.front());
    EXPECT_GE(changes[1].wall_time, deleted);
}

}  // namespace
}  // namespace ariadne::dds
