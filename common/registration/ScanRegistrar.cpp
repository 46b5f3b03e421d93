#include "registration/ScanRegistrar.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "geometry/Transform3.hpp"
#include "registration/CheckedAlign.hpp"
#include "registration/KdTree.hpp"
#include "registration/Normals.hpp"
#include "registration/PointCloudTarget.hpp"
#include "registration/VoxelDownsample.hpp"

namespace ariadne::registration {
namespace {

/// A scan kept for the pose graph and map rebuilds (robot frame, m).
struct KeptScan {
    std::vector<Eigen::Vector3d> points_robot;          // reduced to insert_voxel_m
    std::vector<Eigen::Vector3d> normals_robot;         // one per point (zero = none)
    std::vector<Eigen::Vector3d> source_robot;          // reduced to source_voxel_m
    std::vector<Eigen::Vector3d> source_normals_robot;  // oriented to the scanner (facing rule)
    std::unique_ptr<PointCloudTarget> target;           // built on first use as a graph pair target
    bool in_map = false;
    bool registered = false;
};

}  // namespace

struct ScanRegistrar::Impl {
    ScanRegistrarConfig config;
    std::vector<std::string> config_errors;
    VoxelHashMap map;
    std::vector<Eigen::Isometry3d> poses;
    std::vector<KeptScan> scans;  // only when the graph is on
    std::vector<PoseGraphEdge> edges;
    // The latest scan's view of free space: built once per scan, shared by its scan-to-map check
    // and its graph pairs, and its bins' storage reused for the next scan.
    std::optional<SourceRangeImage> view;
    std::size_t view_scan = 0;
    // Odometry since the last registered scan: the guesses' increments, summed.
    double unregistered_distance_m = 0.0;
    double unregistered_turn_rad = 0.0;

    explicit Impl(ScanRegistrarConfig c)
        : config(std::move(c)), config_errors(Validate(config)), map(config.map) {}

    bool KeepScans() const { return config.graph_mode != PoseGraphMode::kOff; }

    /// The view of free space of scan `scan_index` (its points, robot frame) at bin_rad.
    const SourceRangeImage& ViewOf(std::size_t scan_index,
                                   const std::vector<Eigen::Vector3d>& points_robot,
                                   double bin_rad) {
        const bool same_bins = view && view->bin_rad() == bin_rad;
        if (same_bins && view_scan == scan_index) return *view;
        if (same_bins)
            view->Assign(points_robot, config.viewpoint_robot);
        else
            view.emplace(points_robot, config.viewpoint_robot, bin_rad);
        view_scan = scan_index;
        return *view;
    }

    /// Adds the points the map accepts; their normals are computed on demand (only for the
    /// points kept) unless given for all.
    std::size_t Insert(const std::vector<Eigen::Vector3d>& points_robot,
                       const std::vector<Eigen::Vector3d>* normals_robot,
                       const Eigen::Isometry3d& T_map_robot, const KdTree* tree_robot = nullptr) {
        std::vector<Eigen::Vector3d> points_map(points_robot.size());
        for (std::size_t i = 0; i < points_robot.size(); ++i)
            points_map[i] = T_map_robot * points_robot[i];
        const Eigen::Matrix3d R = T_map_robot.linear();
        if (normals_robot != nullptr) {
            return map.AddPoints(points_map, [&](std::size_t i) {
                return Eigen::Vector3d(R * (*normals_robot)[i]);
            });
        }
        // Normals oriented towards this scan's scanner: the map keeps that orientation, so each
        // map point faces the viewpoint it was seen from (the facing rule relies on it).
        std::optional<KdTree> own;
        if (tree_robot == nullptr) tree_robot = &own.emplace(points_robot);
        NormalEstimator estimate(points_robot, *tree_robot, config.normals, config.viewpoint_robot);
        return map.AddPoints(points_map,
                             [&](std::size_t i) { return Eigen::Vector3d(R * estimate(i)); });
    }

    void RebuildMap() {
        map.Clear();
        for (std::size_t i = 0; i < scans.size(); ++i) {
            if (scans[i].in_map) Insert(scans[i].points_robot, &scans[i].normals_robot, poses[i]);
        }
    }

    PointCloudTarget& TargetOf(KeptScan& scan) {
        if (!scan.target)
            scan.target = std::make_unique<PointCloudTarget>(scan.points_robot, scan.normals_robot);
        return *scan.target;
    }

    /// Pairwise ICP edges from scan j to its nearest earlier registered scans; falls back to one
    /// edge from the scan-to-map result when none succeeds. Returns the edges added.
    std::size_t AddEdges(std::size_t j, const IcpResult& to_map) {
        std::vector<std::pair<double, std::size_t>> candidates;
        for (std::size_t i = 0; i < j; ++i) {
            const double d = (poses[i].translation() - poses[j].translation()).norm();
            if (scans[i].in_map && scans[i].registered && d < config.graph_max_pair_distance_m)
                candidates.push_back({d, i});
        }
        std::sort(candidates.begin(), candidates.end());
        candidates.resize(
            std::min(candidates.size(), static_cast<std::size_t>(config.graph_max_pairs_per_scan)));
        std::size_t added = 0;
        const SourceRangeImage* view = nullptr;  // scan j's view of free space, for every pair
        if (config.pair_icp.free_space.enabled && !candidates.empty())
            view = &ViewOf(j, scans[j].points_robot, config.pair_icp.free_space.bin_rad);
        for (const auto& [distance, i] : candidates) {
            const Eigen::Isometry3d guess = poses[i].inverse() * poses[j];
            const PointCloudTarget& target = TargetOf(scans[i]);
            const IcpResult r =
                AlignIcpChecked(scans[j].source_robot, scans[j].source_normals_robot,
                                {target, target.points(), target.normals()},
                                view, guess, config.pair_icp);
            if (!r.converged || r.inlier_fraction < config.graph_min_inlier_fraction) continue;
            edges.push_back({i, j, r.T_target_source, r.information});
            ++added;
        }
        if (added == 0 && !candidates.empty() && to_map.converged) {
            const std::size_t k = candidates.front().second;
            edges.push_back({k, j, poses[k].inverse() * poses[j], to_map.information});
            ++added;
        }
        return added;
    }

    /// Optimises, adopts the poses and rebuilds the map when they moved enough.
    PoseGraphResult Optimize(bool& rebuilt) {
        PoseGraphResult result = OptimizePoseGraph(poses, edges, config.graph);
        rebuilt = false;
        if (!result.ok) return result;
        bool moved = false;
        for (std::size_t i = 0; i < poses.size(); ++i) {
            const geometry::PoseError e = geometry::ComparePoses(poses[i], result.T_map_node[i]);
            moved |= e.translation_m > config.rebuild_translation_m ||
                     e.rotation_rad > config.rebuild_rotation_rad;
        }
        poses = result.T_map_node;
        if (moved) {
            RebuildMap();
            rebuilt = true;
        }
        return result;
    }

    /// The registration subset: source_voxel_m, or finer (surface samples grow as 1/voxel^2)
    /// when that leaves fewer than source_min_points, e.g. in small rooms.
    std::vector<Eigen::Vector3d> Source(const std::vector<Eigen::Vector3d>& points) const {
        std::vector<Eigen::Vector3d> source = VoxelDownsample(points, config.source_voxel_m);
        if (source.empty() || source.size() >= config.source_min_points) return source;
        const double ratio =
            static_cast<double>(source.size()) / static_cast<double>(config.source_min_points);
        const double voxel =
            std::max(config.insert_voxel_m, config.source_voxel_m * std::sqrt(ratio));
        return voxel <= config.insert_voxel_m ? points : VoxelDownsample(points, voxel);
    }

    /// Normals of the registration source from the denser inserted points, oriented towards the
    /// scanner (the facing rule); empty when the rule is off.
    std::vector<Eigen::Vector3d> SourceNormals(const std::vector<Eigen::Vector3d>& source,
                                               const std::vector<Eigen::Vector3d>& points,
                                               const KdTree& tree) const {
        if (!config.icp.facing_rule && !(KeepScans() && config.pair_icp.facing_rule)) return {};
        return EstimateNormalsAt(source, points, tree, config.normals, config.viewpoint_robot);
    }

    /// Registers the source (with its normals) against the map; `points` are the scan's denser
    /// points (insert_voxel_m), its view of free space for the consistency check.
    void Register(ScanRegistration& out, const std::vector<Eigen::Vector3d>& points,
                  const std::vector<Eigen::Vector3d>& source,
                  const std::vector<Eigen::Vector3d>& source_normals) {
        // The scan's view of free space against the map's surfaces.
        const SourceRangeImage* view = nullptr;
        std::vector<Eigen::Vector3d> map_points, map_normals;
        if (config.icp.free_space.enabled) {
            view = &ViewOf(out.scan_index, points, config.icp.free_space.bin_rad);
            map_points = map.Points(0);
            map_normals = map.Normals(0);
        }
        const CheckedTarget target{map, map_points, map_normals};
        out.icp = AlignIcpChecked(source, source_normals, target, view, out.T_map_robot_guess,
                                  config.icp);
        out.registered = out.icp.converged;
        out.message = (out.registered ? "registered: " : "not registered: ") + out.icp.message;
        if (!out.registered && Recoverable(out.icp.status)) {
            const GuessBound bound = BoundGuessError(unregistered_distance_m, unregistered_turn_rad,
                                                     config.recovery.odometry);
            out.recovery = RecoverPose(source, source_normals, target, view, out.T_map_robot_guess,
                                       bound, config.icp, config.recovery);
            if (out.recovery.recovered) {
                out.message = "registered (recovered): " + out.recovery.icp.message +
                              "; after: " + out.icp.message + "; " + out.recovery.message;
                out.icp = out.recovery.icp;
                out.registered = true;
            } else {
                out.message += "; recovery: " + out.recovery.message;
            }
        }
        out.T_map_robot = out.registered ? out.icp.T_target_source : out.T_map_robot_guess;
    }

    /// True when the wide search may help: the registration ran and ended without a pose.
    bool Recoverable(IcpStatus status) const {
        if (!config.recovery.enabled) return false;
        return status == IcpStatus::kMaxIterations || status == IcpStatus::kTooFewCorrespondences ||
               status == IcpStatus::kInconsistent || status == IcpStatus::kDiverged;
    }

    /// Adds the odometry from the previous scan's pose to this guess to the drift since the
    /// last registered scan (the guess is that pose composed with the odometry increment).
    void AccumulateOdometry(const Eigen::Isometry3d& guess) {
        if (poses.empty()) return;
        const Eigen::Isometry3d step = poses.back().inverse() * guess;
        unregistered_distance_m += step.translation().head<2>().norm();
        unregistered_turn_rad += std::abs(std::atan2(step.linear()(1, 0), step.linear()(0, 0)));
    }
};

ScanRegistrar::ScanRegistrar(ScanRegistrarConfig config)
    : impl_(std::make_unique<Impl>(std::move(config))) {}
ScanRegistrar::~ScanRegistrar() = default;

ScanRegistration ScanRegistrar::AddScan(const geometry::PointCloud& cloud_robot,
                                        const Eigen::Isometry3d& guess) {
    Impl& m = *impl_;
    ScanRegistration out;
    out.scan_index = m.poses.size();
    out.T_map_robot_guess = guess;
    out.T_map_robot = guess;
    if (!m.config_errors.empty()) {
        out.message = "invalid configuration: " + m.config_errors.front();
        return out;
    }
    std::vector<Eigen::Vector3d> points =
        VoxelDownsample(cloud_robot.points, m.config.insert_voxel_m);
    std::vector<Eigen::Vector3d> source = m.Source(points);
    out.source_points = source.size();
    out.first_scan = m.map.size() == 0;
    const KdTree tree(points);  // shared by the source normals and the map's normals
    std::vector<Eigen::Vector3d> source_normals =
        out.first_scan ? std::vector<Eigen::Vector3d>{} : m.SourceNormals(source, points, tree);
    if (out.first_scan) {
        out.registered = !points.empty();
        out.message = out.registered ? "first scan: defines the map" : "first scan is empty";
    } else {
        m.AccumulateOdometry(guess);
        m.Register(out, points, source, source_normals);
    }
    if (out.registered) m.unregistered_distance_m = m.unregistered_turn_rad = 0.0;
    const bool insert = !points.empty() && (out.registered || m.config.insert_unregistered_scans);
    m.poses.push_back(out.T_map_robot);
    if (m.KeepScans()) {
        KeptScan kept;
        kept.normals_robot =
            EstimateNormals(points, tree, m.config.normals, m.config.viewpoint_robot);
        kept.points_robot = std::move(points);
        kept.source_robot = std::move(source);
        kept.source_normals_robot = std::move(source_normals);
        kept.in_map = insert;
        kept.registered = out.registered;
        m.scans.push_back(std::move(kept));
        if (insert)
            out.map_points_added = m.Insert(m.scans.back().points_robot,
                                            &m.scans.back().normals_robot, out.T_map_robot);
        if (out.registered && !out.first_scan)
            out.graph_edges_added = m.AddEdges(out.scan_index, out.icp);
        if (m.config.graph_mode == PoseGraphMode::kAfterEachScan && out.graph_edges_added > 0) {
            out.graph = m.Optimize(out.map_rebuilt);
            out.graph_optimized = out.graph.ok;
            out.T_map_robot = m.poses.back();
        }
    } else if (insert) {
        out.map_points_added = m.Insert(points, nullptr, out.T_map_robot, &tree);
    }
    out.added_to_map = insert;
    out.map_points = m.map.size();
    out.T_correction =
        out.registered ? out.T_map_robot * guess.inverse() : Eigen::Isometry3d::Identity();
    return out;
}

PoseGraphResult ScanRegistrar::OptimizeGraph() {
    if (!impl_->KeepScans()) {
        PoseGraphResult r;
        r.T_map_node = impl_->poses;
        r.message = "pose graph is off: no scans were kept";
        return r;
    }
    bool rebuilt = false;
    return impl_->Optimize(rebuilt);
}

std::size_t ScanRegistrar::NumScans() const { return impl_->poses.size(); }
std::vector<Eigen::Isometry3d> ScanRegistrar::Poses() const { return impl_->poses; }
const VoxelHashMap& ScanRegistrar::Map() const { return impl_->map; }
const std::vector<PoseGraphEdge>& ScanRegistrar::GraphEdges() const { return impl_->edges; }
const ScanRegistrarConfig& ScanRegistrar::config() const { return impl_->config; }

}  // namespace ariadne::registration
