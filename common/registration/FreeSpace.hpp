#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

namespace ariadne::registration {

/// Settings of the free-space check of a registration (CheckFreeSpace, RejectIfContradicted).
/// Its margin is the registration's final correspondence distance (IcpConfig::
/// final_max_distance_m), the distance within which ICP itself calls two surfaces the same, but
/// at least min_margin_m.
struct FreeSpaceConfig {
    bool enabled = true;  ///< off: no check (FreeSpaceCheck::available stays false)
    double bin_rad = 0.017453292519943295;  ///< direction bins of the source's range image, rad
    double min_range_m = 0.2;  ///< target points nearer than this to the source's scanner: ignored
    /// Floor of the margin, m: real scans' noise and the scatter of correct poses (3DTK: 2 cm
    /// RMSE, references 1-4 deg apart) put correct surfaces up to ~0.1 m in front of each other.
    double min_margin_m = 0.1;
    /// The estimate is rejected (IcpStatus::kInconsistent) when more than this share of the
    /// target points the source could see contradicts it (FreeSpaceCheck::contradiction).
    /// Measured (docs/algorithms.md, "Free-space check"): at most 0.053 at correct poses (the
    /// mapper's replay of the real 3DTK scans; real pairs, synthetic scans and simulated
    /// missions lower), at least 0.130 in the two-rooms door case; a few wrong simulated
    /// mission estimates (0.062-0.067) lie below this limit and pass.
    double max_contradiction = 0.08;
    std::size_t min_visible_points = 50;  ///< fewer visible target points: no verdict
};

/// Checks a free-space configuration; one message per problem (empty when valid).
std::vector<std::string> Validate(const FreeSpaceConfig& config);

/// What a scanner saw around its viewpoint: for each direction bin (azimuth x elevation, bin_rad
/// each) the nearest and farthest range of its returns, m. Built from the scan's points in its
/// own (source) frame and the scanner's origin there. Owns its data (3 floats per bin, ~65000
/// bins at 1 deg), which Assign() reuses for the next scan.
class SourceRangeImage {
  public:
    SourceRangeImage(const std::vector<Eigen::Vector3d>& points_source,
                     const Eigen::Vector3d& viewpoint_source, double bin_rad);

    /// Rebuilds the image from another scan at the same bin_rad, reusing the bins' storage
    /// (ScanRegistrar does this once per scan instead of allocating a new image).
    void Assign(const std::vector<Eigen::Vector3d>& points_source,
                const Eigen::Vector3d& viewpoint_source);
    /// The bin size the image was built with, rad.
    double bin_rad() const { return bin_rad_; }

    /// The scanner's origin in the source frame, m.
    const Eigen::Vector3d& viewpoint() const { return viewpoint_; }
    /// The farthest range of any return, m (0 without returns).
    double max_range() const { return max_range_; }
    /// The nearest range over the bin of `direction` (unit, source frame) and its 8 neighbours,
    /// m; negative when that bin holds no return (nothing known there).
    double NearestAround(const Eigen::Vector3d& direction) const;
    /// The farthest range in the bin of `direction` alone, m; negative when it holds no return.
    double Farthest(const Eigen::Vector3d& direction) const;
    /// NearestAround and Farthest of one direction, from a single bin computation.
    struct Seen {
        double nearest_around_m;  ///< negative: no return in the bin
        double farthest_m;
    };
    Seen Look(const Eigen::Vector3d& direction) const;

  private:
    std::size_t Bin(const Eigen::Vector3d& direction) const;
    void NearestOfNeighbourhoods();
    Eigen::Vector3d viewpoint_;
    double bin_rad_;
    double max_range_ = 0.0;
    int rows_ = 0, columns_ = 0;
    std::vector<float> nearest_, farthest_;  // per bin, -1 = no return
    std::vector<float> around_;              // min of nearest_ over the bin and its neighbours
};

/// Result of CheckFreeSpace.
struct FreeSpaceCheck {
    bool available = false;      ///< run, with at least min_visible_points visible target points
    double margin_m = 0.0;       ///< the margin used, m
    std::size_t violations = 0;  ///< target points in the space the source saw through
    std::size_t confirmed = 0;   ///< target points on what the source saw (within the margin)
    /// violations / (violations + confirmed): the share of the target surfaces the source could
    /// see (not hidden behind what it saw) that contradicts the pose. 0 when not available.
    double contradiction = 0.0;
};

/// Free-space consistency of a registration. The target's points (target frame, m; with normals,
/// only those with a normal count: planar surfaces, not vegetation or clutter that rays pass
/// through) are placed in the source frame by T_target_source^-1. One in a direction where the
/// source saw something is a violation when nearer than every return of its bin and the 8 around
/// it by more than margin_m (the source's scanner looked through it), confirmed when within
/// margin_m of its bin's farthest return or nearer, and hidden (ignored) when farther. A correct
/// pose leaves noise there (edges, glass, moving objects); a wrong local minimum puts target
/// surfaces into the source's lines of sight, e.g. the walls beside a door it looked through.
FreeSpaceCheck CheckFreeSpace(const SourceRangeImage& source_view,
                              const std::vector<Eigen::Vector3d>& target_points,
                              const std::vector<Eigen::Vector3d>& target_normals,
                              const Eigen::Isometry3d& T_target_source, double margin_m,
                              const FreeSpaceConfig& config);

}  // namespace ariadne::registration
