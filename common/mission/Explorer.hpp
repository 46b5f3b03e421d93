#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/CollisionScene.hpp"
#include "control/Maneuver.hpp"
#include "control/VelocityCommand.hpp"
#include "geometry/PointCloud.hpp"
#include "geometry/Pose2.hpp"
#include "geometry/Scan3D.hpp"
#include "mapping/MultiSliceMap.hpp"
#include "mission/ManeuverCheck.hpp"
#include "mission/MissionConfig.hpp"
#include "mission/ObjectMap.hpp"
#include "mission/SeenFreeSpace.hpp"
#include "mission/ReturnObstacles.hpp"
#include "planning/PlanResult.hpp"
#include "planning/Reachability.hpp"
#include "planning/UnresolvedTargets.hpp"
#include "registration/ScanRegistrar.hpp"

namespace ariadne::mission {

/// Wall-clock time of each step of one cycle, ms.
struct CycleTimes {
    double processing_ms = 0.0;
    double registration_ms = 0.0;
    double mapping_ms = 0.0;
    double planning_ms = 0.0;
};

/// Where to go next: the poses to drive through in order (map frame), the last one the view.
struct ViewChoice {
    bool has_view = false;
    geometry::Pose2 T_map_view;
    std::vector<geometry::Pose2> goals;  ///< waypoints with headings along the route, then the view
    /// kReverse: every goal is backed up to (a back-off out of a trap, BackOff.hpp).
    control::DriveDirection direction = control::DriveDirection::kForward;
    double path_length_m = 0.0;          ///< predicted, m
    double rotation_rad = 0.0;           ///< predicted, rad
    std::string how;                     ///< which planner chose it and how
};

/// What one scan did to the mission.
struct ScanCycleResult {
    bool ok = false;             ///< false: the scan could not be processed (error says why)
    std::string error;
    std::size_t scan_index = 0;  ///< 0 for the first scan of the mission
    geometry::Pose2 T_odom_robot;   ///< odometry at the scan
    geometry::Pose2 T_map_robot;    ///< registered pose
    geometry::Pose2 T_map_odom;     ///< correction after this scan: T_map_robot * T_odom_robot^-1
    registration::ScanRegistration registration;
    std::size_t objects_in_scan = 0;   ///< the scan's objects that entered the object map
    std::size_t objects_on_walls = 0;  ///< the scan's objects on the map's seen edges (left out)
    std::size_t objects_merged = 0;
    std::size_t objects_cut_free = 0;  ///< kept objects whose region the scans' free space cut
    std::size_t objects_total = 0;
    std::vector<mapping::MergeStats> merges;  ///< one per map slice
    double free_area_m2 = 0.0;                ///< free area of the first slice after the merge
    double unseen_length_m = 0.0;             ///< unseen edge length of the first slice
    bool planned = false;                     ///< the planner ran (MissionConfig::plan_views)
    planning::NextBestViewPlan plan;          ///< the next-best-view planner's full answer
    ViewChoice choice;                        ///< what the configured planner chose
    bool finished = false;                    ///< nothing reachable left unseen, or scan limit
    std::string termination;                  ///< why finished ("no_unseen_edges", "max_scans",
                                              ///< "stuck")
    geometry::PointCloud cloud_map;           ///< the scan's valid returns, map frame
    CycleTimes times;
};

/// The mapper's per-scan pipeline (the paper's cycle without the robot): process the scan
/// (objects), register it into the map frame (correcting the odometry), merge its slice polygons
/// into the map, plan the next view with the reachability check (the rollout of the motor's
/// controller over the object boxes and the map polygon). Owns all its state; not thread-safe.
class Explorer {
  public:
    /// Precondition: Validate(config) is empty.
    explicit Explorer(const MissionConfig& config);
    ~Explorer();
    Explorer(const Explorer&) = delete;
    Explorer& operator=(const Explorer&) = delete;

    /// One cycle for a complete scan taken at scan.T_odom_robot.
    ScanCycleResult OnScan(const geometry::Scan3D& scan);

    /// The map's current correction T_map_odom (identity before the first scan).
    const geometry::Pose2& T_map_odom() const { return T_map_odom_; }
    const mapping::MultiSliceMap& map() const { return map_; }
    const ObjectMap& objects() const { return objects_; }
    std::size_t scans() const { return scans_; }
    const MissionConfig& config() const { return config_; }

    /// The reachability check on the current map and objects (rollout over a collision scene).
    planning::ReachabilityCheck MakeCheck(const geometry::Pose2& T_map_robot) const;

  private:
    void Plan(ScanCycleResult& result);
    /// `scene`: the plan's collision scene at the robot (Scene).
    void BackOffIfTrapped(const control::CollisionScene& scene, ScanCycleResult& result);
    std::vector<geometry::OrientedBox> ObstacleBoxes() const;
    /// The collision scene at T_map_robot: boxes, the slice polygon holding the robot, returns.
    std::shared_ptr<const control::CollisionScene> Scene(const geometry::Pose2& T_map_robot) const;
    void TrackUnresolved(const ScanCycleResult& result);
    /// Cuts the route driven since the last scan off the objects (driven_path_free_radius_m),
    /// when the robot arrived at its end.
    void FreeDrivenPath(const geometry::Pose2& T_map_robot);
    /// The scan processing config for a scan taken at about T_map_robot: with the ceiling of the
    /// nearest earlier scan that found one assumed (ceiling_from_earlier_scans).
    scan_processing::ScanProcessingConfig ProcessingConfigAt(const geometry::Pose2& T_map_robot) const;

    MissionConfig config_;
    registration::ScanRegistrar registrar_;
    mapping::MultiSliceMap map_;
    ObjectMap objects_;
    ReturnObstacles returns_;
    SeenFreeSpace seen_free_;
    geometry::Pose2 T_map_odom_;
    std::size_t scans_ = 0;
    std::optional<geometry::Pose2> last_drive_from_;  // odometry where the last drive started
    std::optional<geometry::Pose2> last_view_;        // the view the last drive was sent to
    int stalled_drives_ = 0;  // drives in a row that did not move or did not arrive
    int back_offs_in_a_row_ = 0;  // back-offs since the last view was chosen
    std::vector<Eigen::Vector2d> last_route_m_;  // from the last scan through its goals, map
    planning::UnresolvedTargets unresolved_;          // unseen points views failed to resolve
    std::optional<geometry::Pose2> aimed_view_;       // the last nbv view with its targets
    std::vector<Eigen::Vector2d> aimed_targets_m_;
    std::vector<Eigen::Vector3d> ceilings_m_;  // (x, y) of each scan that found a ceiling, its z
};

/// The mission's collision scene at T_map_robot: `boxes` inside the polygon of `first_slice`
/// that holds the robot (no slice or no such polygon: nothing constrains containment). Map frame.
std::shared_ptr<const control::CollisionScene> MakeCollisionScene(
    const mapping::SliceMap* first_slice, std::vector<geometry::OrientedBox> boxes,
    const geometry::Pose2& T_map_robot, const control::SceneConfig& scene,
    std::vector<geometry::LabeledSegment> extra_edges = {});

/// The mission's reachability check from T_map_robot: the motor's controller rolled out
/// (control::Rollout) over `boxes` inside the polygon of `first_slice` that holds the robot
/// (no slice or no such polygon: nothing constrains containment). Map frame. The check owns
/// copies of what it needs.
planning::ReachabilityCheck MakeRolloutCheck(const mapping::SliceMap* first_slice,
                                             std::vector<geometry::OrientedBox> boxes,
                                             const geometry::Pose2& T_map_robot,
                                             const control::RolloutConfig& rollout,
                                             const control::SceneConfig& scene,
                                             std::vector<geometry::LabeledSegment> extra_edges = {},
                                             const control::ManeuverConfig& maneuver = {});

/// The mission's reachability check on a built scene: a forward maneuver (control::PlanManeuver:
/// the controller's drive, with turns on the spot where that alone touches something).
planning::ReachabilityCheck RolloutCheckOn(std::shared_ptr<const control::CollisionScene> scene,
                                           const control::RolloutConfig& rollout,
                                           const control::ManeuverConfig& maneuver = {});

/// The chosen forward goals with the turns on the spot the check found them to need: each leg
/// (from the robot, then from the previous goal) becomes the goals of its maneuver on the
/// check's scene, the same computation as the planner's check, so the robot drives what was
/// checked. A leg that is not free that way (not checked like this by its planner) is kept. A
/// leg that stops on the way (Maneuver::stop_over) ends the goals there.
void AddTurnsOnTheSpot(const ManeuverCheck& check, const geometry::Pose2& T_map_robot,
                       ViewChoice* choice);

/// The polygon of the map slice that contains p (map frame), if any.
const geometry::LabeledPolygon* PolygonAt(const mapping::SliceMap& map, const Eigen::Vector2d& p);

/// Turns a route (points, the last one the view's position) into poses: each waypoint heads to
/// the next one, the last takes the view's heading.
std::vector<geometry::Pose2> RouteToGoals(const std::vector<Eigen::Vector2d>& waypoints_m,
                                          const geometry::Pose2& T_map_view);

}  // namespace ariadne::mission
