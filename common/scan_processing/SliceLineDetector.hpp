#pragma once

#include <Eigen/Core>
#include <vector>

#include "scan_processing/PlaneFit.hpp"
#include "scan_processing/ScanProcessingConfig.hpp"
#include "scan_processing/SliceProfile.hpp"

namespace ariadne::scan_processing {

/// A straight line found in one slice: a run of consecutive returns [first_ray, last_ray] of
/// slice `slice` (every valid return of the slice between them belongs to it). Frame: the frame
/// of the profile it came from (robot frame; the level frame after ScanProcessor levels it).
struct SliceLine {
    int slice = 0;                                    ///< slice index in the scan
    int first_ray = 0;                                ///< ray of the first point
    int last_ray = 0;                                 ///< ray of the last point
    int num_points = 0;                               ///< returns on the line
    Eigen::Vector3d start = Eigen::Vector3d::Zero();  ///< first point projected onto the line, m
    Eigen::Vector3d end = Eigen::Vector3d::Zero();    ///< last point projected onto the line, m
    double rms_m = 0.0;                               ///< RMS distance of its points to the line
    double max_range_m = 0.0;                         ///< farthest return on the line, m
    geometry::PointMoments moments;                   ///< of its points, for plane fits
    int surface = -1;                                 ///< surface it was merged into, -1: none

    double Length() const { return (end - start).norm(); }
};

/// Finds the lines of one slice at a time, so that it can run while the scan is acquired:
/// adaptive breakpoints split the ordered profile into runs of one surface (Borges & Aldon),
/// iterative end-point fit splits each run at corners with a range-adaptive threshold, and
/// neighbouring pieces that still fit one line are merged again (split-and-merge).
class SliceLineDetector {
  public:
    /// azimuth_step_rad: angle between neighbouring rays (RayModel::AzimuthStepRad()).
    SliceLineDetector(const LineDetectionConfig& config, double azimuth_step_rad);

    /// The lines of one slice, in ray order.
    std::vector<SliceLine> Detect(const SliceProfile& profile) const;

  private:
    struct Range {
        int first = 0;  // index into the profile's points, inclusive
        int last = 0;   // inclusive
    };

    std::vector<Range> Breakpoints(const SliceProfile& profile) const;
    void Split(const SliceProfile& profile, Range range, std::vector<Range>& out) const;
    std::vector<Range> MergeCollinear(const SliceProfile& profile,
                                      const std::vector<Range>& pieces) const;
    bool FitsOneLine(const SliceProfile& profile, Range range) const;
    bool MakeLine(const SliceProfile& profile, Range range, SliceLine& line) const;
    double SplitThreshold(double range_m) const;

    LineDetectionConfig config_;
    double azimuth_step_rad_;
    std::vector<double> breakpoint_factor_;  // per ray gap, see Breakpoints
};

}  // namespace ariadne::scan_processing
