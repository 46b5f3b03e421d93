#include "world/World.hpp"

#include <limits>

namespace ariadne::world {

std::string_view KindName(ObjectKind kind) {
    switch (kind) {
        case ObjectKind::kWalls:
            return "walls";
        case ObjectKind::kBox:
            return "box";
        case ObjectKind::kCylinder:
            return "cylinder";
        case ObjectKind::kPrism:
            return "prism";
        case ObjectKind::kTable:
            return "table";
        case ObjectKind::kMesh:
            return "mesh";
        case ObjectKind::kOccupancyMap:
            return "occupancy_map";
        case ObjectKind::kFloor:
            return "floor";
        case ObjectKind::kCeiling:
            return "ceiling";
    }
    return "unknown";
}

Eigen::Vector3d TriangleMesh::Normal(std::size_t i) const {
    const auto& t = triangles[i];
    const Eigen::Vector3d n =
        (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    const double norm = n.norm();
    return norm > 0.0 ? Eigen::Vector3d(n / norm) : Eigen::Vector3d::Zero();
}

double TriangleMesh::Area(std::size_t i) const {
    const auto& t = triangles[i];
    return 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
}

int World::FindObject(std::string_view object_name) const {
    for (std::size_t i = 0; i < objects.size(); ++i) {
        if (objects[i].name == object_name) return static_cast<int>(i);
    }
    return -1;
}

geometry::OrientedBox RobotFootprint(const geometry::Pose2& T_world_robot, const RobotBody& body) {
    geometry::OrientedBox box;
    box.center_xy = T_world_robot.Translation();
    box.half_extent = {0.5 * body.length_m, 0.5 * body.width_m};
    box.yaw_rad = T_world_robot.yaw_rad;
    box.z_min_m = 0.0;
    box.z_max_m = body.height_m;
    return box;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> PlanarExtent(const World& world) {
    if (world.mesh.vertices.empty()) return {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const auto& v : world.mesh.vertices) {
        lo = lo.cwiseMin(v.head<2>());
        hi = hi.cwiseMax(v.head<2>());
    }
    return {lo, hi};
}

}  // namespace ariadne::world
