#include "evaluation/Evaluation.hpp"

#include <chrono>

namespace ariadne::evaluation {

namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

nlohmann::json AteJson(const AteResult& a) {
    return {{"poses", a.poses},
            {"translation_m", a.translation_m},
            {"rotation_deg", a.rotation_deg},
            {"max_translation_m", a.max_translation_m},
            {"max_rotation_deg", a.max_rotation_deg}};
}

nlohmann::json SliceJson(const AreaCoverageResult& s) {
    return {{"height_m", s.height_m},
            {"half_thickness_m", s.half_thickness_m},
            {"coverage", s.coverage},
            {"true_free_m2", s.true_free_m2},
            {"map_m2", s.map_m2},
            {"covered_m2", s.covered_m2},
            {"false_free_m2", s.false_free_m2},
            {"false_free_share", s.false_free_share},
            {"map_unreachable_m2", s.map_unreachable_m2},
            {"error", s.error}};
}

nlohmann::json SurfaceJson(const SurfaceCoverageResult& s, const SurfaceConfig& c) {
    return {{"coverage", s.coverage},
            {"samples", s.samples},
            {"visible_samples", s.visible_samples},
            {"covered_samples", s.covered_samples},
            {"visible_m2", s.visible_m2},
            {"covered_m2", s.covered_m2},
            {"viewpoints", s.viewpoints},
            {"cloud_points", s.cloud_points},
            {"sample_spacing_m", c.sample_spacing_m},
            {"viewpoint_spacing_m", c.viewpoint_spacing_m},
            {"scanner_height_m", c.scanner_height_m},
            {"max_range_m", c.max_range_m},
            {"covered_distance_m", c.covered_distance_m},
            {"seed", c.seed},
            {"error", s.error}};
}

}  // namespace

EvaluationResult Evaluate(const world::World& world, const RunFiles& run,
                          const EvaluationConfig& config) {
    EvaluationResult r;
    const auto t0 = Clock::now();
    r.errors = Validate(config);
    if (run.map.slices.empty()) r.errors.push_back("the map has no slice");
    if (!r.errors.empty()) return r;
    for (const mapping::SliceMap& slice : run.map.slices) {
        r.slices.push_back(EvaluateAreaCoverage(world, slice, config.area));
        if (!r.slices.back().ok()) r.errors.push_back("area: " + r.slices.back().error);
    }
    const AreaCoverageResult& first = r.slices.front();
    r.coverage_area = first.coverage;
    r.false_free_area_m2 = first.false_free_m2;
    r.false_free_share = first.false_free_share;
    r.times.area_s = Since(t0);
    const auto t1 = Clock::now();
    if (first.ok()) {
        r.surface = EvaluateSurfaceCoverage(world, first.reachable_free, run.cloud, config.surface);
        if (!r.surface.ok()) r.errors.push_back("surface: " + r.surface.error);
    }
    r.times.surface_s = Since(t1);
    const auto t2 = Clock::now();
    std::vector<PosePair> at_scans, along;
    for (const ScanPoses& s : run.scans) {
        if (s.T_world_robot) at_scans.push_back({s.T_map_robot, *s.T_world_robot});
    }
    for (const TrajectoryRow& row : run.trajectory)
        along.push_back({row.T_map_robot, row.T_world_robot});
    r.ate = ComputeAte(at_scans);
    r.trajectory_ate = ComputeAte(along);
    r.collisions = SweepCollisions(world, run.trajectory, config.collision);
    r.times.trajectory_s = Since(t2);
    r.times.total_s = Since(t0);
    return r;
}

EvaluationResult EvaluateRunDir(const world::World& world, const std::filesystem::path& dir,
                                const EvaluationConfig& config) {
    const auto t0 = Clock::now();
    RunFilesResult files = ReadRunFiles(dir);
    if (!files.ok()) {
        EvaluationResult r;
        r.errors = std::move(files.errors);
        return r;
    }
    EvaluationResult r = Evaluate(world, files.files, config);
    r.times.total_s = Since(t0);  // includes reading the files
    return r;
}

nlohmann::json ToJson(const EvaluationResult& r, const EvaluationConfig& config) {
    nlohmann::json slices = nlohmann::json::array();
    for (const AreaCoverageResult& s : r.slices) slices.push_back(SliceJson(s));
    nlohmann::json contacts = nlohmann::json::array();
    for (const Collision& c : r.collisions.collisions) {
        contacts.push_back({{"stamp_s", c.stamp_s},
                            {"duration_s", c.duration_s},
                            {"object", c.object_name},
                            {"pose",
                             {{"x_m", c.T_world_robot.x_m},
                              {"y_m", c.T_world_robot.y_m},
                              {"yaw_rad", c.T_world_robot.yaw_rad}}}});
    }
    return {{"format", kEvaluationFormat},
            {"ok", r.ok()},
            {"coverage_area", r.coverage_area},
            {"coverage_surface", r.surface.coverage},
            {"false_free_area_m2", r.false_free_area_m2},
            {"false_free_share", r.false_free_share},
            {"ate_translation_m", r.ate.translation_m},
            {"ate_rotation_deg", r.ate.rotation_deg},
            {"collisions", r.collisions.collisions.size()},
            {"area", {{"slices", slices}}},
            {"surface", SurfaceJson(r.surface, config.surface)},
            {"ate", AteJson(r.ate)},
            {"trajectory_ate", AteJson(r.trajectory_ate)},
            {"collision_list", contacts},
            {"poses_checked", r.collisions.poses_checked},
            {"times_s",
             {{"area", r.times.area_s},
              {"surface", r.times.surface_s},
              {"trajectory", r.times.trajectory_s},
              {"total", r.times.total_s}}},
            {"errors", r.errors}};
}

}  // namespace ariadne::evaluation
