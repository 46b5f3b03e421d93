#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/Polygon2.hpp"
#include "world/World.hpp"

namespace ariadne::world {

/// Which free regions of a horizontal cut to keep.
enum class FreeRegion : std::uint8_t {
    kReachable,    ///< the connected free region that contains the seed (default: robot start)
    kAllEnclosed,  ///< every free region enclosed by obstacles (not the outside of the building)
    kAll,          ///< everything not occupied within the world's extent plus margin_m
};

/// What to cut: obstacles that reach into the band [z_min_m, z_max_m] occupy the plane
/// (z_min = z_max cuts at one height). Defaults: the paper's 0.5 m +- 0.05 m slice.
struct FreeSpaceConfig {
    double z_min_m = 0.45;  ///< bottom of the band, m
    double z_max_m = 0.55;  ///< top of the band, m
    FreeRegion region = FreeRegion::kReachable;
    std::optional<Eigen::Vector2d>
        seed_xy;                     ///< seed of kReachable, world frame; default robot start
    double mesh_thickness_m = 0.01;  ///< width given to mesh triangles' cross-sections, m
    double margin_m = 1.0;           ///< frame around the obstacles' extent (kAll), m
};

/// Checks a configuration; one message per violated constraint.
std::vector<std::string> Validate(const FreeSpaceConfig& config);

/// The true free space of a horizontal band, world frame, m. Polygons have counter-clockwise
/// outer rings and clockwise holes; every edge is labelled kSeen (a true obstacle boundary).
struct FreeSpaceResult {
    std::vector<geometry::LabeledPolygon> free;       ///< the selected free regions
    std::vector<geometry::LabeledPolygon> obstacles;  ///< union of the obstacles' cross-sections
    double free_area_m2 = 0.0;                        ///< area of `free`
    std::string error;                                ///< set when nothing could be selected
};

/// Cuts every object's solids (walls pieces: openings are free between their bottom and top;
/// table tops and legs each at their own heights; pillars as 1 mm polygons) and mesh triangles
/// (their part inside the band, projected and widened by mesh_thickness_m) with the band and
/// subtracts their union (Clipper, 0.1 mm grid) from the plane.
FreeSpaceResult ComputeFreeSpace(const World& world, const FreeSpaceConfig& config = {});

/// A raster of free cells, world frame: cell (col, row) spans
/// [origin + (col, row) * resolution, origin + (col + 1, row + 1) * resolution].
struct FreeSpaceRaster {
    Eigen::Vector2d origin_xy = Eigen::Vector2d::Zero();  ///< lower-left corner of cell (0, 0), m
    double resolution_m = 0.05;                           ///< cell size, m
    int cols = 0;
    int rows = 0;
    std::vector<std::uint8_t> free;  ///< row-major from row 0 (lowest y); 1 = cell centre is free

    /// True when the cell containing p is free (false outside the raster).
    bool IsFree(const Eigen::Vector2d& p) const;
    /// Number of free cells times the cell area, m^2.
    double FreeArea() const;
};

/// Rasterizes polygons (e.g. FreeSpaceResult::free): a cell is free when its centre is inside a
/// polygon (even-odd over all rings). The raster covers the polygons' extent.
FreeSpaceRaster Rasterize(const std::vector<geometry::LabeledPolygon>& polygons,
                          double resolution_m);

}  // namespace ariadne::world
