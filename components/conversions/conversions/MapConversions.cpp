#include "conversions/MapConversions.hpp"

#include <cmath>
#include <vector>

#include "conversions/Errors.hpp"
#include "conversions/PoseConversions.hpp"

namespace ariadne::conversions {
namespace {

std::string CheckRing(const idl::LabeledRing& ring, const std::string& where) {
    if (ring.vertices().size() < 3) {
        return where + " has " + std::to_string(ring.vertices().size()) + " vertices (>= 3)";
    }
    if (ring.labels().size() != ring.vertices().size()) {
        return where + " has " + std::to_string(ring.labels().size()) + " labels for " +
               std::to_string(ring.vertices().size()) + " edges";
    }
    for (const auto& v : ring.vertices()) {
        if (!std::isfinite(v.x_m()) || !std::isfinite(v.y_m()))
            return where + " has a non-finite vertex";
    }
    for (const auto label : ring.labels()) {
        if (label != idl::EDGE_SEEN && label != idl::EDGE_UNSEEN) {
            return where + " has edge label " + std::to_string(static_cast<unsigned>(label)) +
                   " (EDGE_SEEN or EDGE_UNSEEN)";
        }
    }
    return {};
}

std::vector<std::string> CheckPolygon(const idl::LabeledPolygon& p, const std::string& where) {
    std::vector<std::string> errors;
    if (auto e = CheckRing(p.outer(), where + " outer ring"); !e.empty()) errors.push_back(e);
    for (std::size_t h = 0; h < p.holes().size(); ++h) {
        if (auto e = CheckRing(p.holes()[h], where + " hole " + std::to_string(h)); !e.empty()) {
            errors.push_back(e);
        }
    }
    return errors;
}

std::string CheckBox(const idl::ObjectBox& b, const std::string& where) {
    const double values[] = {b.center_xy_m().x_m(),
                             b.center_xy_m().y_m(),
                             b.half_extent_m().x_m(),
                             b.half_extent_m().y_m(),
                             b.yaw_rad(),
                             b.z_min_m(),
                             b.z_max_m()};
    for (double v : values) {
        if (!std::isfinite(v)) return where + " holds a non-finite value";
    }
    if (b.half_extent_m().x_m() < 0.0 || b.half_extent_m().y_m() < 0.0) {
        return where + " has a negative half extent";
    }
    if (b.z_min_m() > b.z_max_m()) return where + " has z_min_m above z_max_m";
    return {};
}

geometry::LabeledRing FromIdlRing(const idl::LabeledRing& ring) {
    geometry::LabeledRing out;
    out.vertices.reserve(ring.vertices().size());
    for (const auto& v : ring.vertices()) out.vertices.emplace_back(v.x_m(), v.y_m());
    out.labels.reserve(ring.labels().size());
    for (const auto label : ring.labels()) {
        out.labels.push_back(label == idl::EDGE_UNSEEN ? geometry::EdgeLabel::kUnseen
                                                       : geometry::EdgeLabel::kSeen);
    }
    return out;
}

template <class T>
dds::Decoded<T> Result(const T& value, const std::string& what,
                       const std::vector<std::string>& errors) {
    if (errors.empty()) return dds::Decoded<T>::Ok(value);
    return dds::Decoded<T>::Error(what + ": " + JoinErrors(errors));
}

}  // namespace

idl::LabeledRing ToIdl(const geometry::LabeledRing& ring) {
    idl::LabeledRing out;
    out.vertices().reserve(ring.vertices.size());
    for (const auto& v : ring.vertices) {
        idl::Point2D p;
        p.x_m(v.x());
        p.y_m(v.y());
        out.vertices().push_back(p);
    }
    for (const auto label : ring.labels) {
        out.labels().push_back(label == geometry::EdgeLabel::kUnseen ? idl::EDGE_UNSEEN
                                                                     : idl::EDGE_SEEN);
    }
    return out;
}

idl::LabeledPolygon ToIdl(const geometry::LabeledPolygon& polygon) {
    idl::LabeledPolygon out;
    out.outer(ToIdl(polygon.outer));
    for (const auto& hole : polygon.holes) out.holes().push_back(ToIdl(hole));
    return out;
}

dds::Decoded<geometry::LabeledPolygon> FromIdl(const idl::LabeledPolygon& polygon) {
    if (auto errors = CheckPolygon(polygon, "polygon"); !errors.empty()) {
        return dds::Decoded<geometry::LabeledPolygon>::Error(JoinErrors(errors));
    }
    geometry::LabeledPolygon out;
    out.outer = FromIdlRing(polygon.outer());
    for (const auto& hole : polygon.holes()) out.holes.push_back(FromIdlRing(hole));
    return dds::Decoded<geometry::LabeledPolygon>::Ok(std::move(out));
}

idl::ObjectBox ToIdl(const geometry::OrientedBox& box) {
    idl::ObjectBox out;
    out.center_xy_m().x_m(box.center_xy.x());
    out.center_xy_m().y_m(box.center_xy.y());
    out.half_extent_m().x_m(box.half_extent.x());
    out.half_extent_m().y_m(box.half_extent.y());
    out.yaw_rad(box.yaw_rad);
    out.z_min_m(box.z_min_m);
    out.z_max_m(box.z_max_m);
    return out;
}

dds::Decoded<geometry::OrientedBox> FromIdl(const idl::ObjectBox& box) {
    if (auto e = CheckBox(box, "box"); !e.empty()) {
        return dds::Decoded<geometry::OrientedBox>::Error(e);
    }
    geometry::OrientedBox out;
    out.center_xy = {box.center_xy_m().x_m(), box.center_xy_m().y_m()};
    out.half_extent = {box.half_extent_m().x_m(), box.half_extent_m().y_m()};
    out.yaw_rad = box.yaw_rad();
    out.z_min_m = box.z_min_m();
    out.z_max_m = box.z_max_m();
    return dds::Decoded<geometry::OrientedBox>::Ok(out);
}

dds::Decoded<idl::MapUpdate> Validated(const idl::MapUpdate& map) {
    std::vector<std::string> errors;
    if (auto e = CheckStamp(map.stamp(), "stamp"); !e.empty()) errors.push_back(e);
    for (std::size_t s = 0; s < map.slices().size(); ++s) {
        const auto& slice = map.slices()[s];
        const std::string where = "slice " + std::to_string(s);
        if (!std::isfinite(slice.height_m()) || !(slice.half_thickness_m() >= 0.0)) {
            errors.push_back(where + " has an invalid height or thickness");
        }
        for (std::size_t p = 0; p < slice.polygons().size(); ++p) {
            auto e = CheckPolygon(slice.polygons()[p], where + " polygon " + std::to_string(p));
            errors.insert(errors.end(), e.begin(), e.end());
        }
    }
    return Result(map, "MapUpdate " + std::to_string(map.sequence_number()), errors);
}

dds::Decoded<idl::ObjectsUpdate> Validated(const idl::ObjectsUpdate& objects) {
    std::vector<std::string> errors;
    if (auto e = CheckStamp(objects.stamp(), "stamp"); !e.empty()) errors.push_back(e);
    for (std::size_t b = 0; b < objects.boxes().size(); ++b) {
        if (auto e = CheckBox(objects.boxes()[b], "box " + std::to_string(b)); !e.empty()) {
            errors.push_back(e);
        }
    }
    for (std::size_t i = 0; i < objects.surfaces().size(); ++i) {
        const auto& s = objects.surfaces()[i];
        const double v[] = {s.centroid_m().x(),      s.centroid_m().y(),     s.centroid_m().z(),
                            s.normal().x(),          s.normal().y(),         s.normal().z(),
                            s.half_extent_major_m(), s.half_extent_minor_m()};
        bool finite = true;
        for (double x : v) finite = finite && std::isfinite(x);
        if (!finite || s.surface_class() > idl::SURFACE_OTHER) {
            errors.push_back("surface " + std::to_string(i) + " is non-finite or of unknown class");
        }
    }
    return Result(objects, "ObjectsUpdate " + std::to_string(objects.sequence_number()), errors);
}

dds::Decoded<idl::PlanUpdate> Validated(const idl::PlanUpdate& plan) {
    std::vector<std::string> errors;
    if (auto e = CheckStamp(plan.stamp(), "stamp"); !e.empty()) errors.push_back(e);
    if (plan.outcome() > idl::PLAN_FAILED) errors.push_back("unknown outcome");
    if (auto e = CheckFinite(plan.start_pose(), "start_pose"); !e.empty()) errors.push_back(e);
    if (plan.outcome() == idl::PLAN_GOAL_CHOSEN) {
        if (auto e = CheckFinite(plan.chosen(), "chosen"); !e.empty()) errors.push_back(e);
    }
    for (std::size_t i = 0; i < plan.candidates().size(); ++i) {
        const auto& c = plan.candidates()[i];
        if (!CheckFinite(c.pose(), "pose").empty() || !std::isfinite(c.gain()) ||
            !std::isfinite(c.score())) {
            errors.push_back("candidate " + std::to_string(i) + " holds a non-finite value");
        }
    }
    return Result(plan, "PlanUpdate " + std::to_string(plan.sequence_number()), errors);
}

dds::Decoded<idl::PoseCorrection> Validated(const idl::PoseCorrection& c) {
    std::vector<std::string> errors;
    if (auto e = CheckStamp(c.stamp(), "stamp"); !e.empty()) errors.push_back(e);
    if (auto e = CheckFinite(c.odom_pose(), "odom_pose"); !e.empty()) errors.push_back(e);
    if (auto e = CheckFinite(c.map_pose(), "map_pose"); !e.empty()) errors.push_back(e);
    return Result(c, "PoseCorrection for scan " + std::to_string(c.scan_sequence()), errors);
}

}  // namespace ariadne::conversions
