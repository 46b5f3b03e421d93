#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/Pose2.hpp"
#include "geometry/Scan3D.hpp"
#include "laser_sim/LaserSimulator.hpp"
#include "scan_processing/ScanProcessingResult.hpp"
#include "world/World.hpp"

namespace ariadne::scan_processing::test {

/// Dense visible samples seen at a shallower grazing angle do not count as measurable (as for
/// the synthetic scenes: a laser spot there is smeared over more than 11 times its width).
inline constexpr double kSimMinGrazingDeg = 5.0;

/// How well the boxes of one result cover one world object.
struct WorldObjectCoverage {
    int index = -1;  ///< World::objects index
    std::string name;
    world::ObjectKind kind = world::ObjectKind::kBox;
    int scan_returns = 0;        ///< valid returns of the simulated scan on this object
    int scan_covered = 0;        ///< of them inside some box
    int dense_samples = 0;       ///< dense visible samples (rays 5x finer), grazing >= 5 deg
    int dense_covered = 0;       ///< of them inside some box
    double nearest_m = 0.0;      ///< nearest dense visible sample from the scanner, m (inf: none)
    /// The smallest footprint this scan can justify for the object (ResolutionFootprintArea),
    /// m^2; 0 when it has no dense visible sample.
    double resolution_area_m2 = 0.0;
    double resolution_range_m = 0.0;    ///< range of the representative ray that sets it, m
    bool footprint_in_one_box = false;  ///< bounding_box corners at z = 0 and its top in one box
    // Tables: dense samples on the top (within 6 cm of its height) and how many of them have
    // their whole column, from the floor up to the sample, inside one box.
    int top_samples = 0;
    int top_columns_covered = 0;
    bool top_fully_visible = false;  ///< visible top samples within 10 cm of all four corners

    double TopColumnFraction() const {
        return top_samples ? double(top_columns_covered) / top_samples : 1.0;
    }

    double ScanFraction() const { return scan_returns ? double(scan_covered) / scan_returns : 1.0; }
    double DenseFraction() const {
        return dense_samples ? double(dense_covered) / dense_samples : 1.0;
    }
};

/// How one box relates to the world.
struct WorldBoxVerdict {
    int majority_object = -1;         ///< World::objects index most of its cells hit (-1: none)
    bool majority_is_structure = false;  ///< that object is walls, floor or ceiling
    double structure_fraction = 0.0;  ///< fraction of its cells on walls, floor or ceiling
    double area_ratio = 0.0;  ///< box footprint area / summed bounding-box areas of its objects
    /// box footprint area / summed resolution footprints (resolution_area_m2) of its objects
    double resolution_ratio = 0.0;
    double excess_m = 0.0;    ///< farthest box corner from those objects' footprints, m
    std::vector<int> objects;  ///< objects with >= 10 % of their dense samples inside the box
};

struct WorldEvaluation {
    std::vector<WorldObjectCoverage> objects;  ///< every object but walls, floor and ceiling
    std::vector<WorldBoxVerdict> boxes;        ///< one per result.objects entry
};

/// The smallest footprint (m^2) a scan with the rays of `geometry` can justify for an object
/// whose footprint is `footprint_level` (level frame), seen by the ray of nominal pitch
/// `pitch_rad` and azimuth `azimuth_rad` at `range_m` (R_level_robot: the levelling's rotation):
/// where the object ends the scan only knows that the neighbouring ray passed it, so the edge
/// may lie anywhere up to that ray. Each side of the footprint moves out by `margin_m` plus the
/// horizontal gap to the neighbouring ray in azimuth (range * azimuth step) and the one in pitch
/// (range * pitch step), each projected on the side's normal.
double ResolutionFootprintArea(const geometry::OrientedBox& footprint_level,
                               const geometry::ScannerGeometry& geometry,
                               const Eigen::Matrix3d& R_level_robot, double pitch_rad,
                               double azimuth_rad, double range_m, double margin_m);

/// True for the kinds that are structure (walls, floor, ceiling), never objects.
bool IsStructure(world::ObjectKind kind);

/// Evaluates `result` of the simulated scan `sim` (cells labelled with World::objects indices).
/// Dense samples: rays of the scanner's geometry with `dense_factor` times more rays per slice
/// and slices, cast with the simulator's own ray caster from the true pose (noise-free).
/// Resolution footprints use `box_margin_m` (SegmentationConfig::box_margin_m) and, as the
/// representative ray of an object, that of its dense visible sample nearest to their centroid.
WorldEvaluation EvaluateWorld(const world::World& world, const laser_sim::LaserSimulator& sim,
                              const laser_sim::SimulatedScan& scan,
                              const ScanProcessingResult& result, int dense_factor,
                              double box_margin_m);

}  // namespace ariadne::scan_processing::test
