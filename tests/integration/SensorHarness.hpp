#pragma once

// The test side of the sensor's loopback tests: a participant that plays motor and mapper
// (publishes true pose, odometry and scan requests; reads scans and statuses), and a helper to
// start the real ariadne-sensor.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "conversions/MotionConversions.hpp"
#include "conversions/PoseConversions.hpp"
#include "conversions/ScanConversions.hpp"
#include "dds/Reader.hpp"
#include "dds/Writer.hpp"
#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {

using namespace std::chrono_literals;

/// Starts ariadne-sensor with `args` on the lease's domain; waits for its READY line.
inline std::unique_ptr<Process> StartSensor(std::vector<std::string> args,
                                            const DomainLease& domain) {
    args.insert(args.end(), {"--domain", std::to_string(domain.id())});
    auto p = std::make_unique<Process>(ProcessSpec{
        "sensor", BinaryDir() / "bin" / "ariadne-sensor", std::move(args), {}, TestLogDir()});
    EXPECT_TRUE(p->WaitForLine("READY", 60s)) << p->Describe();
    return p;
}

/// Motor + mapper as seen by the sensor.
class SensorTestSide {
  public:
    /// On the lease's domain with a participant profile of a profiles file (default: the
    /// repository's, shared memory + UDP).
    explicit SensorTestSide(
        const DomainLease& domain, const std::string& profile = "default",
        const std::string& profiles_file =
            (SourceDir() / "deploy" / "dds" / "ariadne_profiles.xml").string())
        : participant_(
              dds::ParticipantConfig{domain.id(), profile, profiles_file, "sensor-test"}),
          truth_(participant_, dds::topics::kGroundTruthPose),
          odometry_(participant_, dds::topics::kOdometry),
          requests_(participant_, dds::topics::kScanRequest),
          statuses_(participant_, dds::topics::kScanStatus),
          scans_(dds::MakeReader(participant_, dds::topics::kScan,
                                 [](const idl::Scan3D& s) { return conversions::FromIdl(s); })) {}

    /// Waits until the sensor matched the topics it serves (and, with_poses, the pose topics).
    bool WaitForSensor(bool with_poses) {
        bool ok = requests_.WaitForMatch(1, 20s) && statuses_.WaitForMatch(1, 20s) &&
                  scans_->WaitForMatch(1, 20s);
        if (with_poses) ok = ok && truth_.WaitForMatch(1, 20s) && odometry_.WaitForMatch(1, 20s);
        return ok;
    }

    void PublishTruth(const geometry::Pose2& pose, double stamp_s) {
        idl::GroundTruthPose msg;
        msg.sequence_number(truth_sequence_++);
        msg.stamp(conversions::ToIdlTime(stamp_s));
        msg.world_pose(conversions::ToIdl(pose));
        ASSERT_TRUE(truth_.Write(msg));
    }
    void PublishOdometry(const geometry::Pose2& pose, double stamp_s) {
        idl::Odometry msg;
        msg.sequence_number(odometry_sequence_++);
        msg.stamp(conversions::ToIdlTime(stamp_s));
        msg.odom_pose(conversions::ToIdl(pose));
        ASSERT_TRUE(odometry_.Write(msg));
    }
    void Request(std::uint64_t id, double stamp_s, int points = 181, int slices = 256) {
        idl::ScanRequest msg;
        msg.request_id(id);
        msg.stamp(conversions::ToIdlTime(stamp_s));
        msg.points_per_slice(points);
        msg.slices(slices);
        ASSERT_TRUE(requests_.Write(msg));
    }

    /// Every status of request `id` until a final one (COMPLETED, REJECTED, FAILED) or timeout.
    std::vector<idl::ScanStatus> StatusesUntilFinal(std::uint64_t id,
                                                    std::chrono::seconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < deadline) {
            for (auto& r : statuses_.Wait(200ms)) all_statuses_.push_back(r.value);
            std::vector<idl::ScanStatus> mine;
            for (const auto& s : all_statuses_) {
                if (s.request_id() == id) mine.push_back(s);
            }
            if (!mine.empty() && mine.back().state() != idl::SCAN_ACCEPTED) return mine;
        }
        return {};
    }

    /// The next scan (waits up to timeout).
    std::optional<conversions::ScanMessage> NextScan(std::chrono::seconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (pending_scans_.empty() && std::chrono::steady_clock::now() < deadline) {
            for (auto& r : scans_->Wait(200ms)) pending_scans_.push_back(std::move(r.value));
        }
        if (pending_scans_.empty()) return std::nullopt;
        auto scan = std::move(pending_scans_.front());
        pending_scans_.erase(pending_scans_.begin());
        return scan;
    }

    /// Scans and statuses that arrived within `window` (for "nothing happens" checks).
    std::size_t ArrivalsWithin(std::chrono::milliseconds window) {
        std::size_t n = 0;
        const auto deadline = std::chrono::steady_clock::now() + window;
        while (std::chrono::steady_clock::now() < deadline) {
            n += scans_->Wait(50ms).size();
            n += statuses_.Wait(50ms).size();
        }
        return n;
    }

  private:
    dds::Participant participant_;
    dds::Writer<idl::GroundTruthPosePubSubType> truth_;
    dds::Writer<idl::OdometryPubSubType> odometry_;
    dds::Writer<idl::ScanRequestPubSubType> requests_;
    dds::Reader<idl::ScanStatusPubSubType> statuses_;
    std::unique_ptr<dds::Reader<idl::Scan3DPubSubType, conversions::ScanMessage>> scans_;
    std::uint64_t truth_sequence_ = 0;
    std::uint64_t odometry_sequence_ = 0;
    std::vector<idl::ScanStatus> all_statuses_;
    std::vector<conversions::ScanMessage> pending_scans_;
};

/// Requests scan `id` and expects the replay backend's answer after the last recorded scan.
inline void ExpectEndOfRecording(SensorTestSide& side, std::uint64_t id, const Process& sensor) {
    side.Request(id, 0.0);
    const auto statuses = side.StatusesUntilFinal(id, 30s);
    ASSERT_EQ(statuses.size(), 1u) << sensor.Describe();
    EXPECT_EQ(statuses[0].state(), idl::SCAN_REJECTED);
    EXPECT_EQ(statuses[0].reason().rfind("end of recording: all ", 0), 0u) << statuses[0].reason();
}

}  // namespace ariadne::test
