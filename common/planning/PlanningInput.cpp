#include "planning/PlanningInput.hpp"

#include <cmath>
#include <sstream>

namespace ariadne::planning {
namespace {

bool Finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

std::string RingError(const geometry::LabeledRing& ring, const std::string& where) {
    if (ring.labels.size() != ring.vertices.size()) {
        std::ostringstream s;
        s << where << ": " << ring.vertices.size() << " vertices but " << ring.labels.size()
          << " edge labels (need one label per edge)";
        return s.str();
    }
    if (!ring.vertices.empty() && ring.vertices.size() < 3) {
        return where + ": a ring needs at least 3 vertices (has " +
               std::to_string(ring.vertices.size()) + ")";
    }
    for (std::size_t k = 0; k < ring.vertices.size(); ++k) {
        if (!Finite(ring.vertices[k])) {
            return where + ".vertices[" + std::to_string(k) + "] is not finite";
        }
    }
    for (std::size_t k = 0; k < ring.labels.size(); ++k) {
        const auto label = static_cast<unsigned>(ring.labels[k]);
        if (label > 1u)
            return where + ".labels[" + std::to_string(k) + "] is neither seen nor unseen";
    }
    return {};
}

std::string SliceError(const MapSlice& slice, const std::string& where) {
    if (!std::isfinite(slice.height_m)) return where + ".height_m is not finite";
    for (std::size_t j = 0; j < slice.polygons.size(); ++j) {
        const std::string pw = where + ".polygons[" + std::to_string(j) + "]";
        if (std::string e = RingError(slice.polygons[j].outer, pw + ".outer"); !e.empty()) return e;
        for (std::size_t h = 0; h < slice.polygons[j].holes.size(); ++h) {
            const std::string hw = pw + ".holes[" + std::to_string(h) + "]";
            if (std::string e = RingError(slice.polygons[j].holes[h], hw); !e.empty()) return e;
        }
    }
    return {};
}

std::string BoxError(const geometry::OrientedBox& box, const std::string& where) {
    const bool finite = Finite(box.center_xy) && Finite(box.half_extent) &&
                        std::isfinite(box.yaw_rad) && std::isfinite(box.z_min_m) &&
                        std::isfinite(box.z_max_m);
    if (!finite) return where + " has a value that is not finite";
    if (box.half_extent.x() < 0.0 || box.half_extent.y() < 0.0 || box.z_max_m < box.z_min_m) {
        return where + " has a negative size";
    }
    return {};
}

}  // namespace

std::string FindInputError(const PlanningInput& input) {
    const geometry::Pose2& T = input.T_map_robot;
    if (!std::isfinite(T.x_m) || !std::isfinite(T.y_m) || !std::isfinite(T.yaw_rad)) {
        return "robot pose T_map_robot is not finite";
    }
    for (std::size_t i = 0; i < input.slices.size(); ++i) {
        const std::string e = SliceError(input.slices[i], "slices[" + std::to_string(i) + "]");
        if (!e.empty()) return e;
    }
    for (std::size_t i = 0; i < input.scan_positions_m.size(); ++i) {
        if (!input.scan_positions_m[i].allFinite()) {
            return "scan_positions_m[" + std::to_string(i) + "] is not finite";
        }
    }
    for (std::size_t i = 0; i < input.boxes.size(); ++i) {
        const std::string e = BoxError(input.boxes[i], "boxes[" + std::to_string(i) + "]");
        if (!e.empty()) return e;
    }
    for (std::size_t i = 0; i < input.obstacle_outlines.size(); ++i) {
        const auto& outline = input.obstacle_outlines[i];
        const std::string where = "obstacle_outlines[" + std::to_string(i) + "]";
        if (outline.size() < 3) return where + " has fewer than 3 vertices";
        for (const auto& v : outline) {
            if (!v.allFinite()) return where + " has a vertex that is not finite";
        }
    }
    return {};
}

std::vector<geometry::OrientedBox> ObstacleBoxes(const std::vector<geometry::OrientedBox>& boxes,
                                                 double robot_height_m) {
    geometry::OrientedBox robot_range;
    robot_range.z_min_m = 0.0;
    robot_range.z_max_m = robot_height_m;
    std::vector<geometry::OrientedBox> out;
    for (const auto& box : boxes) {
        if (geometry::VerticalOverlap(box, robot_range)) out.push_back(box);
    }
    return out;
}

}  // namespace ariadne::planning
