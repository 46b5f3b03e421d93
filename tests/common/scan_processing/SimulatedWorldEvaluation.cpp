#include "common/scan_processing/SimulatedWorldEvaluation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "common/scan_processing/BoxCoverage.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::scan_processing::test {
namespace {

// A world-frame box moved into the level frame (level and world differ by a floor-plane
// transform up to the floor estimate's sub-degree tilt, which the tolerance absorbs).
geometry::OrientedBox ToLevel(geometry::OrientedBox box, const Eigen::Isometry3d& T_level_world) {
    const Eigen::Vector3d c =
        T_level_world * Eigen::Vector3d(box.center_xy.x(), box.center_xy.y(), 0.0);
    const Eigen::Vector3d x = T_level_world.linear() *
                              Eigen::Vector3d(std::cos(box.yaw_rad), std::sin(box.yaw_rad), 0.0);
    box.center_xy = c.head<2>();
    box.yaw_rad = std::atan2(x.y(), x.x());
    return box;
}

bool FootprintInOneBox(const ScanProcessingResult& result, const geometry::OrientedBox& truth) {
    for (const SegmentedObject& o : result.objects) {
        bool all = true;
        for (const Eigen::Vector2d& c : geometry::FootprintCorners(truth)) {
            for (double z : {0.0, truth.z_max_m})
                all = all && geometry::Contains(o.box, {c.x(), c.y(), z}, kToleranceM);
        }
        if (all) return true;
    }
    return false;
}

bool ColumnInOneBox(const ScanProcessingResult& result, const Eigen::Vector3d& p) {
    return std::any_of(result.objects.begin(), result.objects.end(), [&](const SegmentedObject& o) {
        return geometry::Contains(o.box, p, kToleranceM) &&
               geometry::Contains(o.box, {p.x(), p.y(), 0.0}, kToleranceM);
    });
}

double DistanceToFootprint(const geometry::OrientedBox& box, const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - box.center_xy;
    const Eigen::Vector2d ax(std::cos(box.yaw_rad), std::sin(box.yaw_rad)), ay(-ax.y(), ax.x());
    const Eigen::Vector2d outside(std::max(0.0, std::abs(d.dot(ax)) - box.half_extent.x()),
                                  std::max(0.0, std::abs(d.dot(ay)) - box.half_extent.y()));
    return outside.norm();
}

// Dense noise-free visible samples (level frame) per object, and the scanner's distance.
struct DenseSample {
    Eigen::Vector3d p_level;
    double range_m;
    double pitch_rad;    ///< nominal pitch of its dense ray
    double azimuth_rad;  ///< azimuth of its dense ray
};

std::vector<std::vector<DenseSample>> DenseSamples(const world::World& world,
                                                   const laser_sim::LaserSimulator& sim,
                                                   const geometry::Pose2& T_world_robot,
                                                   const Eigen::Isometry3d& T_level_world,
                                                   int factor) {
    geometry::ScannerGeometry g = sim.config().geometry;
    g.points_per_slice = (g.points_per_slice - 1) * factor + 1;
    g.slices = (g.slices - 1) * factor + 1;
    const Eigen::Isometry3d T_world_robot3 = geometry::ToIsometry3(T_world_robot);
    std::vector<laser_sim::Ray> rays;
    std::vector<std::pair<double, double>> pitch_azimuth;
    rays.reserve(static_cast<std::size_t>(g.points_per_slice) * static_cast<std::size_t>(g.slices));
    for (int s = 0; s < g.slices; ++s) {
        const double pitch = geometry::NominalSlicePitchRad(g, s);
        const Eigen::Vector3f origin =
            (T_world_robot3 * geometry::RayOriginInRobot(g, pitch)).cast<float>();
        for (int p = 0; p < g.points_per_slice; ++p) {
            const Eigen::Vector3d d = T_world_robot3.linear() *
                                      geometry::RayDirectionInRobot(pitch, geometry::RayAzimuthRad(g, p));
            rays.push_back({origin, d.cast<float>(), static_cast<float>(g.max_range_m)});
            pitch_azimuth.emplace_back(pitch, geometry::RayAzimuthRad(g, p));
        }
    }
    std::vector<laser_sim::RayHit> hits(rays.size());
    sim.caster().CastBatch(rays, hits, 1);
    std::vector<std::vector<DenseSample>> samples(world.objects.size());
    const double min_sin = std::sin(geometry::DegToRad(kSimMinGrazingDeg));
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const laser_sim::RayHit& h = hits[i];
        if (!h.Hit() || h.distance_m < g.min_range_m) continue;
        if (std::abs(h.normal.dot(rays[i].direction)) < min_sin) continue;
        const Eigen::Vector3f p = rays[i].origin + h.distance_m * rays[i].direction;
        samples[static_cast<std::size_t>(h.object_index)].push_back(
            {T_level_world * p.cast<double>(), static_cast<double>(h.distance_m),
             pitch_azimuth[i].first, pitch_azimuth[i].second});
    }
    return samples;
}

// The object's resolution footprint, seen by its representative ray: that of the dense visible
// sample nearest to the centroid of its dense visible samples.
void SetResolution(WorldObjectCoverage& cov, const geometry::OrientedBox& truth_level,
                   const std::vector<DenseSample>& samples, const geometry::ScannerGeometry& g,
                   const Eigen::Matrix3d& R_level_robot, double margin_m) {
    if (samples.empty()) return;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const DenseSample& s : samples) centroid += s.p_level;
    centroid /= static_cast<double>(samples.size());
    const auto rep =
        std::min_element(samples.begin(), samples.end(), [&](const auto& a, const auto& b) {
            return (a.p_level - centroid).squaredNorm() < (b.p_level - centroid).squaredNorm();
        });
    cov.resolution_range_m = rep->range_m;
    cov.resolution_area_m2 = ResolutionFootprintArea(truth_level, g, R_level_robot, rep->pitch_rad,
                                                     rep->azimuth_rad, rep->range_m, margin_m);
}

WorldBoxVerdict Judge(const world::World& world, const SegmentedObject& o,
                      const laser_sim::SimulatedScan& scan,
                      const std::vector<std::vector<DenseSample>>& dense,
                      const std::vector<WorldObjectCoverage>& coverage,
                      const Eigen::Isometry3d& T_level_world) {
    WorldBoxVerdict v;
    std::map<int, int> counts;
    for (std::uint32_t cell : o.cells) ++counts[scan.object_index[cell]];
    int best = 0, structure = 0;
    for (const auto& [label, count] : counts) {
        const bool is_structure =
            label < 0 || IsStructure(world.objects[static_cast<std::size_t>(label)].kind);
        if (count > best) {
            best = count;
            v.majority_object = label;
            v.majority_is_structure = is_structure;
        }
        if (is_structure) structure += count;
    }
    v.structure_fraction = o.cells.empty() ? 0.0 : double(structure) / double(o.cells.size());
    double true_area = 0.0, resolution_area = 0.0;
    std::vector<geometry::OrientedBox> truths;
    for (std::size_t k = 0; k < dense.size(); ++k) {
        if (dense[k].empty() || IsStructure(world.objects[k].kind)) continue;
        const auto inside = std::count_if(dense[k].begin(), dense[k].end(), [&](const auto& s) {
            return geometry::Contains(o.box, s.p_level, kToleranceM);
        });
        if (static_cast<double>(inside) < 0.1 * double(dense[k].size())) continue;
        v.objects.push_back(static_cast<int>(k));
        truths.push_back(ToLevel(world.objects[k].bounding_box, T_level_world));
        true_area += geometry::FootprintArea(truths.back());
        for (const WorldObjectCoverage& c : coverage) {
            if (c.index == static_cast<int>(k)) resolution_area += c.resolution_area_m2;
        }
    }
    v.area_ratio = true_area > 0.0 ? geometry::FootprintArea(o.box) / true_area : 0.0;
    v.resolution_ratio =
        resolution_area > 0.0 ? geometry::FootprintArea(o.box) / resolution_area : 0.0;
    for (const Eigen::Vector2d& corner : geometry::FootprintCorners(o.box)) {
        double nearest = truths.empty() ? 0.0 : std::numeric_limits<double>::infinity();
        for (const auto& t : truths) nearest = std::min(nearest, DistanceToFootprint(t, corner));
        v.excess_m = std::max(v.excess_m, nearest);
    }
    return v;
}

}  // namespace

double ResolutionFootprintArea(const geometry::OrientedBox& footprint_level,
                               const geometry::ScannerGeometry& g,
                               const Eigen::Matrix3d& R_level_robot, double pitch_rad,
                               double azimuth_rad, double range_m, double margin_m) {
    const double azimuth_step = geometry::DegToRad(g.fan_deg) / (g.points_per_slice - 1);
    const double pitch_step =
        geometry::DegToRad(g.pitch_max_deg - g.pitch_min_deg) / (g.slices - 1);
    const Eigen::Vector3d d = geometry::RayDirectionInRobot(pitch_rad, azimuth_rad);
    const Eigen::Vector3d gap_azimuth =
        R_level_robot *
        (range_m * (geometry::RayDirectionInRobot(pitch_rad, azimuth_rad + azimuth_step) - d));
    const Eigen::Vector3d gap_pitch =
        R_level_robot *
        (range_m * (geometry::RayDirectionInRobot(pitch_rad + pitch_step, azimuth_rad) - d));
    const double c = std::cos(footprint_level.yaw_rad), s = std::sin(footprint_level.yaw_rad);
    const Eigen::Vector2d axes[2] = {{c, s}, {-s, c}};
    double area = 1.0;
    for (int k = 0; k < 2; ++k) {
        const double grow = margin_m + std::abs(gap_azimuth.head<2>().dot(axes[k])) +
                            std::abs(gap_pitch.head<2>().dot(axes[k]));
        area *= 2.0 * (footprint_level.half_extent[k] + grow);
    }
    return area;
}

bool IsStructure(world::ObjectKind kind) {
    return kind == world::ObjectKind::kWalls || kind == world::ObjectKind::kFloor ||
           kind == world::ObjectKind::kCeiling;
}

WorldEvaluation EvaluateWorld(const world::World& world, const laser_sim::LaserSimulator& sim,
                              const laser_sim::SimulatedScan& scan,
                              const ScanProcessingResult& result, int dense_factor,
                              double box_margin_m) {
    const Eigen::Isometry3d T_level_world =
        result.floor.T_level_robot * geometry::ToIsometry3(scan.T_world_robot).inverse();
    const auto dense = DenseSamples(world, sim, scan.T_world_robot, T_level_world, dense_factor);
    WorldEvaluation eval;
    for (std::size_t k = 0; k < world.objects.size(); ++k) {
        const world::WorldObject& object = world.objects[k];
        if (IsStructure(object.kind)) continue;
        WorldObjectCoverage cov;
        cov.index = static_cast<int>(k);
        cov.name = object.name;
        cov.kind = object.kind;
        cov.nearest_m = std::numeric_limits<double>::infinity();
        for (const DenseSample& s : dense[k]) {
            ++cov.dense_samples;
            cov.dense_covered += InSomeBox(result, s.p_level) ? 1 : 0;
            cov.nearest_m = std::min(cov.nearest_m, s.range_m);
        }
        const auto& g = scan.scan.geometry;
        for (int s = 0; s < g.slices; ++s) {
            for (int p = 0; p < g.points_per_slice; ++p) {
                const std::size_t cell = scan.scan.Index(s, p);
                if (!scan.scan.valid[cell] || scan.object_index[cell] != cov.index) continue;
                ++cov.scan_returns;
                const Eigen::Vector3d q =
                    result.floor.T_level_robot * geometry::CellPointInRobot(scan.scan, s, p);
                cov.scan_covered += InSomeBox(result, q) ? 1 : 0;
            }
        }
        const geometry::OrientedBox truth = ToLevel(object.bounding_box, T_level_world);
        SetResolution(cov, truth, dense[k], sim.config().geometry,
                      result.floor.T_level_robot.linear(), box_margin_m);
        cov.footprint_in_one_box = FootprintInOneBox(result, truth);
        if (object.kind == world::ObjectKind::kTable) {
            std::array<bool, 4> corner_seen{};
            const auto corners = geometry::FootprintCorners(truth);
            for (const DenseSample& s : dense[k]) {
                if (s.p_level.z() < truth.z_max_m - 0.06) continue;
                ++cov.top_samples;
                cov.top_columns_covered += ColumnInOneBox(result, s.p_level) ? 1 : 0;
                for (std::size_t c = 0; c < 4; ++c)
                    corner_seen[c] = corner_seen[c] || (s.p_level.head<2>() - corners[c]).norm() < 0.1;
            }
            cov.top_fully_visible =
                std::all_of(corner_seen.begin(), corner_seen.end(), [](bool b) { return b; });
        }
        eval.objects.push_back(cov);
    }
    for (const SegmentedObject& o : result.objects)
        eval.boxes.push_back(Judge(world, o, scan, dense, eval.objects, T_level_world));
    return eval;
}

}  // namespace ariadne::scan_processing::test
