#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "geometry/Pose2.hpp"
#include "geometry/Scan3D.hpp"

namespace ariadne::components::sensor {

/// A planar pose with the sim-time stamp (s) of the message that carried it.
struct StampedPose {
    geometry::Pose2 pose;
    double stamp_s = 0.0;
};

/// What the sensor node hands a backend for one scan. The robot state is filled only with what
/// the backend asked for (ScannerBackend::Inputs), taken when the acquisition starts.
struct AcquireRequest {
    std::uint64_t request_id = 0;  ///< the ScanRequest served
    int points_per_slice = 181;    ///< requested resolution (a backend may serve its own)
    int slices = 256;
    std::uint64_t sequence = 0;                ///< the sequence number the scan will carry
    std::optional<StampedPose> T_world_robot;  ///< true pose (simulation ground truth only)
    std::optional<StampedPose> T_odom_robot;   ///< odometry pose at acquisition
};

/// How an admission or an acquisition ended. The node maps it to ScanStatus: kOk ->
/// SCAN_COMPLETED after the scan is published; kRejected and kEndOfRecording -> SCAN_REJECTED
/// (nothing was scanned); kFailed -> SCAN_FAILED.
enum class AcquireStatus { kOk, kRejected, kEndOfRecording, kFailed };

/// Whether a backend will serve a request, decided before the node reports SCAN_ACCEPTED.
struct Admission {
    AcquireStatus status = AcquireStatus::kOk;  ///< kOk, kRejected or kEndOfRecording
    std::string reason;                         ///< why not, unless kOk

    bool ok() const { return status == AcquireStatus::kOk; }
};

/// The scan, or why there is none.
struct AcquireResult {
    AcquireStatus status = AcquireStatus::kFailed;
    std::string reason;  ///< unless kOk: what went wrong, for the ScanStatus and the log
    /// kOk: grid, geometry, slice pitches and T_odom_robot (cell_points_robot for recorded data
    /// of another scanner model). The node sets sequence and stamps.
    geometry::Scan3D scan;
    double acquisition_time_s = 0.0;  ///< kOk: how long the acquisition lasts, s of sim time
    std::string note;                 ///< kOk: one line for the log (what was scanned or replayed)

    bool ok() const { return status == AcquireStatus::kOk; }
    static AcquireResult Ok(geometry::Scan3D scan, double acquisition_time_s, std::string note) {
        return {AcquireStatus::kOk, {}, std::move(scan), acquisition_time_s, std::move(note)};
    }
    static AcquireResult Error(AcquireStatus status, std::string reason) {
        return {status, std::move(reason), {}, 0.0, {}};
    }
};

/// What a backend needs from the robot's other topics at acquisition.
struct BackendInputs {
    bool true_pose = false;  ///< ariadne/ground_truth_pose (a simulator casts rays from it)
    bool odometry = false;   ///< ariadne/odometry (labels the scan with T_odom_robot)
};

/// The scanner as the sensor node sees it. The node owns one backend, chosen by flag, and never
/// knows which: SimBackend (laser simulation in a world), ReplayBackend (recorded 3DTK scans),
/// or a driver for a real scanner (components/sensor/README.md says how to add one).
/// Admit and Acquire are called from one thread, one request at a time; Acquire may block for as
/// long as the scan takes (a real scanner: 3.4 s for 181 x 256).
class ScannerBackend {
  public:
    virtual ~ScannerBackend() = default;

    /// Short name, as given to --backend ("sim", "replay").
    virtual std::string Name() const = 0;
    /// One line for the startup log (world, folder, resolution ...).
    virtual std::string Describe() const = 0;
    /// The robot state the node must collect before Admit and Acquire.
    virtual BackendInputs Inputs() const = 0;
    /// Whether the request can be served at all (resolution, inputs, recording not exhausted),
    /// checked before the node reports SCAN_ACCEPTED so that a refused request never looks
    /// started. Cheap; the default admits everything.
    virtual Admission Admit(const AcquireRequest& /*request*/) { return {}; }
    /// Takes one scan of an admitted request. Expected failures are results (kFailed + reason),
    /// never exceptions.
    virtual AcquireResult Acquire(const AcquireRequest& request) = 0;
};

}  // namespace ariadne::components::sensor
