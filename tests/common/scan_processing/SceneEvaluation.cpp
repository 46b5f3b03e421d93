#include "common/scan_processing/SceneEvaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "common/scan_processing/BoxCoverage.hpp"
#include "geometry/Angles.hpp"

namespace ariadne::scan_processing::test {
namespace {

bool TopCornersInOneBox(const ScanProcessingResult& result, const geometry::OrientedBox& truth,
                        const Eigen::Isometry3d& T_level_world) {
    for (const SegmentedObject& o : result.objects) {
        bool all = true;
        for (const Eigen::Vector2d& c : geometry::FootprintCorners(truth)) {
            for (double z : {truth.z_min_m, truth.z_max_m}) {
                all = all &&
                      geometry::Contains(o.box, T_level_world * Eigen::Vector3d(c.x(), c.y(), z),
                                         kToleranceM);
            }
        }
        if (all) return true;
    }
    return false;
}

// Distance from a point to a box's footprint (0 inside).
double DistanceToFootprint(const geometry::OrientedBox& box, const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - box.center_xy;
    const Eigen::Vector2d ax(std::cos(box.yaw_rad), std::sin(box.yaw_rad)), ay(-ax.y(), ax.x());
    const Eigen::Vector2d outside(std::max(0.0, std::abs(d.dot(ax)) - box.half_extent.x()),
                                  std::max(0.0, std::abs(d.dot(ay)) - box.half_extent.y()));
    return outside.norm();
}

ObjectCoverage Cover(const SyntheticScene& scene, std::size_t k, const ScanProcessingResult& result,
                     const geometry::ScannerGeometry& geometry,
                     const geometry::Pose2& T_world_robot, const Eigen::Isometry3d& T_level_world,
                     double step_deg, std::vector<Eigen::Vector3d>& level) {
    const auto& truth = scene.Objects()[k];
    ObjectCoverage cov;
    cov.name = truth.name;
    cov.table = truth.table;
    cov.z_min_m = truth.footprint.z_min_m;
    cov.nearest_m = std::numeric_limits<double>::infinity();
    const Eigen::Vector3d scanner_world = T_level_world.inverse() * result.scanner_level;
    const double min_incidence = geometry::DegToRad(kMinMeasurableIncidenceDeg);
    for (const auto& s : scene.VisibleSamples(static_cast<int>(k), geometry, T_world_robot,
                                              step_deg, 1234u + static_cast<unsigned>(k))) {
        const Eigen::Vector3d p = T_level_world * s.p_world;
        level.push_back(p);
        const bool covered = InSomeBox(result, p);
        ++cov.visible_samples;
        cov.covered_samples += covered ? 1 : 0;
        if (s.incidence_rad >= min_incidence) {
            ++cov.measurable_samples;
            cov.measurable_covered += covered ? 1 : 0;
        }
        cov.nearest_m = std::min(cov.nearest_m, (s.p_world - scanner_world).norm());
    }
    cov.top_corners_in_one_box = TopCornersInOneBox(result, truth.footprint, T_level_world);
    return cov;
}

BoxVerdict Judge(const SyntheticScene& scene, const SegmentedObject& o,
                 const std::vector<int>& labels,
                 const std::vector<std::vector<Eigen::Vector3d>>& samples_level,
                 const Eigen::Isometry3d& T_level_world) {
    BoxVerdict verdict;
    std::map<int, int> counts;
    for (std::uint32_t cell : o.cells) ++counts[labels[cell]];
    int best = 0, structure = 0;
    for (const auto& [label, count] : counts) {
        if (count > best) {
            best = count;
            verdict.majority_label = label;
        }
        if (label == kLabelFloor || label == kLabelWall || label == kLabelCeiling)
            structure += count;
    }
    verdict.structure_fraction = o.cells.empty() ? 0.0 : double(structure) / double(o.cells.size());
    double true_area = 0.0;
    std::vector<geometry::OrientedBox> truths;
    for (std::size_t k = 0; k < samples_level.size(); ++k) {
        const auto& s = samples_level[k];
        const auto inside = std::count_if(s.begin(), s.end(), [&](const auto& p) {
            return geometry::Contains(o.box, p, kToleranceM);
        });
        if (s.empty() || static_cast<double>(inside) < 0.1 * double(s.size())) continue;
        geometry::OrientedBox truth = scene.Objects()[k].footprint;
        const Eigen::Vector3d c =
            T_level_world * Eigen::Vector3d(truth.center_xy.x(), truth.center_xy.y(), 0.0);
        const Eigen::Vector3d x =
            T_level_world.linear() *
            Eigen::Vector3d(std::cos(truth.yaw_rad), std::sin(truth.yaw_rad), 0.0);
        truth.center_xy = c.head<2>();
        truth.yaw_rad = std::atan2(x.y(), x.x());
        truths.push_back(truth);
        true_area += geometry::FootprintArea(truth);
    }
    verdict.area_ratio = true_area > 0.0 ? geometry::FootprintArea(o.box) / true_area : 0.0;
    for (const Eigen::Vector2d& corner : geometry::FootprintCorners(o.box)) {
        double nearest = truths.empty() ? 0.0 : std::numeric_limits<double>::infinity();
        for (const auto& t : truths) nearest = std::min(nearest, DistanceToFootprint(t, corner));
        verdict.excess_m = std::max(verdict.excess_m, nearest);
    }
    return verdict;
}

}  // namespace

SceneEvaluation Evaluate(const SyntheticScene& scene, const ScanProcessingResult& result,
                         const geometry::ScannerGeometry& geometry,
                         const geometry::Pose2& T_world_robot, const std::vector<int>& labels,
                         double sample_step_deg) {
    SceneEvaluation eval;
    const Eigen::Isometry3d T_level_world =
        result.floor.T_level_robot * geometry::ToIsometry3(T_world_robot).inverse();
    std::vector<std::vector<Eigen::Vector3d>> samples_level(scene.Objects().size());
    for (std::size_t k = 0; k < scene.Objects().size(); ++k) {
        eval.objects.push_back(Cover(scene, k, result, geometry, T_world_robot, T_level_world,
                                     sample_step_deg, samples_level[k]));
    }
    for (const SegmentedObject& o : result.objects) {
        eval.boxes.push_back(Judge(scene, o, labels, samples_level, T_level_world));
    }
    return eval;
}

}  // namespace ariadne::scan_processing::test
