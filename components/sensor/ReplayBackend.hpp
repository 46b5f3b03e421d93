#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ScannerBackend.hpp"
#include "io/RecordedScan.hpp"
#include "io/UosDirectory.hpp"
#include "laser_sim/LaserSimConfig.hpp"

namespace ariadne::components::sensor {

/// The reason of every request after the last recorded scan starts with this.
inline constexpr const char* kEndOfRecording = "end of recording";

/// Where the recording is and how to read it.
struct ReplayBackendConfig {
    std::filesystem::path dir;         ///< folder of scanNNN.3d + scanNNN.pose
    io::RecordedScanConfig recording;  ///< grid, validity thresholds, origin height, tilt
    /// Acquisition-time model applied to the recorded grid (slice_time_1deg_s per slice at 1
    /// deg resolution + scan_overhead_s): the sim time a replayed scan takes.
    laser_sim::LaserSimConfig timing;
};

/// Serves recorded 3DTK uos scans (3DTK's own data sets, or the scans/ folder Ariadne writes)
/// in the order of their numbers, one per request, whatever resolution was asked for; every
/// scan carries its .pose as odometry (planar part; see io::RecordedScan for z, roll, pitch).
/// After the last one every request gets kEndOfRecording ("end of recording: ..."). A scan file
/// that cannot be read gets kFailed and is skipped, so the next request gets the next scan.
class ReplayBackend final : public ScannerBackend {
  public:
    struct CreateResult {
        std::unique_ptr<ReplayBackend> backend;
        std::vector<std::string> errors;
    };
    /// Lists the folder and reads every .pose up front, so that a broken recording is refused
    /// at startup; the .3d files are read one per request.
    static CreateResult Create(const ReplayBackendConfig& config);

    std::string Name() const override { return "replay"; }
    std::string Describe() const override;
    BackendInputs Inputs() const override { return {false, false}; }
    /// kEndOfRecording once every scan was served.
    Admission Admit(const AcquireRequest& request) override;
    AcquireResult Acquire(const AcquireRequest& request) override;

    /// Scans not served yet.
    std::size_t Remaining() const { return scans_.size() - next_; }

  private:
    ReplayBackend(ReplayBackendConfig config, std::vector<io::UosDirectoryEntry> scans);
    std::string Summary(const io::RecordedScan& recorded, const AcquireRequest& request,
                        const io::UosDirectoryEntry& entry) const;

    ReplayBackendConfig config_;
    std::vector<io::UosDirectoryEntry> scans_;
    std::size_t next_ = 0;
};

}  // namespace ariadne::components::sensor
