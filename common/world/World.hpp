#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Polygon2.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::world {

/// What an object of the world is. kFloor and kCeiling are the implicit planes z = 0 and
/// z = ceiling, which the loader appends after the file's objects.
enum class ObjectKind : std::uint8_t {
    kWalls,
    kBox,
    kCylinder,
    kPrism,
    kTable,
    kMesh,
    kOccupancyMap,
    kFloor,
    kCeiling,
};

/// The kind's key in world files ("walls", "table", ...; "floor", "ceiling" for the planes).
std::string_view KindName(ObjectKind kind);

/// A vertical extrusion of a simple counter-clockwise polygon, world frame, metres.
struct PrismSolid {
    geometry::Ring2 outline;  ///< counter-clockwise, simple, at least 3 vertices
    double z_min_m = 0.0;     ///< bottom face height
    double z_max_m = 0.0;     ///< top face height
};

/// A vertical solid circular cylinder, world frame, metres.
struct CylinderSolid {
    Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();
    double radius_m = 0.0;
    double z_min_m = 0.0;
    double z_max_m = 0.0;
};

/// Triangles of the whole world for ray casting, world frame, metres. Triangle i has vertex
/// indices triangles[i] ordered counter-clockwise seen from outside its solid (the right-hand
/// normal points out of the solid; for mesh objects it is whatever the file says) and belongs
/// to object triangle_object[i] (index into World::objects).
struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::int32_t> triangle_object;

    std::size_t TriangleCount() const { return triangles.size(); }
    /// Unit right-hand normal of triangle i (zero for a degenerate triangle).
    Eigen::Vector3d Normal(std::size_t i) const;
    /// Area of triangle i, m^2.
    double Area(std::size_t i) const;
};

/// One object of the world with its ground truth.
/// Solids (prisms, cylinders) are exact closed volumes used for collision, free space and the
/// hidden-surface test; mesh objects have no solid, only their triangles (surface_only).
struct WorldObject {
    std::string name;  ///< from the file, or "<kind>_<index>" (e.g. "table_3")
    ObjectKind kind = ObjectKind::kBox;
    int file_index = -1;       ///< position in the file's `objects` list; -1 for floor/ceiling
    float reflectance = 0.5F;  ///< 0..1, diffuse reflectance for the scanner model
    std::vector<PrismSolid> prisms;
    std::vector<CylinderSolid> cylinders;
    bool surface_only = false;  ///< true for meshes: triangles without an inside
    /// Bounding box of the whole object (minimum-area footprint rectangle, full z extent).
    /// Floor and ceiling have none (their box is empty, all zero).
    geometry::OrientedBox bounding_box;
    /// One box per rigid part: the box itself, table top and each leg, each wall piece, each
    /// pillar, a prism's minimum-area rectangle, each rectangle of an occupancy map, a mesh's box.
    std::vector<geometry::OrientedBox> part_boxes;
    std::uint32_t first_triangle = 0;  ///< this object's triangles are a contiguous range
    std::uint32_t triangle_count = 0;
};

/// A loaded world: everything in the world frame (x east, y north, z up, floor z = 0), metres.
struct World {
    std::string name;
    std::string description;
    std::filesystem::path source_file;  ///< the YAML file it came from (empty if built in code)
    geometry::Pose2 robot_start;        ///< T_world_robot of the first scan pose
    double default_reflectance = 0.5;
    bool has_floor = true;             ///< infinite plane z = 0
    std::optional<double> ceiling_m;   ///< flat ceiling height; nullopt = open sky
    std::vector<WorldObject> objects;  ///< file order, then floor, then ceiling (if present)
    TriangleMesh mesh;                 ///< all objects' triangles (floor/ceiling are analytic)
    int floor_index = -1;              ///< index of the floor object, -1 without floor
    int ceiling_index = -1;            ///< index of the ceiling object, -1 without ceiling
    /// Regions that the wall-bearing objects enclose, counter-clockwise: the polygon of every
    /// walls polyline that is closed or has at least 3 points, and every occupancy map's extent.
    std::vector<geometry::Ring2> enclosures;

    /// Index of the first object with this name, -1 when there is none.
    int FindObject(std::string_view object_name) const;
};

/// Size of the robot ARIADNE's body, m; its frame's origin is on the floor under its centre.
struct RobotBody {
    double length_m = 0.8;  ///< along the robot's x axis
    double width_m = 0.6;   ///< along the robot's y axis
    double height_m = 0.9;  ///< floor to top
};

/// The robot's footprint box (centred on the robot frame's origin, z 0..height) at a pose in
/// the world frame.
geometry::OrientedBox RobotFootprint(const geometry::Pose2& T_world_robot,
                                     const RobotBody& body = {});

/// Axis-aligned extent [min, max] in the plane of every object except floor and ceiling
/// (zero box for an empty world), world frame, m.
std::pair<Eigen::Vector2d, Eigen::Vector2d> PlanarExtent(const World& world);

}  // namespace ariadne::world
