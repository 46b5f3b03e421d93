#include "mission/MissionRecord.hpp"

#include <cmath>

#include "geometry/Angles.hpp"
#include "planning/PlanJson.hpp"

namespace ariadne::mission {

namespace {

nlohmann::json PoseJson(const geometry::Pose2& p) {
    return {{"x_m", p.x_m}, {"y_m", p.y_m}, {"yaw_rad", p.yaw_rad}};
}

nlohmann::json IcpJson(const registration::ScanRegistration& r) {
    return {{"first_scan", r.first_scan},
            {"registered", r.registered},
            {"status", registration::ToString(r.icp.status)},
            {"iterations", r.icp.iterations},
            {"inlier_fraction", r.icp.inlier_fraction},
            {"rmse_m", r.icp.rmse_m},
            {"source_points", r.source_points},
            {"map_points", r.map_points},
            {"correction", PoseJson(geometry::FromIsometry3(r.T_correction))},
            {"message", r.message}};
}

nlohmann::json DriveJson(const DriveRecord& d) {
    return {{"attempted", d.attempted},       {"reached", d.reached},
            {"status", d.status},             {"reason", d.reason},
            {"goals", d.goals},               {"path_length_m", d.path_length_m},
            {"rotation_rad", d.rotation_rad}, {"duration_s", d.duration_s},
            {"collisions", d.collisions}};
}

nlohmann::json OptionalNumber(const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

MissionRecord MakeMissionRecord(const std::string& world, const MissionConfig& config,
                                int points_per_slice, int slices) {
    MissionRecord record;
    record.world = world;
    record.planner = std::string(ToString(config.planner));
    record.seed = config.seed;
    record.resolution = std::to_string(points_per_slice) + "x" + std::to_string(slices);
    for (const auto& s : config.mapping.slice.slices) record.slice_heights_m.push_back(s.height_m);
    record.coverage_note =
        "coverage_area/coverage_surface come from common/evaluation (ariadne evaluate), which "
        "this build does not have; see summary.map_free_area_coverage for the map's share of "
        "the true free space at the first slice";
    return record;
}

ScanRecord MakeScanRecord(const ScanCycleResult& cycle, double stamp_start_s, double stamp_end_s) {
    ScanRecord row;
    row.index = cycle.scan_index;
    row.stamp_start_s = stamp_start_s;
    row.stamp_end_s = stamp_end_s;
    row.T_odom_robot = cycle.T_odom_robot;
    row.T_map_robot = cycle.T_map_robot;
    row.icp = IcpJson(cycle.registration);
    row.plan = cycle.planned ? planning::PlanToJson(cycle.plan, false) : nlohmann::json(nullptr);
    row.choice = cycle.choice.how;
    row.free_area_m2 = cycle.free_area_m2;
    row.unseen_length_m = cycle.unseen_length_m;
    row.objects_total = cycle.objects_total;
    row.objects_on_walls = cycle.objects_on_walls;
    row.objects_cut_free = cycle.objects_cut_free;
    row.times = cycle.times;
    return row;
}

std::optional<Ate> ComputeAte(const std::vector<ScanRecord>& scans) {
    Ate ate;
    double sum_t = 0.0, sum_r = 0.0;
    for (const ScanRecord& s : scans) {
        if (!s.T_world_robot) continue;
        const double dx = s.T_map_robot.x_m - s.T_world_robot->x_m;
        const double dy = s.T_map_robot.y_m - s.T_world_robot->y_m;
        const double dyaw = geometry::AngleDiff(s.T_map_robot.yaw_rad, s.T_world_robot->yaw_rad);
        sum_t += dx * dx + dy * dy;
        sum_r += dyaw * dyaw;
        ++ate.poses;
    }
    if (ate.poses == 0) return std::nullopt;
    ate.translation_m = std::sqrt(sum_t / static_cast<double>(ate.poses));
    ate.rotation_deg = geometry::RadToDeg(std::sqrt(sum_r / static_cast<double>(ate.poses)));
    return ate;
}

nlohmann::json ReportToJson(const MissionRecord& record) {
    nlohmann::json scans = nlohmann::json::array();
    double path_m = 0.0, rotation_rad = 0.0, planning_ms = 0.0;
    for (const ScanRecord& s : record.scans) {
        path_m += s.drive.path_length_m;
        rotation_rad += s.drive.rotation_rad;
        planning_ms += s.times.planning_ms;
        scans.push_back({{"index", s.index},
                         {"stamp_start_s", s.stamp_start_s},
                         {"stamp_end_s", s.stamp_end_s},
                         {"odometry_pose", PoseJson(s.T_odom_robot)},
                         {"registered_pose", PoseJson(s.T_map_robot)},
                         {"true_pose", s.T_world_robot ? PoseJson(*s.T_world_robot)
                                                       : nlohmann::json(nullptr)},
                         {"icp", s.icp},
                         {"plan", s.plan},
                         {"choice", s.choice},
                         {"free_area_m2", s.free_area_m2},
                         {"unseen_length_m", s.unseen_length_m},
                         {"objects", s.objects_total},
                         {"objects_on_walls", s.objects_on_walls},
                         {"objects_cut_free", s.objects_cut_free},
                         {"map_free_area_coverage", OptionalNumber(s.map_coverage)},
                         {"times_ms",
                          {{"processing", s.times.processing_ms},
                           {"registration", s.times.registration_ms},
                           {"mapping", s.times.mapping_ms},
                           {"planning", s.times.planning_ms}}},
                         {"drive", DriveJson(s.drive)}});
    }
    const std::optional<Ate> ate = ComputeAte(record.scans);
    nlohmann::json summary = {
        {"scans", record.scans.size()},
        {"path_length_m", path_m},
        {"rotation_rad", rotation_rad},
        {"collisions", record.collisions},
        {"terminated", record.terminated},
        {"coverage_area", OptionalNumber(record.coverage_area)},
        {"coverage_surface", OptionalNumber(record.coverage_surface)},
        {"ate_translation_m", ate ? nlohmann::json(ate->translation_m) : nlohmann::json(nullptr)},
        {"ate_rotation_deg", ate ? nlohmann::json(ate->rotation_deg) : nlohmann::json(nullptr)},
        {"wall_time_s", record.wall_time_s},
        {"sim_time_s", record.sim_time_s},
        {"free_area_m2", record.scans.empty() ? 0.0 : record.scans.back().free_area_m2},
        {"planning_time_ms", planning_ms},
        {"map_free_area_coverage", OptionalNumber(record.map_free_area_coverage)},
    };
    if (!record.coverage_note.empty()) summary["coverage_note"] = record.coverage_note;
    return {{"format", kReportFormat},  {"world", record.world},
            {"planner", record.planner}, {"seed", record.seed},
            {"resolution", record.resolution}, {"slice_heights_m", record.slice_heights_m},
            {"scans", scans},            {"summary", summary}};
}

std::vector<std::string> CheckReportSchema(const nlohmann::json& report) {
    std::vector<std::string> errors;
    auto need = [&](const nlohmann::json& obj, const std::string& where, const char* key,
                    bool (nlohmann::json::*is)() const noexcept, bool nullable) {
        if (!obj.is_object() || !obj.contains(key)) {
            errors.push_back(where + "/" + key + ": missing");
        } else if (!(obj.at(key).*is)() && !(nullable && obj.at(key).is_null())) {
            errors.push_back(where + "/" + key + ": wrong type");
        }
    };
    using J = nlohmann::json;
    need(report, "", "format", &J::is_string, false);
    need(report, "", "scans", &J::is_array, false);
    need(report, "", "summary", &J::is_object, false);
    if (!errors.empty()) return errors;
    const J& s = report.at("summary");
    for (const char* key : {"scans", "path_length_m", "rotation_rad", "collisions", "wall_time_s",
                            "sim_time_s"}) {
        need(s, "/summary", key, &J::is_number, false);
    }
    need(s, "/summary", "terminated", &J::is_string, false);
    for (const char* key : {"coverage_area", "coverage_surface", "ate_translation_m",
                            "ate_rotation_deg"}) {
        need(s, "/summary", key, &J::is_number, true);
    }
    for (std::size_t i = 0; i < report.at("scans").size(); ++i) {
        const J& row = report.at("scans")[i];
        const std::string where = "/scans/" + std::to_string(i);
        for (const char* key : {"odometry_pose", "registered_pose", "icp", "drive"}) {
            need(row, where, key, &J::is_object, false);
        }
        need(row, where, "true_pose", &J::is_object, true);
        need(row, where, "plan", &J::is_object, true);  // null: nothing planned (map-only)
    }
    return errors;
}

}  // namespace ariadne::mission
