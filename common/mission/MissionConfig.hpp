#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/CollisionScene.hpp"
#include "control/Maneuver.hpp"
#include "control/Rollout.hpp"
#include "mapping/MappingConfig.hpp"
#include "mission/BackOff.hpp"
#include "mission/MappedStructure.hpp"
#include "mission/ReturnObstacles.hpp"
#include "mission/RouteCutConfig.hpp"
#include "mission/SeenFreeSpace.hpp"
#include "mission/StopOverConfig.hpp"
#include "planning/PlanningConfig.hpp"
#include "registration/GuessUncertainty.hpp"
#include "registration/ScanRegistrarConfig.hpp"
#include "scan_processing/ScanProcessingConfig.hpp"

namespace ariadne::mission {

/// Which view planner picks the next scan pose.
enum class PlannerKind : std::uint8_t {
    kNextBestView,  ///< the paper's next best view (planning::PlanNextBestView)
    kRandom,        ///< baseline: a random admissible, reachable candidate
    kFrontier,      ///< baseline: drive to the nearest unseen edge
};

/// "nbv", "random", "frontier".
std::string_view ToString(PlannerKind kind);
/// Parses "nbv" / "random" / "frontier"; nothing for anything else.
std::optional<PlannerKind> ParsePlannerKind(std::string_view name);

/// Settings of the object map: boxes of every scan merged in the map frame.
struct ObjectMapConfig {
    double merge_overlap_ratio = 0.3;  ///< boxes whose footprints overlap by this share of the
                                       ///< smaller one (and in z) are one object, unitless
    double max_merged_extent_m = 6.0;  ///< merges that would grow a box beyond this are refused, m
};

/// Everything one mission cycle needs: the configs of each module, the planner and the limits.
struct MissionConfig {
    scan_processing::ScanProcessingConfig scan_processing;
    /// Scan-to-map registration. An exploring robot's scan sees mostly what the map does not
    /// hold yet (that is why it was taken), so the share of its points with a partner in the
    /// map is low by design: the mission accepts 10 % (registration's default, 20 %, refused
    /// views into a room through its door and along a corridor, whose walls the map held only
    /// at grazing incidence; office_floor kept odometry for 13 scans in a row, docs/mission.md).
    /// A wrong pose is still refused by the constraint and free-space checks.
    registration::ScanRegistrarConfig registration = [] {
        registration::ScanRegistrarConfig r;
        r.icp.min_inlier_fraction = 0.1;
        return r;
    }();
    mapping::MappingConfig mapping;
    planning::PlanningConfig planning;
    /// The reachability check (must match the motor's controller). The mission asks for 3 cm
    /// of clearance around the body: map corners are cut by up to the rays' spacing where a
    /// wall ends at a door (4-7 cm measured at office_floor's jambs) and the drive follows
    /// odometry. Over 5 seeds x 4 worlds (nbv): 13 contacts with 0 cm, 3 with 3 cm, 6 with
    /// 5 cm (docs/mission.md).
    control::RolloutConfig rollout = [] {
        control::RolloutConfig r;
        r.clearance_m = 0.03;
        // The drive runs on odometry: the clearance grows with the drift the robot's odometry
        // is specified for, here the simulated drive's (control::OdometryErrorModel, wheel base
        // b = 0.5 m): the wheel base 1 % off, so 1 % of every turn becomes heading error; the
        // wheel radii +-0.1 %, a heading error of 0.002 / b per metre; slip of 0.5 cm per
        // sqrt(m) on each wheel, a heading random walk of sqrt(2) 0.005 / b per sqrt(m) (one
        // sigma); 1 cm per metre for the rest. A real robot sets its own. The numbers are
        // registration's odometry model (registration::OdometryDriftModel), which sizes the
        // search after a lost scan by the same drift.
        const registration::OdometryDriftModel odometry;
        r.drift_per_m = odometry.drift_per_m;
        r.heading_drift_per_rad = odometry.heading_drift_per_rad;
        r.heading_drift_per_m = odometry.heading_drift_per_m;
        r.heading_walk_per_sqrt_m = odometry.heading_walk_per_sqrt_m;
        return r;
    }();
    control::SceneConfig scene;
    /// Where the controller's own path touches something, the check (and the drive) may turn on
    /// the spot before and after a leg (control::PlanManeuver).
    control::ManeuverConfig maneuver;
    ObjectMapConfig objects;
    PlannerKind planner = PlannerKind::kNextBestView;
    int max_scans = 60;          ///< the mission ends after this many scans
    /// false: map only (ariadne-mapper --no-plan, recorded scans): each scan is processed,
    /// registered and merged, nothing is planned and no drive is judged; only max_scans ends it.
    bool plan_views = true;
    std::uint64_t seed = 1;      ///< seeds the planners' candidate draws (per scan derived)
    bool objects_as_obstacles = true;  ///< the planner and rollout avoid the segmented boxes
    /// The floor under the robot is free (it stands there): each scan's slice polygons are
    /// united with the robot's footprint grown by this margin, its new edges unseen. Without it
    /// the body behind the 180 deg fan lies outside the first scan's polygon and the rollout
    /// could not start. Negative disables it, m.
    double standing_footprint_margin_m = 0.05;
    /// The region united with each scan's polygon is the disc the robot sweeps turning on the
    /// spot (grown by the margin), not just its footprint: the robot stands there and can turn
    /// there (views are only chosen where it can). With the bare footprint the first scan, whose
    /// 180 deg fan starts at the scanner, leaves the robot's rear in a 5 cm pocket, and every
    /// view that needs a turn at the start collides with the pocket at once (office_floor: 32
    /// of 32 checks).
    bool standing_turning_disc = true;
    /// The turning disc shrinks to the scan's nearest return over the robot's height, the
    /// footprint stays (StandingRegion): a door jamb within the disc of a view next to it had
    /// been taken for free floor, 9 cm into the jamb (office_floor seed 2).
    bool standing_disc_clear_of_returns = true;
    /// The floor the robot drove over since the last scan is free up to its height too: after a
    /// drive that arrived (within 0.15 m of its last goal), discs of this radius every 0.2 m
    /// along the planned route are cut off the objects (ObjectMap::AddFreeDisc; what was
    /// measured is never cut). Half the body's width less 3 cm for the drift, m; < 0 disables.
    /// Door jambs' boxes grown into a door the robot had come through locked it in the room
    /// (office_floor, docs/mission.md).
    double driven_path_free_radius_m = 0.27;
    /// A scan that finds no ceiling surface takes the ceiling of the nearest earlier scan that
    /// found one (ClassificationConfig::assumed_ceiling_z_m), so that the ceiling returns it saw
    /// through a door fall in the ceiling band. office_floor (seed 2): a scan 0.7 m in front of a
    /// wall found none, and the corridor's ceiling seen through the door, chained to the far
    /// wall's foot, became an 8 m object across the corridor.
    bool ceiling_from_earlier_scans = true;
    /// true: a scan whose registration failed (left at its odometry guess, and kept out of the
    /// 3D map by the registrar) still adds its polygons, returns, objects and seen free space
    /// to the 2D map. false: only the region the robot stands on, so that the 2D map holds what
    /// the 3D map holds, and the planner's overlap with seen edges is overlap the registration
    /// can use. office_floor seed 32: an unregistered scan's view through a door counted as
    /// overlap for the next view, which failed to register too, 2.5 deg off (docs/mission.md).
    bool map_unregistered_scans = false;
    /// The planner's router keeps clear of the objects' convex footprints (as the rollout does)
    /// instead of their least-area boxes (PlanningInput::obstacle_outlines).
    bool router_object_outlines = true;
    /// Objects whose returns lie on the first slice's seen edges are the map's walls and stay
    /// out of the object map (MappedStructure.hpp). office_floor: door jambs seen through doors.
    MappedStructureConfig mapped_structure;
    /// The mission ends ("stuck") when this many drives in a row left the robot where it was
    /// (odometry moved less than 1 cm and 0.5 deg between the scans): each failed at its start,
    /// so the map and the world disagree there (a collision where the map shows free space) and
    /// replanning on the same map repeats it. office_floor (seed 2) collided 51 times in a row
    /// at one spot without this. >= 1
    int max_stalled_drives = 2;
    /// A drive also counts towards max_stalled_drives when the next scan's registered pose lies
    /// farther than this from the view it was sent to: it was stopped on the way (in the
    /// explore runs checked every such drive had collided; arrived ones ended within 0.5 m). <= 0
    /// disables this, m.
    double max_arrival_error_m = 1.0;
    /// When no view is reachable because the robot stands touching an obstacle, it backs up
    /// straight out (reverse), scans there and plans again (BackOff.hpp).
    BackOffConfig back_off;
    /// The rollout also keeps clear of every registered return in the robot's height band.
    ReturnObstacleConfig return_obstacles;
    /// Routes are cut after max_route_m (CutRoute), also a lone leg to a far view: the drive
    /// between two scans runs on odometry alone, and its error grows with the distance and the
    /// turns (0.2-0.8 m after the 6-12 m routes that ended in every remaining collision,
    /// docs/mission.md).
    RouteCutConfig route_cut;
    /// Legs the odometry drift alone blocks stop on the way to re-localise (ManeuverCheck).
    StopOverConfig stop_over;
    /// What the scans saw through is cut from the object regions (ObjectMap::CarveSeenFree).
    SeenFreeConfig seen_free;
};

/// Checks every part; one message per problem, naming the field.
std::vector<std::string> Validate(const MissionConfig& config);

/// Slice heights as a list "0.5,1.2" -> mapping slices (half thickness 0.05 m each), or an error.
struct SliceListParse {
    std::vector<mapping::SliceSpec> slices;
    std::string error;
};
SliceListParse ParseSliceList(const std::string& text);

}  // namespace ariadne::mission
