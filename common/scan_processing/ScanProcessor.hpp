#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/PointCloud.hpp"
#include "geometry/Scan3D.hpp"
#include "scan_processing/ScanProcessingConfig.hpp"
#include "scan_processing/ScanProcessingResult.hpp"
#include "scan_processing/SliceLineDetector.hpp"
#include "scan_processing/SliceProfile.hpp"
#include "scan_processing/SurfaceMerger.hpp"

namespace ariadne::scan_processing {

/// Checks that a scan's grid can be processed: geometry, sizes of the per-cell and per-slice
/// arrays, finite slice pitches. Non-finite returns are not errors (they are dropped and
/// counted). Returns one message per problem, naming the field.
std::vector<std::string> ValidateScanStructure(const geometry::Scan3D& scan);

/// The whole chain of the paper's scan processing, fed slice by slice so that line detection
/// and surface merging run while the scanner nods: Begin(scan buffer), AddSlice(buffer, s) as
/// each slice completes (increasing s), Finish(buffer) once the scan is complete, which levels
/// onto the floor, classifies surfaces and segments objects. Not thread-safe; reusable.
class ScanProcessor {
  public:
    /// Precondition: Validate(config) is empty (ProcessScan checks it).
    explicit ScanProcessor(const ScanProcessingConfig& config);

    /// Starts a scan into the given buffer; returns the structural errors (empty: started).
    std::vector<std::string> Begin(const geometry::Scan3D& scan);

    /// Processes slice `slice` of the buffer (its cells and slice_pitch_rad must be final).
    /// Slices must arrive in increasing order; others are ignored with a warning.
    void AddSlice(const geometry::Scan3D& scan, int slice);

    /// Ends the scan: levelling, classification, segmentation and reduction.
    ScanProcessingResult Finish(const geometry::Scan3D& scan);

  private:
    // Merged surfaces, floor and levelling, descriptions and classes (Finish's first half).
    void BuildSurfaces(const geometry::Scan3D& scan, ScanProcessingResult& result);

    ScanProcessingConfig config_;
    std::optional<RayModel> rays_;
    std::unique_ptr<SliceLineDetector> detector_;
    std::unique_ptr<SurfaceMerger> merger_;
    std::vector<Eigen::Vector3f> cell_points_;  // robot frame, NaN where no return
    std::vector<int> cell_line_;                // line per cell, -1
    int lines_so_far_ = 0;
    int last_slice_ = -1;
    ScanStatistics stats_;
    std::vector<std::string> warnings_;
};

/// Runs the chain on a complete scan. Bad input gives ok = false with errors, never a throw.
ScanProcessingResult ProcessScan(const geometry::Scan3D& scan, const ScanProcessingConfig& config);

/// Runs the chain on an unorganised robot-frame cloud of one scan, first binned onto the grid
/// of `geometry` (OrganiseCloud).
ScanProcessingResult ProcessCloud(const geometry::PointCloud& cloud_robot,
                                  const geometry::ScannerGeometry& geometry,
                                  const ScanProcessingConfig& config);

}  // namespace ariadne::scan_processing
