#pragma once

// Synthetic indoor scenes for the mapping tests: vertical walls between floor and ceiling, scanned
// by the pitched 2D scanner model of geometry/Scan3D.hpp, with analytic ground truth.

#include <Eigen/Core>
#include <optional>
#include <random>
#include <vector>

#include "geometry/PointCloud.hpp"
#include "geometry/Pose2.hpp"
#include "geometry/Scan3D.hpp"
#include "mapping/MappingConfig.hpp"
#include "mapping/Slice.hpp"

namespace ariadne::mapping::test {

/// A vertical wall over the floor segment a-b from z_min to z_max, map frame, m.
struct Wall {
    Eigen::Vector2d a = Eigen::Vector2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    double z_min_m = 0.0;
    double z_max_m = 2.5;
};

/// Walls plus a floor (z = 0) and a ceiling.
struct Scene {
    std::vector<Wall> walls;
    double ceiling_m = 2.5;
};

/// Adds the closed polyline `corners` (in order) as walls.
void AddLoop(Scene& scene, const std::vector<Eigen::Vector2d>& corners);
/// A rectangular pillar centred at c with half extents h.
void AddPillar(Scene& scene, const Eigen::Vector2d& c, const Eigen::Vector2d& h);

/// Distance along the unit ray o + t d to the first wall, floor or ceiling, if within max_range.
std::optional<double> CastRay(const Scene& scene, const Eigen::Vector3d& o,
                              const Eigen::Vector3d& d, double max_range_m);

/// Points (map frame, valid returns only) of a scan by `geometry` on a robot at T_map_robot, with
/// Gaussian range noise of sigma_m.
geometry::PointCloud SimulateScan(const Scene& scene, const geometry::Pose2& T_map_robot,
                                  const geometry::ScannerGeometry& geometry, double sigma_m,
                                  std::mt19937& rng);

/// A slice measured directly by a horizontal 2D scanner at the viewpoint: `rays` rays evenly over
/// the fan, Gaussian range noise sigma_m.
Slice2D SimulateSlice(const Scene& scene, const SliceViewpoint& viewpoint, int rays, double sigma_m,
                      std::mt19937& rng, double max_range_m = 30.0);

/// Ground truth of what a pitched scanner sees of the walls in the band `spec`, from sampling the
/// walls every `step_m`: a wall sample is in view when it lies in front of the scanner, no other
/// wall blocks the line of sight in the plane, and some pitch in the scanner's range sends a ray
/// through the sample within the band (the ray model of geometry/Scan3D.hpp).
struct InView {
    double length_m = 0.0;                   ///< wall length in view
    std::vector<Eigen::Vector2d> samples_m;  ///< the samples in view, map frame
};
InView WallsInView(const Scene& scene, const geometry::Pose2& T_map_robot,
                   const geometry::ScannerGeometry& geometry, const SliceSpec& spec,
                   double max_range_m, double step_m = 0.02);

/// Area of the ideal scan polygon: the scanner position and the in-view samples joined in the
/// order of their bearing (a fine polygon through the true walls).
double IdealPolygonArea(const InView& in_view, const SliceViewpoint& viewpoint);

}  // namespace ariadne::mapping::test
