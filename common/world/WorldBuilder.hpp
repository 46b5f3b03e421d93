#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geometry/Polygon2.hpp"
#include "geometry/Pose2.hpp"
#include "world/World.hpp"

namespace ariadne::world {

/// Name and reflectance any object may carry; empty name = "<kind>_<index>", no reflectance =
/// the world's default.
struct ObjectInfo {
    std::string name;
    std::optional<double> reflectance;
};

/// A door or window cut through segment `segment` of a wall polyline (world-format.md).
struct WallOpening {
    int segment = 0;        ///< segment i runs from points[i] to points[i+1]
    double offset_m = 0.0;  ///< start of the opening, measured from points[i] along the segment
    double width_m = 0.0;
    double bottom_m = 0.0;
    double top_m = 0.0;
};

/// Vertical slabs centred on a polyline, mitred at its corners, world frame.
struct WallsSpec {
    std::vector<Eigen::Vector2d> points;
    bool closed = false;
    double height_m = 0.0;
    double thickness_m = 0.0;
    std::vector<WallOpening> openings;
};

/// A solid box: centre (of the box, z included), full sizes, yaw counter-clockwise.
struct BoxSpec {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    double yaw_deg = 0.0;
};

/// A vertical solid cylinder from bottom to top.
struct CylinderSpec {
    Eigen::Vector2d center = Eigen::Vector2d::Zero();
    double radius_m = 0.0;
    double bottom_m = 0.0;
    double top_m = 0.0;
};

/// A vertical extrusion of a simple polygon (either orientation).
struct PrismSpec {
    geometry::Ring2 polygon;
    double bottom_m = 0.0;
    double top_m = 0.0;
};

/// A standing table: a top of size x size at `height` (upper face), four round legs standing
/// `leg_inset` inside each edge of the top, from the floor to the top's lower face.
struct TableSpec {
    Eigen::Vector2d center = Eigen::Vector2d::Zero();
    Eigen::Vector2d size = Eigen::Vector2d::Zero();
    double height_m = 0.0;
    double top_thickness_m = 0.0;
    double leg_radius_m = 0.0;
    double leg_inset_m = 0.0;
    double yaw_deg = 0.0;
};

/// Triangles in the mesh file's own frame and how to place them (world-format.md `mesh`).
struct MeshSpec {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    double scale = 1.0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double yaw_deg = 0.0;
    bool y_up = false;  ///< file modelled y-up: (x, y, z) becomes (x, -z, y) before scaling
};

/// A decoded occupancy map: cell (col, row) with row 0 the image's top row, as map_server.
struct OccupancyMapSpec {
    int width = 0;
    int height_px = 0;
    std::vector<std::uint8_t> occupied;  ///< row-major, 1 = occupied
    double resolution_m = 0.05;          ///< metres per pixel
    Eigen::Vector3d origin =
        Eigen::Vector3d::Zero();  ///< x, y (m), yaw (deg) of the lower-left pixel
    double height_m = 0.0;        ///< extrusion height of occupied pixels
};

/// Builds a world in code with exactly the geometry the loader builds from a file. Does not
/// validate: give it what world-format.md allows (LoadWorld* checks files before building).
class WorldBuilder {
  public:
    WorldBuilder(std::string name, const geometry::Pose2& robot_start);

    void SetDescription(std::string description) { world_.description = std::move(description); }
    void SetDefaultReflectance(double reflectance) { world_.default_reflectance = reflectance; }
    void SetFloor(bool has_floor) { world_.has_floor = has_floor; }
    void SetCeiling(std::optional<double> ceiling_m) { world_.ceiling_m = ceiling_m; }

    /// Each Add* returns the new object's index.
    int AddWalls(const WallsSpec& spec, const ObjectInfo& info = {});
    int AddBox(const BoxSpec& spec, const ObjectInfo& info = {});
    int AddCylinder(const CylinderSpec& spec, const ObjectInfo& info = {});
    int AddPrism(const PrismSpec& spec, const ObjectInfo& info = {});
    int AddTable(const TableSpec& spec, const ObjectInfo& info = {});
    int AddMesh(const MeshSpec& spec, const ObjectInfo& info = {});
    int AddOccupancyMap(const OccupancyMapSpec& spec, const ObjectInfo& info = {});

    /// Appends floor and ceiling objects and hands the world over (the builder is spent).
    World Finish();

  private:
    WorldObject& NewObject(ObjectKind kind, const ObjectInfo& info);
    void AddSolids(WorldObject& object, int segments_per_circle = 0);

    World world_;
    int file_objects_ = 0;
    std::vector<bool> uses_default_reflectance_;  ///< per object: reflectance set at Finish()
};

/// Tolerance of the cylinders' polygonal approximation in the triangles and cuts, m.
inline constexpr double kCircleMaxErrorM = 0.001;

}  // namespace ariadne::world
