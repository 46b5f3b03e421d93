#include "scan_processing/Surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/Angles.hpp"
#include "geometry/ConvexHull.hpp"
#include "geometry/Polygon2.hpp"

namespace ariadne::scan_processing {

std::string_view ToString(SurfaceClass surface_class) {
    switch (surface_class) {
        case SurfaceClass::kFloor:
            return "floor";
        case SurfaceClass::kCeiling:
            return "ceiling";
        case SurfaceClass::kWall:
            return "wall";
        case SurfaceClass::kOther:
            return "other";
    }
    return "other";
}

bool IsHorizontal(const Surface& surface, double tolerance_deg) {
    return std::abs(surface.normal.z()) >= std::cos(geometry::DegToRad(tolerance_deg));
}

bool IsVertical(const Surface& surface, double tolerance_deg) {
    return std::abs(surface.normal.z()) <= std::sin(geometry::DegToRad(tolerance_deg));
}

namespace {

// Normal towards the viewpoint; major axis horizontal on vertical surfaces, else the direction
// of largest spread.
void Orient(Surface& s, const PlaneFit& fit, const Eigen::Vector3d& viewpoint,
            double vertical_tolerance_deg) {
    s.normal = fit.normal;
    if (s.normal.dot(viewpoint - s.centroid_m) < 0.0) s.normal = -s.normal;
    s.offset_m = s.normal.dot(s.centroid_m);
    const Eigen::Vector3d horizontal = Eigen::Vector3d::UnitZ().cross(s.normal);
    if (IsVertical(s, vertical_tolerance_deg) && horizontal.norm() > 1e-6) {
        s.major_axis = horizontal.normalized();
    } else {
        const Eigen::Vector3d in_plane = fit.major_axis - s.normal * s.normal.dot(fit.major_axis);
        s.major_axis = in_plane.norm() > 1e-9 ? in_plane.normalized() : s.normal.unitOrthogonal();
    }
    s.minor_axis = s.normal.cross(s.major_axis).normalized();
}

// Extent rectangle, outline, area, z range and slice range from the line endpoints.
void Measure(Surface& s, const std::vector<SliceLine>& lines) {
    std::vector<Eigen::Vector2d> uv;  // plane coordinates about the centroid
    uv.reserve(2 * s.lines.size());
    s.z_min_m = std::numeric_limits<double>::infinity();
    s.z_max_m = -std::numeric_limits<double>::infinity();
    s.first_slice = std::numeric_limits<int>::max();
    s.last_slice = std::numeric_limits<int>::min();
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()),
                    hi = -lo;
    for (int id : s.lines) {
        const SliceLine& line = lines[static_cast<std::size_t>(id)];
        s.first_slice = std::min(s.first_slice, line.slice);
        s.last_slice = std::max(s.last_slice, line.slice);
        for (const Eigen::Vector3d& p : {line.start, line.end}) {
            const Eigen::Vector3d d = p - s.centroid_m;
            uv.emplace_back(d.dot(s.major_axis), d.dot(s.minor_axis));
            lo = lo.cwiseMin(uv.back());
            hi = hi.cwiseMax(uv.back());
            s.z_min_m = std::min(s.z_min_m, p.z());
            s.z_max_m = std::max(s.z_max_m, p.z());
        }
    }
    if (uv.empty()) lo = hi = Eigen::Vector2d::Zero();
    s.half_extent_major_m = 0.5 * (hi.x() - lo.x());
    s.half_extent_minor_m = 0.5 * (hi.y() - lo.y());
    const Eigen::Vector2d mid = 0.5 * (lo + hi);
    s.center_m = s.centroid_m + mid.x() * s.major_axis + mid.y() * s.minor_axis;
    const auto hull = geometry::ConvexHull(uv);
    s.area_m2 = std::abs(geometry::SignedArea(hull));
    s.outline.reserve(hull.size());
    for (const auto& q : hull)
        s.outline.push_back(s.centroid_m + q.x() * s.major_axis + q.y() * s.minor_axis);
}

}  // namespace

Surface DescribeSurface(const MergedSurface& merged, const std::vector<SliceLine>& lines,
                        const Eigen::Vector3d& viewpoint, double vertical_tolerance_deg) {
    Surface s;
    s.moments = merged.moments;
    s.lines = merged.lines;
    s.num_points = static_cast<int>(merged.moments.count);
    const PlaneFit fit = FitPlane(merged.moments);
    s.centroid_m = fit.centroid;
    s.rms_m = fit.rms_m;
    Orient(s, fit, viewpoint, vertical_tolerance_deg);
    Measure(s, lines);
    return s;
}

}  // namespace ariadne::scan_processing
