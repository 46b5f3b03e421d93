// The scanner backends without DDS: the sim backend casts from the true pose and labels with
// the odometry; the replay backend serves a recording in order, then says end of recording;
// MakeBackend turns bad options into clear messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "BackendOptions.hpp"
#include "ReplayBackend.hpp"
#include "SimBackend.hpp"
#include "io/UosWriter.hpp"
#include "world/WorldLoader.hpp"
#include "world/WorldLookup.hpp"

namespace ariadne::components::sensor {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

world::World SmallRoom() {
    const auto location = world::FindWorld("small_room");
    EXPECT_TRUE(location.ok()) << location.error;
    auto loaded = world::LoadWorldFile(location.file);
    EXPECT_TRUE(loaded.ok()) << loaded.ErrorText();
    return *loaded.world;
}

// A folder removed at scope exit.
struct ScratchDir {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("ariadne_sensor_test_" + std::to_string(::getpid()) + "_" +
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    ScratchDir() {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~ScratchDir() { std::filesystem::remove_all(path); }
};

AcquireRequest Request(int points, int slices, std::uint64_t sequence) {
    AcquireRequest r;
    r.request_id = sequence + 1;
    r.points_per_slice = points;
    r.slices = slices;
    r.sequence = sequence;
    return r;
}

TEST(SimBackend, CastsFromTheTruePoseAndLabelsWithTheOdometry) {
    const world::World world = SmallRoom();
    laser_sim::LaserSimConfig config;
    config.seed = 5;
    auto created = SimBackend::Create(world, config);
    ASSERT_TRUE(created.backend) << created.errors.front();
    SimBackend& backend = *created.backend;
    EXPECT_TRUE(backend.Inputs().true_pose);
    EXPECT_TRUE(backend.Inputs().odometry);
    AcquireRequest request = Request(181, 256, 3);
    EXPECT_EQ(backend.Admit(request).status, AcquireStatus::kRejected);  // no poses given
    EXPECT_THAT(backend.Admit(request).reason, HasSubstr("needs the true pose"));
    EXPECT_EQ(backend.Acquire(request).status, AcquireStatus::kRejected);
    const geometry::Pose2 truth{1.3, 1.6, 0.4}, odom{1.25, 1.7, 0.45};
    request.T_world_robot = StampedPose{truth, 2.0};
    request.T_odom_robot = StampedPose{odom, 2.0};
    EXPECT_TRUE(backend.Admit(request).ok());
    const AcquireResult result = backend.Acquire(request);
    ASSERT_TRUE(result.ok()) << result.reason;
    EXPECT_NEAR(result.acquisition_time_s, 3.4, 1e-9);
    EXPECT_EQ(result.scan.T_odom_robot.x_m, odom.x_m);
    EXPECT_EQ(result.scan.T_odom_robot.yaw_rad, odom.yaw_rad);
    // The same scan as the simulator gives from the true pose (noise keyed by seed + sequence).
    auto reference = laser_sim::LaserSimulator::Create(world, config);
    const auto expected = reference.simulator->Simulate(truth, odom, 3, 0.0);
    EXPECT_EQ(result.scan.range_m, expected.scan.range_m);
    EXPECT_EQ(result.scan.valid, expected.scan.valid);
    // ... and not the one from the odometry pose.
    const auto from_odom = reference.simulator->Simulate(odom, odom, 3, 0.0);
    EXPECT_NE(result.scan.range_m, from_odom.scan.range_m);
}

TEST(SimBackend, EachRequestChoosesItsResolution) {
    auto created = SimBackend::Create(SmallRoom(), laser_sim::LaserSimConfig{});
    ASSERT_TRUE(created.backend);
    AcquireRequest request = Request(361, 128, 0);
    request.T_world_robot = StampedPose{{1.2, 1.5, 0.0}, 0.0};
    request.T_odom_robot = request.T_world_robot;
    const AcquireResult result = created.backend->Acquire(request);
    ASSERT_TRUE(result.ok()) << result.reason;
    EXPECT_EQ(result.scan.geometry.points_per_slice, 361);
    EXPECT_EQ(result.scan.geometry.slices, 128);
    EXPECT_NEAR(result.acquisition_time_s, 128 * 0.026 + 0.072, 1e-9);  // 0.5 deg: 26 ms a slice
    EXPECT_TRUE(geometry::Validate(result.scan).empty());
}

// Writes `count` simulated scans as Ariadne's scans/ folder would hold them.
std::vector<geometry::Scan3D> WriteRecording(const std::filesystem::path& dir, int count) {
    const world::World world = SmallRoom();
    laser_sim::LaserSimConfig config;
    config.geometry.slices = 128;
    auto sim = laser_sim::LaserSimulator::Create(world, config);
    std::vector<geometry::Scan3D> scans;
    for (int k = 0; k < count; ++k) {
        const geometry::Pose2 pose{1.2 + 0.5 * k, 1.5, 0.3 * k};
        scans.push_back(
            sim.simulator->Simulate(pose, pose, static_cast<std::uint64_t>(k), 0.0).scan);
        EXPECT_TRUE(io::WriteUosScan(dir, 2 * k, scans.back(), geometry::ToIsometry3(pose)).ok());
    }
    return scans;
}

TEST(ReplayBackend, ServesOwnRecordingInOrderThenEndOfRecording) {
    const ScratchDir dir;
    const auto recorded = WriteRecording(dir.path, 2);
    ReplayBackendConfig config;
    config.dir = dir.path;
    auto created = ReplayBackend::Create(config);
    ASSERT_TRUE(created.backend) << created.errors.front();
    ReplayBackend& backend = *created.backend;
    EXPECT_FALSE(backend.Inputs().true_pose);
    EXPECT_FALSE(backend.Inputs().odometry);
    EXPECT_EQ(backend.Remaining(), 2u);
    for (int k = 0; k < 2; ++k) {
        EXPECT_TRUE(backend.Admit(Request(181, 256, 0)).ok());
        const AcquireResult r = backend.Acquire(Request(181, 256, static_cast<std::uint64_t>(k)));
        ASSERT_TRUE(r.ok()) << r.reason;
        const geometry::Scan3D& original = recorded[static_cast<std::size_t>(k)];
        EXPECT_EQ(r.scan.geometry.points_per_slice, 181);
        EXPECT_EQ(r.scan.geometry.slices, 128);  // the recorded grid, not the requested 256
        EXPECT_THAT(r.note, HasSubstr("not the requested 181x256"));
        EXPECT_NEAR(r.acquisition_time_s, 128 * 0.013 + 0.072, 1e-9);
        EXPECT_EQ(r.scan.valid, original.valid);
        EXPECT_NEAR(r.scan.T_odom_robot.x_m, 1.2 + 0.5 * k, 1e-9);
        EXPECT_NEAR(r.scan.T_odom_robot.yaw_rad, 0.3 * k, 1e-9);
        for (std::size_t i = 0; i < original.CellCount(); i += 7) {
            if (!original.valid[i]) continue;
            const int s = static_cast<int>(i / 181), p = static_cast<int>(i % 181);
            const Eigen::Vector3d expected = geometry::CellPointInRobot(original, s, p);
            ASSERT_LT((r.scan.cell_points_robot[i].cast<double>() - expected).norm(), 2e-6) << i;
            ASSERT_NEAR(r.scan.reflectance[i], original.reflectance[i], 1e-6);
        }
    }
    for (int k = 0; k < 2; ++k) {  // every further request: the same clear answer
        const Admission admission = backend.Admit(Request(181, 256, 2));
        EXPECT_EQ(admission.status, AcquireStatus::kEndOfRecording);
        EXPECT_THAT(admission.reason, StartsWith("end of recording: all 2 scans of "));
        const AcquireResult end = backend.Acquire(Request(181, 256, 2));
        EXPECT_EQ(end.status, AcquireStatus::kEndOfRecording);
        EXPECT_THAT(end.reason, StartsWith("end of recording: all 2 scans of "));
        EXPECT_THAT(end.reason, HasSubstr("(the last was scan002.3d)"));
    }
}

TEST(ReplayBackend, AnUnreadableScanFailsAndTheNextIsServed) {
    const ScratchDir dir;
    WriteRecording(dir.path, 2);
    std::ofstream(dir.path / "scan000.3d") << "181 x 128\n1 2 3\n";  // truncated
    ReplayBackendConfig config;
    config.dir = dir.path;
    auto created = ReplayBackend::Create(config);
    ASSERT_TRUE(created.backend);
    const AcquireResult broken = created.backend->Acquire(Request(181, 128, 0));
    EXPECT_EQ(broken.status, AcquireStatus::kFailed);
    EXPECT_THAT(broken.reason, HasSubstr("scan000.3d: 1 points do not fill a 181 x 128 grid"));
    EXPECT_TRUE(created.backend->Acquire(Request(181, 128, 0)).ok());
}

TEST(ReplayBackend, BrokenRecordingsAreRefusedAtStartup) {
    const ScratchDir dir;
    ReplayBackendConfig config;
    config.dir = dir.path / "missing";
    EXPECT_THAT(ReplayBackend::Create(config).errors.front(), HasSubstr("missing: no such folder"));
    WriteRecording(dir.path, 1);
    std::ofstream(dir.path / "scan000.pose") << "1 2 3\n";
    config.dir = dir.path;
    EXPECT_THAT(ReplayBackend::Create(config).errors.front(),
                HasSubstr("scan000.pose: expected 2 lines, found 1"));
}

TEST(BackendOptions, BadOptionsGetAClearMessage) {
    BackendOptions o;
    EXPECT_THAT(MakeBackend(o).error, HasSubstr("--backend sim needs --world NAME|FILE"));
    o.world = "no_such_world";
    EXPECT_THAT(MakeBackend(o).error, HasSubstr("--world: "));
    EXPECT_THAT(MakeBackend(o).error, HasSubstr("small_room"));  // lists what exists
    o.world = "small_room";
    o.dir = "/tmp";
    EXPECT_THAT(MakeBackend(o).error, HasSubstr("--dir: not an option of --backend sim"));
    o = {};
    o.backend = "replay";
    EXPECT_THAT(MakeBackend(o).error, HasSubstr("--backend replay needs --dir DIR"));
    o.dir = "/nonexistent/recording";
    EXPECT_THAT(MakeBackend(o).error, HasSubstr("/nonexistent/recording: no such folder"));
    o.grid = "360by226";
    EXPECT_THAT(MakeBackend(o).error, HasSubstr("--grid: '360by226' is not WxH"));
    o.world = "small_room";
    EXPECT_THAT(MakeBackend(o).error, HasSubstr("--world: not an option of --backend replay"));
    o = {};
    o.backend = "laser";
    EXPECT_THAT(MakeBackend(o).error,
                HasSubstr("unknown backend 'laser' (available: sim, replay)"));
}

TEST(BackendOptions, ParseGrid) {
    EXPECT_EQ(ParseGrid("360x226"), std::make_pair(360, 226));
    EXPECT_EQ(ParseGrid("181X256"), std::make_pair(181, 256));
    EXPECT_FALSE(ParseGrid("360x"));
    EXPECT_FALSE(ParseGrid("1x226"));
    EXPECT_FALSE(ParseGrid("360x226x1"));
    EXPECT_FALSE(ParseGrid(" 360x226"));
}

}  // namespace
}  // namespace ariadne::components::sensor
