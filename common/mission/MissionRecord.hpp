#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/Pose2.hpp"
#include "mission/Explorer.hpp"

namespace ariadne::mission {

/// Version of report.json's layout (member "format").
inline constexpr const char* kReportFormat = "ariadne-report/1";

/// One sample of trajectory.csv: sim time, and the true, odometry and corrected poses.
struct TrajectorySample {
    double stamp_s = 0.0;
    geometry::Pose2 T_world_robot;  ///< ground truth (world = map = odom at the start)
    geometry::Pose2 T_odom_robot;   ///< raw odometry
    geometry::Pose2 T_map_robot;    ///< corrected: T_map_odom * T_odom_robot
};

/// What became of the drive after a scan.
struct DriveRecord {
    bool attempted = false;
    bool reached = false;         ///< every goal of the route succeeded
    std::string status;           ///< last goal state ("succeeded", "aborted", ...)
    std::string reason;           ///< its reason/message
    std::size_t goals = 0;        ///< goals sent (route waypoints + the view)
    double path_length_m = 0.0;   ///< true distance driven, m
    double rotation_rad = 0.0;    ///< true absolute rotation, rad
    double duration_s = 0.0;      ///< sim time, s
    std::size_t collisions = 0;   ///< collisions of the true body with the world
};

/// One row of report.json's "scans".
struct ScanRecord {
    std::size_t index = 0;
    double stamp_start_s = 0.0;
    double stamp_end_s = 0.0;
    geometry::Pose2 T_odom_robot;
    geometry::Pose2 T_map_robot;                  ///< registered
    std::optional<geometry::Pose2> T_world_robot; ///< ground truth, when known (simulation)
    nlohmann::json icp;                           ///< registration diagnostics
    nlohmann::json plan;                          ///< planning::PlanToJson without candidates
    std::string choice;                           ///< how the configured planner chose
    double free_area_m2 = 0.0;
    double unseen_length_m = 0.0;
    std::size_t objects_total = 0;
    std::size_t objects_on_walls = 0;  ///< of this scan, left out as the map's walls
    std::size_t objects_cut_free = 0;  ///< kept objects whose region this scan's free space cut
    std::optional<double> map_coverage;  ///< share of the true free space in the map (simulation)
    CycleTimes times;
    DriveRecord drive;
};

/// The whole run: rows, trajectory and the summary's inputs.
struct MissionRecord {
    std::string world;
    std::string planner;
    std::uint64_t seed = 0;
    std::string resolution;            ///< "181x256"
    std::vector<double> slice_heights_m;
    std::vector<ScanRecord> scans;
    std::vector<TrajectorySample> trajectory;
    std::string terminated;            ///< why the mission ended
    double wall_time_s = 0.0;
    double sim_time_s = 0.0;
    std::size_t collisions = 0;
    std::optional<double> coverage_area;     ///< from the evaluation, when available
    std::optional<double> coverage_surface;  ///< from the evaluation, when available
    std::string coverage_note;               ///< why the coverage fields are null
    /// Share of the true free space (first slice band) inside the final map (simulation only).
    std::optional<double> map_free_area_coverage;
};

/// An empty record of a run: world label, planner, seed, resolution "<points>x<slices>", slice
/// heights and the note on the coverage fields. Shared by the in-process mission and the mapper.
MissionRecord MakeMissionRecord(const std::string& world, const MissionConfig& config,
                                int points_per_slice, int slices);

/// A row from a cycle's result (drive and ground truth filled in later by the runner).
ScanRecord MakeScanRecord(const ScanCycleResult& cycle, double stamp_start_s, double stamp_end_s);

/// ATE over the scans with ground truth: RMS of the registered-vs-true position error (m) and
/// of the heading error (deg). Nothing without ground truth.
struct Ate {
    double translation_m = 0.0;
    double rotation_deg = 0.0;
    std::size_t poses = 0;
};
std::optional<Ate> ComputeAte(const std::vector<ScanRecord>& scans);

/// report.json (docs/mission.md): format, world, planner, seed, resolution, slices, scans[],
/// summary{scans, path_length_m, rotation_rad, collisions, terminated, coverage_area,
/// coverage_surface, coverage_note, ate_translation_m, ate_rotation_deg, wall_time_s,
/// sim_time_s, free_area_m2, planning_time_ms}.
nlohmann::json ReportToJson(const MissionRecord& record);

/// The problems of a report.json document against the schema of docs/mission.md (empty: valid).
std::vector<std::string> CheckReportSchema(const nlohmann::json& report);

}  // namespace ariadne::mission
