// bench_mission_explore [--worlds a,b] [--planners nbv,random,frontier] [--seeds N]
//                       [--slices 256] [--max-scans N] [--approach 0|1]
//                       [--max-unresolved-views N]
//                       [--heading-drift-per-m X] [--heading-walk X]  (RolloutConfig drift terms)
//                       [--seen-free 0|1] [--stop-over 0|1]  (MissionConfig seen_free, stop_over)
//                       [--stop-before 0|1] [--door-passes 0|1]  (stop_over.before_a_leg,
//                       planning.router.door_passes) [--map-unregistered 0|1]
//                       [--router-outlines 0|1]  (MissionConfig::router_object_outlines)
//                       [--compete 0|1]  (planning.approach.compete_with_views)
//                       [--cycle-window N] [--recovery 0|1]  (registration: IcpConfig, PoseRecovery)
// Explores each world with each planner over seeds 1..N (in-process simulated mission) and
// prints a markdown table: scans and path length to reach 90 % and 95 % of the true free space
// (the map's share, world::ComputeFreeSpace), final share, collisions, planning and wall time.
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "mission/SimulatedMission.hpp"
#include "world/WorldLoader.hpp"

namespace {

using namespace ariadne;

/// The value of a numeric option (`parse` as strtol or strtod); a message naming the option and
/// exit code 2 when it is not one.
template <typename Parse>
auto Number(const std::string& key, const std::string& value, const char* what, Parse&& parse) {
    char* end = nullptr;
    errno = 0;
    const auto v = parse(value.c_str(), &end);
    if (value.empty() || *end != '\0' || errno != 0) {
        std::fprintf(stderr, "bench_mission_explore: %s: '%s' is not %s\n", key.c_str(),
                     value.c_str(), what);
        std::exit(2);
    }
    return v;
}

int Int(const std::string& key, const std::string& value) {
    const long v = Number(key, value, "an integer",
                          [](const char* s, char** end) { return std::strtol(s, end, 10); });
    if (v < INT_MIN || v > INT_MAX) {
        std::fprintf(stderr, "bench_mission_explore: %s: %ld is out of range\n", key.c_str(), v);
        std::exit(2);
    }
    return static_cast<int>(v);
}

double Real(const std::string& key, const std::string& value) {
    return Number(key, value, "a number", [](const char* s, char** end) { return std::strtod(s, end); });
}

std::vector<std::string> Split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream stream(s);
    for (std::string item; std::getline(stream, item, ',');) out.push_back(item);
    return out;
}

struct Mark {
    std::optional<std::size_t> scans;
    double path_m = 0.0;
};

Mark Reach(const mission::MissionRecord& r, double share) {
    double path = 0.0;
    for (const auto& s : r.scans) {
        if (s.map_coverage && *s.map_coverage >= share) return {s.index + 1, path};
        path += s.drive.path_length_m;
    }
    return {};
}

std::string Mean(const std::vector<double>& v, std::size_t runs, const char* fmt) {
    if (v.empty()) return "never";
    double sum = 0.0;
    for (double x : v) sum += x;
    char buf[64];
    std::snprintf(buf, sizeof(buf), fmt, sum / static_cast<double>(v.size()));
    std::string out = buf;
    if (v.size() < runs) out += " (" + std::to_string(v.size()) + "/" + std::to_string(runs) + ")";
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> worlds = {"small_room", "castle_hall", "office_floor",
                                       "cluttered_hall"};
    std::vector<std::string> planners = {"nbv", "random", "frontier"};
    int seeds = 3, first_seed = 1, slices = 256, max_scans = 60;
    const planning::PlanningConfig defaults;
    bool approach = defaults.approach.enabled;
    int max_unresolved = defaults.exhaustion.max_unresolved_views;
    const mission::MissionConfig mission_defaults;
    double clearance_m = mission_defaults.rollout.clearance_m;
    double heading_per_m = mission_defaults.rollout.heading_drift_per_m;
    double heading_walk = mission_defaults.rollout.heading_walk_per_sqrt_m;
    double max_route_m = mission_defaults.route_cut.max_route_m;
    int returns = mission_defaults.return_obstacles.enabled ? 1 : 0;
    double min_inliers = mission_defaults.registration.icp.min_inlier_fraction;
    int objects = mission_defaults.objects_as_obstacles ? 1 : 0;
    double path_radius = mission_defaults.driven_path_free_radius_m;
    int turns = mission_defaults.maneuver.turn_first ? 1 : 0;
    int ceiling = mission_defaults.ceiling_from_earlier_scans ? 1 : 0;
    double walls_m = mission_defaults.mapped_structure.tolerance_m;
    int disc_returns = mission_defaults.standing_disc_clear_of_returns ? 1 : 0;
    int seen_free = mission_defaults.seen_free.enabled ? 1 : 0;
    int stop_over = mission_defaults.stop_over.enabled ? 1 : 0;
    int stop_before = mission_defaults.stop_over.before_a_leg ? 1 : 0;
    int door_passes = mission_defaults.planning.router.door_passes ? 1 : 0;
    int map_unregistered = mission_defaults.map_unregistered_scans ? 1 : 0;
    int router_outlines = mission_defaults.router_object_outlines ? 1 : 0;
    int compete = defaults.approach.compete_with_views ? 1 : 0;
    int cycle_window = mission_defaults.registration.icp.cycle_window;
    int recovery = mission_defaults.registration.recovery.enabled ? 1 : 0;
    int see_through = mission_defaults.return_obstacles.forget_seen_through ? 1 : 0;
    int estimate_noise = mission_defaults.registration.estimate_noise ? 1 : 0;
    double floor_margin = mission_defaults.seen_free.floor_margin_m;
    int escape_release = mission_defaults.rollout.escape_drift_from_release ? 1 : 0;
    int back_off = 1, back_off_untrapped = mission_defaults.back_off.also_when_not_trapped ? 1 : 0;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            std::printf("usage: bench_mission_explore [--option value]...\n"
                "options (each takes a value): --worlds --planners --seeds --first-seed --slices"
                " --max-scans --approach --max-unresolved-views --clearance"
                " --heading-drift-per-m --heading-walk --max-route --returns --min-inliers"
                " --objects --path-radius --turns --ceiling --walls --disc-returns --seen-free"
                " --stop-over --stop-before --door-passes --map-unregistered --router-outlines"
                " --compete --cycle-window --recovery --see-through --estimate-noise"
                " --floor-margin --escape-release --back-off --back-off-untrapped\n");
            return 0;
        }
    }
    if (argc % 2 == 0) {  // an option without its value
        std::fprintf(stderr, "bench_mission_explore: option %s has no value\n", argv[argc - 1]);
        return 2;
    }
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i], value = argv[i + 1];
        if (key == "--worlds") worlds = Split(value);
        else if (key == "--planners") planners = Split(value);
        else if (key == "--seeds") seeds = Int(key, value);
        else if (key == "--first-seed") first_seed = Int(key, value);
        else if (key == "--slices") slices = Int(key, value);
        else if (key == "--max-scans") max_scans = Int(key, value);
        else if (key == "--approach") approach = Int(key, value) != 0;
        else if (key == "--max-unresolved-views") max_unresolved = Int(key, value);
        else if (key == "--clearance") clearance_m = Real(key, value);
        else if (key == "--heading-drift-per-m") heading_per_m = Real(key, value);
        else if (key == "--heading-walk") heading_walk = Real(key, value);
        else if (key == "--max-route") max_route_m = Real(key, value);
        else if (key == "--returns") returns = Int(key, value);
        else if (key == "--min-inliers") min_inliers = Real(key, value);
        else if (key == "--objects") objects = Int(key, value);
        else if (key == "--path-radius") path_radius = Real(key, value);
        else if (key == "--turns") turns = Int(key, value);
        else if (key == "--ceiling") ceiling = Int(key, value);
        else if (key == "--walls") walls_m = Real(key, value);
        else if (key == "--disc-returns") disc_returns = Int(key, value);
        else if (key == "--seen-free") seen_free = Int(key, value);
        else if (key == "--stop-over") stop_over = Int(key, value);
        else if (key == "--stop-before") stop_before = Int(key, value);
        else if (key == "--door-passes") door_passes = Int(key, value);
        else if (key == "--map-unregistered") map_unregistered = Int(key, value);
        else if (key == "--router-outlines") router_outlines = Int(key, value);
        else if (key == "--compete") compete = Int(key, value);
        else if (key == "--cycle-window") cycle_window = Int(key, value);
        else if (key == "--recovery") recovery = Int(key, value);
        else if (key == "--see-through") see_through = Int(key, value);
        else if (key == "--estimate-noise") estimate_noise = Int(key, value);
        else if (key == "--floor-margin") floor_margin = Real(key, value);
        else if (key == "--escape-release") escape_release = Int(key, value);
        else if (key == "--back-off") back_off = Int(key, value);
        else if (key == "--back-off-untrapped") back_off_untrapped = Int(key, value);
        else { std::fprintf(stderr, "bench_mission_explore: unknown option %s (--help)\n", key.c_str()); return 2; }
    }
    std::printf("| world | planner | runs | scans to 90 %% | path to 90 %%, m | scans to 95 %% | "
                "path to 95 %%, m | final coverage | scans | path, m | collisions | "
                "planning, s/run | wall, s/run |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& name : worlds) {
        const auto loaded = world::LoadWorldFile(std::string(ARIADNE_WORLDS_DIR) + "/" + name + ".yaml");
        if (!loaded.ok()) { std::fprintf(stderr, "%s\n", loaded.ErrorText().c_str()); return 1; }
        for (const std::string& planner : planners) {
            std::vector<double> s90, p90, s95, p95, final_cov, scans, path, plan_s, wall_s;
            std::size_t collisions = 0;
            for (int seed = first_seed; seed < first_seed + seeds; ++seed) {
                mission::SimulatedMissionConfig config;
                config.mission.planner = *mission::ParsePlannerKind(planner);
                config.mission.seed = config.robot.seed = config.laser.seed =
                    static_cast<std::uint64_t>(seed);
                config.mission.max_scans = max_scans;
                config.mission.planning.approach.enabled = approach;
                config.mission.planning.exhaustion.max_unresolved_views = max_unresolved;
                config.mission.rollout.clearance_m = clearance_m;
                config.mission.rollout.heading_drift_per_m = heading_per_m;
                config.mission.rollout.heading_walk_per_sqrt_m = heading_walk;
                if (back_off == 0) config.mission.back_off.distances_m.clear();
                config.mission.return_obstacles.enabled = returns != 0;
                config.mission.route_cut.max_route_m = max_route_m;
                config.mission.registration.icp.min_inlier_fraction = min_inliers;
                config.mission.driven_path_free_radius_m = path_radius;
                config.mission.objects_as_obstacles = objects != 0;
                config.mission.maneuver.turn_first = config.mission.maneuver.turn_last = turns != 0;
                config.mission.back_off.also_when_not_trapped = back_off_untrapped != 0;
                config.mission.ceiling_from_earlier_scans = ceiling != 0;
                config.mission.mapped_structure.tolerance_m = walls_m;
                config.mission.standing_disc_clear_of_returns = disc_returns != 0;
                config.mission.seen_free.enabled = seen_free != 0;
                config.mission.stop_over.enabled = stop_over != 0;
                config.mission.stop_over.before_a_leg = stop_before != 0;
                config.mission.planning.router.door_passes = door_passes != 0;
                config.mission.map_unregistered_scans = map_unregistered != 0;
                config.mission.router_object_outlines = router_outlines != 0;
                config.mission.planning.approach.compete_with_views = compete != 0;
                config.mission.registration.icp.cycle_window = cycle_window;
                config.mission.registration.recovery.enabled = recovery != 0;
                config.mission.return_obstacles.forget_seen_through = see_through != 0;
                config.mission.registration.estimate_noise = estimate_noise != 0;
                config.mission.seen_free.floor_margin_m = floor_margin;
                config.mission.rollout.escape_drift_from_release = escape_release != 0;
                config.laser.geometry.slices = slices;
                config.laser.threads = 0;
                const mission::MissionRecord r =
                    mission::RunSimulatedMission(*loaded.world, config, {}, {}, {}, nullptr);
                if (auto m = Reach(r, 0.90); m.scans) s90.push_back(double(*m.scans)), p90.push_back(m.path_m);
                if (auto m = Reach(r, 0.95); m.scans) s95.push_back(double(*m.scans)), p95.push_back(m.path_m);
                final_cov.push_back(100.0 * r.map_free_area_coverage.value_or(0.0));
                scans.push_back(double(r.scans.size()));
                double p = 0.0, plan_ms = 0.0;
                for (const auto& s : r.scans) p += s.drive.path_length_m, plan_ms += s.times.planning_ms;
                path.push_back(p);
                plan_s.push_back(plan_ms / 1000.0);
                wall_s.push_back(r.wall_time_s);
                collisions += r.collisions;
                double worst_pose_m = 0.0;  // registered against true position, worst scan
                double sum2_m2 = 0.0;        // ... and their RMS over the scans (ATE)
                std::size_t with_truth = 0;
                for (const auto& s : r.scans) {
                    if (!s.T_world_robot) continue;
                    const double e =
                        (s.T_map_robot.Translation() - s.T_world_robot->Translation()).norm();
                    worst_pose_m = std::max(worst_pose_m, e);
                    sum2_m2 += e * e;
                    ++with_truth;
                }
                const double ate_m =
                    with_truth == 0 ? 0.0 : std::sqrt(sum2_m2 / static_cast<double>(with_truth));
                std::fprintf(stderr,
                             "%s %s seed %d: %zu scans, %.1f m, %.1f %%, %zu collisions, %s, "
                             "worst pose error %.3f m, ATE %.4f m, %.1f s\n",
                             name.c_str(), planner.c_str(), seed, r.scans.size(), p,
                             final_cov.back(), r.collisions, r.terminated.c_str(), worst_pose_m,
                             ate_m, r.wall_time_s);
            }
            const auto runs = static_cast<std::size_t>(seeds);
            std::printf("| %s | %s | %d | %s | %s | %s | %s | %s %% | %s | %s | %zu | %s | %s |\n",
                        name.c_str(), planner.c_str(), seeds, Mean(s90, runs, "%.1f").c_str(),
                        Mean(p90, runs, "%.1f").c_str(), Mean(s95, runs, "%.1f").c_str(),
                        Mean(p95, runs, "%.1f").c_str(), Mean(final_cov, runs, "%.1f").c_str(),
                        Mean(scans, runs, "%.1f").c_str(), Mean(path, runs, "%.1f").c_str(),
                        collisions, Mean(plan_s, runs, "%.2f").c_str(),
                        Mean(wall_s, runs, "%.1f").c_str());
            std::fflush(stdout);
        }
    }
    return 0;
}
