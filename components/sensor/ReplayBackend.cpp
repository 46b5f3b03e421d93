#include "ReplayBackend.hpp"

#include <cstdio>

#include "geometry/Angles.hpp"
#include "io/UosReader.hpp"

namespace ariadne::components::sensor {

ReplayBackend::CreateResult ReplayBackend::Create(const ReplayBackendConfig& config) {
    CreateResult result;
    for (const std::string& e : io::Validate(config.recording))
        result.errors.push_back("replay: " + e);
    for (const std::string& e : laser_sim::Validate(config.timing)) {
        result.errors.push_back("scanner timing: " + e);
    }
    io::UosDirectoryListing listing = io::ListUosDirectory(config.dir);
    if (!listing.ok()) result.errors.push_back(listing.error);
    for (const io::UosDirectoryEntry& entry : listing.scans) {
        const io::UosPoseReadResult pose = io::ReadUosPose(entry.pose_path);
        if (!pose.ok()) result.errors.push_back(pose.error);
    }
    if (!result.errors.empty()) return result;
    result.backend.reset(new ReplayBackend(config, std::move(listing.scans)));
    return result;
}

ReplayBackend::ReplayBackend(ReplayBackendConfig config, std::vector<io::UosDirectoryEntry> scans)
    : config_(std::move(config)), scans_(std::move(scans)) {}

std::string ReplayBackend::Describe() const {
    char height[32];
    std::snprintf(height, sizeof(height), "%.3f", config_.recording.origin_height_m);
    return "replay: " + std::to_string(scans_.size()) + " scans in " + config_.dir.string() + " (" +
           scans_.front().scan_path.filename().string() + " .. " +
           scans_.back().scan_path.filename().string() + "), origin height " + height +
           " m, tilt " +
           (config_.recording.absorb_tilt ? "absorbed into the cell points" : "dropped");
}

std::string ReplayBackend::Summary(const io::RecordedScan& recorded, const AcquireRequest& request,
                                   const io::UosDirectoryEntry& entry) const {
    const geometry::ScannerGeometry& g = recorded.scan.geometry;
    char text[400];
    std::snprintf(
        text, sizeof(text),
        "%s: %dx%d cells (%zu invalid), odometry (%.3f, %.3f, %.2f deg); the planar pose "
        "%s z %.3f m, roll %.2f deg, pitch %.2f deg",
        entry.scan_path.filename().c_str(), g.points_per_slice, g.slices, recorded.invalid_cells,
        recorded.scan.T_odom_robot.x_m, recorded.scan.T_odom_robot.y_m,
        geometry::RadToDeg(recorded.scan.T_odom_robot.yaw_rad),
        config_.recording.absorb_tilt ? "leaves to the cell points" : "drops", recorded.z_m,
        geometry::RadToDeg(recorded.roll_rad), geometry::RadToDeg(recorded.pitch_rad));
    std::string note = text;
    if (g.points_per_slice != request.points_per_slice || g.slices != request.slices) {
        note += "; the recorded grid, not the requested " +
                std::to_string(request.points_per_slice) + "x" + std::to_string(request.slices);
    }
    return note;
}

Admission ReplayBackend::Admit(const AcquireRequest& /*request*/) {
    if (next_ < scans_.size()) return {};
    return {AcquireStatus::kEndOfRecording,
            std::string(kEndOfRecording) + ": all " + std::to_string(scans_.size()) + " scans of " +
                config_.dir.string() + " were served (the last was " +
                scans_.back().scan_path.filename().string() + ")"};
}

AcquireResult ReplayBackend::Acquire(const AcquireRequest& request) {
    if (const Admission admission = Admit(request); !admission.ok()) {
        return AcquireResult::Error(admission.status, admission.reason);
    }
    const io::UosDirectoryEntry& entry = scans_[next_++];
    const io::UosScan uos = io::ReadUosScan(entry.scan_path);  // drops nothing: every cell kept
    if (!uos.ok()) return AcquireResult::Error(AcquireStatus::kFailed, uos.error);
    io::RecordedScan recorded =
        io::ToRecordedScan(uos, entry.scan_path.string(), config_.recording);
    if (!recorded.ok()) return AcquireResult::Error(AcquireStatus::kFailed, recorded.error);
    laser_sim::LaserSimConfig timing = config_.timing;
    timing.geometry = recorded.scan.geometry;
    std::string note = Summary(recorded, request, entry);
    return AcquireResult::Ok(std::move(recorded.scan), laser_sim::AcquisitionTimeS(timing),
                             std::move(note));
}

}  // namespace ariadne::components::sensor
