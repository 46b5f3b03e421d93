#include "SensorNode.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "control/SimPacer.hpp"
#include "conversions/MotionConversions.hpp"
#include "conversions/PoseConversions.hpp"
#include "conversions/ScanConversions.hpp"
#include "dds/Shutdown.hpp"

namespace ariadne::components::sensor {
namespace {

using WallClock = std::chrono::steady_clock;

double WallSeconds(WallClock::time_point t) {
    return std::chrono::duration<double>(t.time_since_epoch()).count();
}

std::size_t CountValid(const geometry::Scan3D& scan) {
    return static_cast<std::size_t>(std::count(scan.valid.begin(), scan.valid.end(), 1));
}

}  // namespace

std::vector<std::string> Validate(const SensorNodeConfig& c) {
    std::vector<std::string> errors = control::ValidateTimeScale(c.time_scale);
    if (c.sensor_id.empty()) errors.emplace_back("sensor_id must not be empty");
    if (!(c.input_timeout_s > 0.0) || !std::isfinite(c.input_timeout_s)) {
        errors.emplace_back("input_timeout_s must be positive");
    }
    return errors;
}

SensorNode::SensorNode(dds::Participant& participant, std::unique_ptr<ScannerBackend> backend,
                       const SensorNodeConfig& config)
    : backend_(std::move(backend)),
      config_(config),
      inputs_(backend_->Inputs()),
      scans_(participant, dds::topics::kScan),
      statuses_(participant, dds::topics::kScanStatus),
      requests_(participant, dds::topics::kScanRequest),
      liveliness_([this](std::stop_token stop) {
          while (!stop.stop_requested()) {
              if (statuses_.get().assert_liveliness() != dds::ReturnCode::RETCODE_OK) {
                  spdlog::warn("ariadne/scan_status: assert_liveliness failed");
              }
              std::this_thread::sleep_for(std::chrono::milliseconds(300));
          }
      }) {
    if (inputs_.true_pose) {
        dds::ReaderOptions<idl::GroundTruthPose, idl::GroundTruthPose> options;
        options.on_value = [this](const idl::GroundTruthPose& p, const dds::SampleMeta&) {
            const double stamp = conversions::FromIdlTime(p.stamp());
            {
                std::lock_guard lock(mutex_);
                if (!true_pose_ || stamp >= true_pose_->stamp_s) {
                    true_pose_ = StampedPose{conversions::FromIdl(p.world_pose()), stamp};
                }
                clock_s_ = std::max(clock_s_, stamp);
            }
            inputs_changed_.notify_all();
        };
        true_poses_ = dds::MakeReader(
            participant, dds::topics::kGroundTruthPose,
            [](const idl::GroundTruthPose& p) { return conversions::Validated(p); }, options);
    }
    if (inputs_.odometry) {
        dds::ReaderOptions<idl::Odometry, idl::Odometry> options;
        options.on_value = [this](const idl::Odometry& o, const dds::SampleMeta&) {
            const double stamp = conversions::FromIdlTime(o.stamp());
            {
                std::lock_guard lock(mutex_);
                if (!odometry_ || stamp >= odometry_->stamp_s) {
                    odometry_ = StampedPose{conversions::FromIdl(o.odom_pose()), stamp};
                }
                clock_s_ = std::max(clock_s_, stamp);
            }
            inputs_changed_.notify_all();
        };
        odometry_reader_ = dds::MakeReader(
            participant, dds::topics::kOdometry,
            [](const idl::Odometry& o) { return conversions::Validated(o); }, options);
    }
}

void SensorNode::Run() {
    while (!dds::ShutdownRequested()) ServePending(std::chrono::milliseconds(200));
    spdlog::info("SHUTDOWN requests={} scans={} rejected={} failed={} duplicates={}",
                 stats_.requests, stats_.scans, stats_.rejected, stats_.failed, stats_.duplicates);
}

void SensorNode::ServePending(std::chrono::milliseconds wait) {
    for (const auto& received : requests_.Wait(wait)) {
        if (dds::ShutdownRequested()) return;
        Serve(received.value);
    }
}

void SensorNode::ObserveStamp(double stamp_s) {
    std::lock_guard lock(mutex_);
    clock_s_ = std::max(clock_s_, stamp_s);
}

double SensorNode::Clock() const {
    std::lock_guard lock(mutex_);
    return clock_s_;
}

std::string SensorNode::CollectInputs(AcquireRequest& request) {
    const auto deadline =
        WallClock::now() + std::chrono::duration_cast<WallClock::duration>(
                               std::chrono::duration<double>(config_.input_timeout_s));
    std::unique_lock lock(mutex_);
    const auto have_all = [&] {
        return (!inputs_.true_pose || true_pose_) && (!inputs_.odometry || odometry_);
    };
    while (!have_all() && WallClock::now() < deadline && !dds::ShutdownRequested()) {
        // Short waits so that a shutdown is seen promptly.
        inputs_changed_.wait_for(lock, std::chrono::milliseconds(100));
    }
    std::string missing;
    if (inputs_.true_pose && !true_pose_) {
        missing = "no true pose on " + std::string(dds::topics::kGroundTruthPose.name) +
                  " (the sim backend casts its rays from the simulation's ground truth, which "
                  "ariadne-motor's simulated drive publishes)";
    } else if (inputs_.odometry && !odometry_) {
        missing = "no odometry on " + std::string(dds::topics::kOdometry.name) +
                  " (every scan carries the odometry pose it was taken at)";
    }
    if (!missing.empty()) {
        char within[48];
        std::snprintf(within, sizeof(within), " within %.1f s", config_.input_timeout_s);
        return missing + within;
    }
    if (inputs_.true_pose) request.T_world_robot = true_pose_;
    if (inputs_.odometry) request.T_odom_robot = odometry_;
    return {};
}

void SensorNode::Status(std::uint64_t request_id, double stamp_s, idl::ScanState state,
                        const std::string& reason) {
    idl::ScanStatus status;
    status.request_id(request_id);
    status.stamp(conversions::ToIdlTime(stamp_s));
    status.state(state);
    status.reason(reason);
    (void)statuses_.Write(status);  // a failure is logged once by the writer
}

void SensorNode::Reject(std::uint64_t request_id, double stamp_s, const std::string& reason,
                        bool end_of_recording) {
    ++stats_.rejected;
    spdlog::warn("{} request={} reason=\"{}\"", end_of_recording ? "END_OF_RECORDING" : "REJECTED",
                 request_id, reason);
    Status(request_id, stamp_s, idl::SCAN_REJECTED, reason);
}

void SensorNode::Fail(std::uint64_t request_id, double stamp_s, const std::string& reason) {
    ++stats_.failed;
    spdlog::error("FAILED request={} reason=\"{}\"", request_id, reason);
    Status(request_id, stamp_s, idl::SCAN_FAILED, reason);
}

void SensorNode::Serve(const idl::ScanRequest& raw) {
    const std::uint64_t id = raw.request_id();
    if (!served_.insert(id).second) {
        ++stats_.duplicates;
        spdlog::debug("request {} was served already: ignored", id);
        return;
    }
    ++stats_.requests;
    const auto validated = conversions::Validated(raw);
    if (!validated.ok()) return Reject(id, Clock(), validated.error, false);
    AcquireRequest request;
    request.request_id = id;
    request.points_per_slice = raw.points_per_slice();
    request.slices = raw.slices();
    request.sequence = sequence_;
    ObserveStamp(conversions::FromIdlTime(raw.stamp()));
    if (const std::string missing = CollectInputs(request); !missing.empty()) {
        return Reject(id, Clock(), missing, false);
    }
    if (const Admission admission = backend_->Admit(request); !admission.ok()) {
        return Reject(id, Clock(), admission.reason,
                      admission.status == AcquireStatus::kEndOfRecording);
    }
    // The clock now includes the request's stamp and every pose stamp received.
    const double stamp_start_s = Clock();
    const auto wall_start = WallClock::now();
    Status(id, stamp_start_s, idl::SCAN_ACCEPTED, "");
    Publish(raw, backend_->Acquire(request), stamp_start_s, wall_start);
}

void SensorNode::Publish(const idl::ScanRequest& request, AcquireResult result,
                         double stamp_start_s, WallClock::time_point wall_start) {
    const std::uint64_t id = request.request_id();
    if (!result.ok()) {
        // Admit said yes, so this is a scan that started and broke (or a backend that refuses
        // only now, reported as it says).
        if (result.status != AcquireStatus::kFailed) {
            return Reject(id, stamp_start_s, result.reason,
                          result.status == AcquireStatus::kEndOfRecording);
        }
        return Fail(id, stamp_start_s, result.reason);
    }
    conversions::ScanMessage message{std::move(result.scan), id, config_.sensor_id};
    geometry::Scan3D& scan = message.scan;
    scan.sequence = sequence_;
    scan.stamp_start_s = stamp_start_s;
    scan.stamp_end_s = stamp_start_s + result.acquisition_time_s;
    // Pace the acquisition: its sim duration takes duration / time_scale of wall time.
    control::SimPacer pacer(config_.time_scale);
    pacer.Anchor(stamp_start_s, WallSeconds(wall_start));
    const double sleep_s = pacer.SleepFor(scan.stamp_end_s, WallSeconds(WallClock::now()));
    if (!dds::SleepUnlessShutdown(std::chrono::milliseconds(std::llround(sleep_s * 1e3)))) {
        return Fail(id, stamp_start_s, "the sensor was shut down during the scan");
    }
    const dds::WriteResult written = scans_.Write(conversions::ToIdl(message));
    if (!written) return Fail(id, scan.stamp_end_s, "writing the scan failed: " + written.error);
    ++sequence_;
    ++stats_.scans;
    ObserveStamp(scan.stamp_end_s);
    spdlog::info(
        "SCAN request={} sequence={} grid={}x{} valid={} stamp_start={:.3f} "
        "stamp_end={:.3f} {}",
        id, scan.sequence, scan.geometry.points_per_slice, scan.geometry.slices, CountValid(scan),
        scan.stamp_start_s, scan.stamp_end_s, result.note);
    Status(id, scan.stamp_end_s, idl::SCAN_COMPLETED, "");
}

}  // namespace ariadne::components::sensor
