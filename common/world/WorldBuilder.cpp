#include "world/WorldBuilder.hpp"

#include <cmath>
#include <limits>

#include "geometry/Angles.hpp"
#include "world/OccupancyGeometry.hpp"
#include "world/Solids.hpp"
#include "world/Tessellation.hpp"
#include "world/WallGeometry.hpp"

namespace ariadne::world {
namespace {

geometry::Ring2 CounterClockwise(geometry::Ring2 ring) {
    if (geometry::SignedArea(ring) < 0.0) std::reverse(ring.begin(), ring.end());
    return ring;
}

geometry::OrientedBox BoxOf(const Eigen::Vector2d& center, const Eigen::Vector2d& size,
                            double yaw_rad, double z_min, double z_max) {
    geometry::OrientedBox box;
    box.center_xy = center;
    box.half_extent = 0.5 * size;
    box.yaw_rad = yaw_rad;
    box.z_min_m = z_min;
    box.z_max_m = z_max;
    return box;
}

PrismSolid RectanglePrism(const geometry::OrientedBox& box) {
    PrismSolid prism;
    for (const auto& c : geometry::FootprintCorners(box)) prism.outline.push_back(c);
    prism.z_min_m = box.z_min_m;
    prism.z_max_m = box.z_max_m;
    return prism;
}

geometry::OrientedBox CylinderBox(const CylinderSolid& c) {
    return BoxOf(c.center_xy, Eigen::Vector2d::Constant(2.0 * c.radius_m), 0.0, c.z_min_m,
                 c.z_max_m);
}

// Minimum-area box around all solids of an object (cylinders by their polygons).
geometry::OrientedBox SolidsBox(const WorldObject& object) {
    std::vector<Eigen::Vector2d> points;
    double z_min = std::numeric_limits<double>::infinity();
    double z_max = -z_min;
    for (const auto& p : object.prisms) {
        points.insert(points.end(), p.outline.begin(), p.outline.end());
        z_min = std::min(z_min, p.z_min_m);
        z_max = std::max(z_max, p.z_max_m);
    }
    for (const auto& c : object.cylinders) {
        for (const auto& corner : geometry::FootprintCorners(CylinderBox(c)))
            points.push_back(corner);
        z_min = std::min(z_min, c.z_min_m);
        z_max = std::max(z_max, c.z_max_m);
    }
    if (points.empty()) return {};
    return MinAreaBox(points, z_min, z_max);
}

}  // namespace

WorldBuilder::WorldBuilder(std::string name, const geometry::Pose2& robot_start) {
    world_.name = std::move(name);
    world_.robot_start = robot_start;
}

WorldObject& WorldBuilder::NewObject(ObjectKind kind, const ObjectInfo& info) {
    WorldObject object;
    object.kind = kind;
    object.file_index = file_objects_++;
    object.name = info.name.empty()
                      ? std::string(KindName(kind)) + "_" + std::to_string(object.file_index)
                      : info.name;
    object.reflectance = static_cast<float>(info.reflectance.value_or(0.0));
    uses_default_reflectance_.push_back(!info.reflectance.has_value());
    world_.objects.push_back(std::move(object));
    return world_.objects.back();
}

// Triangulates the object's solids into the world mesh and fills its bounding box.
void WorldBuilder::AddSolids(WorldObject& object, int segments_per_circle) {
    const auto index = static_cast<std::int32_t>(world_.objects.size() - 1);
    object.first_triangle = static_cast<std::uint32_t>(world_.mesh.triangles.size());
    for (const auto& p : object.prisms) AppendPrism(p, index, world_.mesh);
    for (const auto& c : object.cylinders) {
        const int segments = segments_per_circle > 0 ? segments_per_circle
                                                     : CircleSegments(c.radius_m, kCircleMaxErrorM);
        AppendCylinder(c, segments, index, world_.mesh);
    }
    object.triangle_count =
        static_cast<std::uint32_t>(world_.mesh.triangles.size()) - object.first_triangle;
    object.bounding_box = SolidsBox(object);
}

int WorldBuilder::AddWalls(const WallsSpec& spec, const ObjectInfo& info) {
    WorldObject& object = NewObject(ObjectKind::kWalls, info);
    object.prisms = WallPieces(spec);
    for (const auto& p : object.prisms)
        object.part_boxes.push_back(MinAreaBox(p.outline, p.z_min_m, p.z_max_m));
    AddSolids(object);
    if (spec.closed || spec.points.size() >= 3)
        world_.enclosures.push_back(CounterClockwise(spec.points));
    return static_cast<int>(world_.objects.size() - 1);
}

int WorldBuilder::AddBox(const BoxSpec& spec, const ObjectInfo& info) {
    WorldObject& object = NewObject(ObjectKind::kBox, info);
    const auto box =
        BoxOf(spec.center.head<2>(), spec.size.head<2>(), geometry::DegToRad(spec.yaw_deg),
              spec.center.z() - 0.5 * spec.size.z(), spec.center.z() + 0.5 * spec.size.z());
    object.prisms.push_back(RectanglePrism(box));
    object.part_boxes.push_back(box);
    AddSolids(object);
    object.bounding_box = box;
    return static_cast<int>(world_.objects.size() - 1);
}

int WorldBuilder::AddCylinder(const CylinderSpec& spec, const ObjectInfo& info) {
    WorldObject& object = NewObject(ObjectKind::kCylinder, info);
    object.cylinders.push_back({spec.center, spec.radius_m, spec.bottom_m, spec.top_m});
    object.part_boxes.push_back(CylinderBox(object.cylinders.back()));
    AddSolids(object);
    object.bounding_box = object.part_boxes.back();
    return static_cast<int>(world_.objects.size() - 1);
}

int WorldBuilder::AddPrism(const PrismSpec& spec, const ObjectInfo& info) {
    WorldObject& object = NewObject(ObjectKind::kPrism, info);
    object.prisms.push_back({CounterClockwise(spec.polygon), spec.bottom_m, spec.top_m});
    object.part_boxes.push_back(MinAreaBox(spec.polygon, spec.bottom_m, spec.top_m));
    AddSolids(object);
    return static_cast<int>(world_.objects.size() - 1);
}

int WorldBuilder::AddTable(const TableSpec& spec, const ObjectInfo& info) {
    WorldObject& object = NewObject(ObjectKind::kTable, info);
    const double yaw = geometry::DegToRad(spec.yaw_deg);
    const double leg_top = spec.height_m - spec.top_thickness_m;
    const auto top = BoxOf(spec.center, spec.size, yaw, leg_top, spec.height_m);
    object.prisms.push_back(RectanglePrism(top));
    object.part_boxes.push_back(top);
    const Eigen::Vector2d half_span = 0.5 * spec.size - Eigen::Vector2d::Constant(spec.leg_inset_m);
    const Eigen::Rotation2Dd R(yaw);
    for (const auto& sign : {Eigen::Vector2d(1, 1), Eigen::Vector2d(-1, 1), Eigen::Vector2d(-1, -1),
                             Eigen::Vector2d(1, -1)}) {
        const Eigen::Vector2d leg = spec.center + R * half_span.cwiseProduct(sign);
        object.cylinders.push_back({leg, spec.leg_radius_m, 0.0, leg_top});
        object.part_boxes.push_back(CylinderBox(object.cylinders.back()));
    }
    AddSolids(object);
    object.bounding_box = BoxOf(spec.center, spec.size, yaw, 0.0, spec.height_m);
    return static_cast<int>(world_.objects.size() - 1);
}

int WorldBuilder::AddMesh(const MeshSpec& spec, const ObjectInfo& info) {
    WorldObject& object = NewObject(ObjectKind::kMesh, info);
    object.surface_only = true;
    const auto index = static_cast<std::int32_t>(world_.objects.size() - 1);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(geometry::DegToRad(spec.yaw_deg), Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    const auto first_vertex = static_cast<std::uint32_t>(world_.mesh.vertices.size());
    std::vector<Eigen::Vector2d> xy;
    double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
    for (const auto& v_file : spec.vertices) {
        const Eigen::Vector3d v_up =
            spec.y_up ? Eigen::Vector3d(v_file.x(), -v_file.z(), v_file.y()) : v_file;
        const Eigen::Vector3d v = spec.position + R * (spec.scale * v_up);
        world_.mesh.vertices.push_back(v);
        xy.push_back(v.head<2>());
        z_min = std::min(z_min, v.z());
        z_max = std::max(z_max, v.z());
    }
    object.first_triangle = static_cast<std::uint32_t>(world_.mesh.triangles.size());
    for (const auto& t : spec.triangles) {
        world_.mesh.triangles.push_back(
            {first_vertex + t[0], first_vertex + t[1], first_vertex + t[2]});
        world_.mesh.triangle_object.push_back(index);
    }
    object.triangle_count = static_cast<std::uint32_t>(spec.triangles.size());
    object.bounding_box = MinAreaBox(xy, z_min, z_max);
    object.part_boxes.push_back(object.bounding_box);
    return static_cast<int>(world_.objects.size() - 1);
}

int WorldBuilder::AddOccupancyMap(const OccupancyMapSpec& spec, const ObjectInfo& info) {
    WorldObject& object = NewObject(ObjectKind::kOccupancyMap, info);
    object.prisms = OccupancyPieces(spec);
    for (const auto& p : object.prisms) {
        if (p.outline.size() == 4)
            object.part_boxes.push_back(MinAreaBox(p.outline, p.z_min_m, p.z_max_m));
    }
    AddSolids(object);
    world_.enclosures.push_back(OccupancyExtent(spec));
    return static_cast<int>(world_.objects.size() - 1);
}

World WorldBuilder::Finish() {
    for (std::size_t i = 0; i < uses_default_reflectance_.size(); ++i) {
        if (uses_default_reflectance_[i]) {
            world_.objects[i].reflectance = static_cast<float>(world_.default_reflectance);
        }
    }
    const auto plane = [&](ObjectKind kind) {
        WorldObject object;
        object.kind = kind;
        object.name = std::string(KindName(kind));
        object.reflectance = static_cast<float>(world_.default_reflectance);
        world_.objects.push_back(std::move(object));
        return static_cast<int>(world_.objects.size() - 1);
    };
    if (world_.has_floor) world_.floor_index = plane(ObjectKind::kFloor);
    if (world_.ceiling_m) world_.ceiling_index = plane(ObjectKind::kCeiling);
    return std::move(world_);
}

}  // namespace ariadne::world
