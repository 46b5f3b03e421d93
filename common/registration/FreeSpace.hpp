#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

namespace ariadne::registration {

/// Settings of the free-space check (CheckFreeSpace). Distances in metres, angles in radians.
struct FreeSpaceConfig {
    bool enabled = true;  ///< off: the check is not run (FreeSpaceCheck::available = false)
    double bin_rad = 0.017453292519943295;  ///< direction bins of the source's range image, rad
    /// A target point contradicts the source when it is nearer to the source's scanner than every
    /// return in its direction bin and the 8 around it by more than this, m.
    double margin_m = 0.3;
    double min_range_m = 0.2;  ///< target points nearer to the source's scanner are ignored, m
    /// The registration is rejected (IcpStatus::kInconsistent) when more than this share of the
    /// target points in the source's view contradicts it.
    double max_violation_fraction = 0.02;
    std::size_t min_points_in_view = 50;  ///< fewer target points in view: no verdict
};

/// Checks a free-space configuration; one message per problem (empty when valid).
std::vector<std::string> Validate(const FreeSpaceConfig& config);

/// What a scanner saw around its viewpoint: for each direction bin (azimuth x elevation of
/// bin_rad) the nearest range of its returns, m. Built from the scan's points in its own (source)
/// frame and the scanner's origin there. Owns its data.
class SourceRangeImage {
  public:
    SourceRangeImage(const std::vector<Eigen::Vector3d>& points_source,
                     const Eigen::Vector3d& viewpoint_source, double bin_rad);

    /// The scanner's origin in the source frame, m.
    const Eigen::Vector3d& viewpoint() const { return viewpoint_; }
    /// The nearest range over the bin of `direction` (unit, source frame) and its 8 neighbours;
    /// negative when that bin holds no return (nothing known).
    double NearestAround(const Eigen::Vector3d& direction) const;
    /// The farthest range in the bin of `direction` alone; negative when it holds no return.
    double Farthest(const Eigen::Vector3d& direction) const;

  private:
    int Bin(const Eigen::Vector3d& direction, int& row, int& column) const;
    Eigen::Vector3d viewpoint_;
    double bin_rad_;
    int rows_ = 0, columns_ = 0;
    std::vector<float> nearest_;   // per bin, -1 = no return
    std::vector<float> farthest_;  // per bin, -1 = no return
    std::vector<float> around_;   // min over the bin and its neighbours with returns
};

/// Result of CheckFreeSpace.
struct FreeSpaceCheck {
    bool available = false;        ///< run, with at least min_points_in_view target points in view
    std::size_t points_in_view = 0;  ///< target points in bins where the source saw something
    std::size_t violations = 0;      ///< ... that lie in the space the source saw empty
    /// ... that lie on what the source saw: not in front of it, and within the margin of the
    /// farthest return of their bin (farther ones are hidden behind what it saw)
    std::size_t confirmed = 0;
    /// violations / (violations + confirmed): the share of the target the source could see
    /// (not hidden behind its surfaces) that contradicts it.
    double contradiction = 0.0;
    double violation_fraction = 0.0;  ///< violations / points_in_view
};

/// Free-space consistency of a registration: the target's points (target frame, m), placed in
/// the source frame by T_target_source^-1, must not lie where the source's scanner saw through.
/// A correct pose leaves only noise there (edges, mixed pixels); a wrong local minimum puts
/// target surfaces in the source's line of sight (e.g. the walls beside a door it looked through).
FreeSpaceCheck CheckFreeSpace(const SourceRangeImage& source_view,
                              const std::vector<Eigen::Vector3d>& target_points,
                              const std::vector<Eigen::Vector3d>& target_normals,
                              const Eigen::Isometry3d& T_target_source,
                              const FreeSpaceConfig& config);

}  // namespace ariadne::registration
