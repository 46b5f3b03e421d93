#pragma once

#include <Eigen/Core>
#include <vector>

#include "scan_processing/PlaneFit.hpp"
#include "scan_processing/ScanProcessingConfig.hpp"
#include "scan_processing/SliceLineDetector.hpp"

namespace ariadne::scan_processing {

/// A planar patch before classification: the lines merged into it and their joint moments.
struct MergedSurface {
    geometry::PointMoments moments;  ///< of every point of its lines
    std::vector<int> lines;          ///< indices into SurfaceMergeResult::lines, in slice order
};

/// What the merger hands on once a scan is complete.
struct SurfaceMergeResult {
    std::vector<SliceLine> lines;         ///< every line it was given; line.surface set or -1
    std::vector<MergedSurface> surfaces;  ///< surfaces of at least min_lines lines
};

/// Merges the lines of neighbouring slices into planar surfaces while the slices arrive in
/// order (Surmann/Nuechter: a line joins a surface when it overlaps the surface's lines of the
/// previous slices in ray index, lies close to them and keeps the merged plane fit tight).
/// Lines bridging two surfaces join them. Owns copies of the lines.
class SurfaceMerger {
  public:
    /// pitch_step_rad: angle between neighbouring slices (RayModel::PitchStepRad()).
    SurfaceMerger(const SurfaceMergeConfig& config, double pitch_step_rad);

    /// Consumes the lines of the next slice; slices must come in increasing order.
    /// origin: the slice's ray origin, in the frame of the lines.
    void AddSlice(int slice, const std::vector<SliceLine>& lines, const Eigen::Vector3d& origin);

    /// Ends the scan and returns the lines and surfaces; the merger is empty afterwards.
    SurfaceMergeResult Finish();

  private:
    struct Track {
        geometry::PointMoments moments;
        std::vector<int> lines;
        std::vector<int> ref_lines;  // lines of the latest slice before the current one
        std::vector<int> new_lines;  // lines of the current slice
        int ref_slice = -1;
        int parent = -1;         // union-find; -1 at a root
        bool has_plane = false;  // its lines span a plane of their own (not just one line)
        PlaneFit plane;          // fit of its moments, kept current
    };

    int Root(int track);
    void Place(int line, int slice, const Eigen::Vector3d& origin);
    bool Matches(const SliceLine& line, const Track& track, int slice,
                 const Eigen::Vector3d& origin, double& score) const;
    bool CanJoin(const Track& a, const Track& b, double range_m) const;
    void Join(int from, int into);
    static void UpdatePlane(Track& track);
    bool LiesOn(const SliceLine& line, const PlaneFit& plane, double bound) const;
    double RmsBound(double range_m) const;

    SurfaceMergeConfig config_;
    double pitch_step_rad_;
    double min_parallelism_;  // cos of max_line_angle_deg
    double sin_min_incidence_;
    std::vector<SliceLine> lines_;
    std::vector<Track> tracks_;
    std::vector<int> open_;  // root tracks that may still grow
};

}  // namespace ariadne::scan_processing
