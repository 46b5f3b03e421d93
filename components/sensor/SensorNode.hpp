#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "ScannerBackend.hpp"
#include "dds/Participant.hpp"
#include "dds/Reader.hpp"
#include "dds/Writer.hpp"

namespace ariadne::components::sensor {

/// Settings of the node itself (the backend has its own).
struct SensorNodeConfig {
    std::string sensor_id = "ariadne/scanner";  ///< Scan3D.sensor_id
    double time_scale = 1.0;  ///< sim s per wall s for the acquisition; 0 = as fast as possible
    double input_timeout_s = 10.0;  ///< wall s to wait for a true pose / odometry before rejecting
};

/// One message per violated constraint (empty when valid).
std::vector<std::string> Validate(const SensorNodeConfig& config);

/// What the node did so far.
struct SensorNodeStats {
    std::size_t requests = 0;    ///< distinct requests handled
    std::size_t scans = 0;       ///< scans published
    std::size_t rejected = 0;    ///< SCAN_REJECTED (incl. end of recording)
    std::size_t failed = 0;      ///< SCAN_FAILED
    std::size_t duplicates = 0;  ///< requests seen again (TRANSIENT_LOCAL replay) and ignored
};

/// ariadne-sensor's DDS adapter: takes ariadne/scan_request, asks the backend for one scan,
/// stamps it by the sim-time rule (stamp_start = max(request stamp, own clock), stamp_end =
/// start + acquisition time; the clock is the latest stamp received or produced), paces it
/// against the wall clock, and writes ariadne/scan plus ariadne/scan_status (ACCEPTED, then
/// COMPLETED; REJECTED or FAILED with a reason). Subscribes to the ground-truth pose and the
/// odometry only when the backend needs them. Each request_id is served once.
class SensorNode {
  public:
    SensorNode(dds::Participant& participant, std::unique_ptr<ScannerBackend> backend,
               const SensorNodeConfig& config);

    /// Serves requests on this thread until dds::ShutdownRequested().
    void Run();
    /// Handles every request waiting now, then returns (Run's body; also for tests).
    void ServePending(std::chrono::milliseconds wait);

    SensorNodeStats Stats() const { return stats_; }

  private:
    void Serve(const idl::ScanRequest& request);
    void Reject(std::uint64_t request_id, double stamp_s, const std::string& reason,
                bool end_of_recording);
    void Fail(std::uint64_t request_id, double stamp_s, const std::string& reason);
    void ObserveStamp(double stamp_s);
    double Clock() const;
    /// Waits (bounded) until what the backend needs is known; the reason when it is not.
    std::string CollectInputs(AcquireRequest& request);
    void Publish(const idl::ScanRequest& request, AcquireResult result, double stamp_start_s,
                 std::chrono::steady_clock::time_point wall_start);
    void Status(std::uint64_t request_id, double stamp_s, idl::ScanState state,
                const std::string& reason);

    std::unique_ptr<ScannerBackend> backend_;
    SensorNodeConfig config_;
    BackendInputs inputs_;

    mutable std::mutex mutex_;  ///< guards the latest poses and the clock (reader callbacks)
    std::condition_variable inputs_changed_;
    std::optional<StampedPose> true_pose_;
    std::optional<StampedPose> odometry_;
    double clock_s_ = 0.0;

    dds::Writer<idl::Scan3DPubSubType> scans_;
    dds::Writer<idl::ScanStatusPubSubType> statuses_;
    dds::Reader<idl::ScanRequestPubSubType> requests_;
    std::unique_ptr<dds::Reader<idl::GroundTruthPosePubSubType, idl::GroundTruthPose>> true_poses_;
    std::unique_ptr<dds::Reader<idl::OdometryPubSubType, idl::Odometry>> odometry_reader_;

    std::set<std::uint64_t> served_;
    std::uint64_t sequence_ = 0;
    SensorNodeStats stats_;

    /// Asserts the liveliness of ariadne/scan_status every 300 ms (its profile's MANUAL_BY_TOPIC
    /// kind: a per-writer sign of life that Fast DDS 2.9.1 cannot confuse with another
    /// participant's, eProsima/Fast-DDS#4373), on its own thread so that a long scan does not
    /// starve it. Last member: stopped and joined before the writer goes.
    std::jthread liveliness_;
};

}  // namespace ariadne::components::sensor
