#include "mission/Explorer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "control/CollisionScene.hpp"
#include "control/Maneuver.hpp"
#include "control/Rollout.hpp"
#include "geometry/Angles.hpp"
#include "geometry/ConvexHull.hpp"
#include "mapping/LabeledUnion.hpp"
#include "mapping/ScanMapping.hpp"
#include "mission/Baselines.hpp"
#include "mission/BoxGeometry.hpp"
#include "mission/ConvexRegion.hpp"
#include "mission/ManeuverCheck.hpp"
#include "mission/MappedStructure.hpp"
#include "mission/RouteCut.hpp"
#include "mission/StandingRegion.hpp"
#include "planning/CandidateSampler.hpp"
#include "planning/NextBestView.hpp"
#include "planning/PlanningInput.hpp"
#include "scan_processing/ScanProcessor.hpp"

namespace ariadne::mission {

namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Scan processing's boxes are in the level frame; T_map_level = T_map_robot * T_level_robot^-1.
/// A box of the level frame in the map frame.
geometry::OrientedBox LevelToMap(geometry::OrientedBox b, const Eigen::Isometry3d& T_map_level) {
    const double yaw = std::atan2(T_map_level.linear()(1, 0), T_map_level.linear()(0, 0));
    const double dz = T_map_level.translation().z();
    const Eigen::Vector3d c =
        T_map_level * Eigen::Vector3d(b.center_xy.x(), b.center_xy.y(), 0.0);
    b.center_xy = c.head<2>();
    b.yaw_rad = geometry::WrapToPi(b.yaw_rad + yaw);
    b.z_min_m = std::max(0.0, b.z_min_m + dz);
    b.z_max_m += dz;
    return b;
}

/// The footprint of an object's returns in the map frame.
std::vector<Eigen::Vector2d> ReturnsInMap(const geometry::Scan3D& scan,
                                          const scan_processing::SegmentedObject& o,
                                          const Eigen::Isometry3d& T_map_robot) {
    const auto per_slice = static_cast<std::uint32_t>(scan.geometry.points_per_slice);
    std::vector<Eigen::Vector2d> points;
    points.reserve(o.cells.size());
    for (const std::uint32_t cell : o.cells) {
        const Eigen::Vector3d p = T_map_robot * geometry::CellPointInRobot(
                                                     scan, static_cast<int>(cell / per_slice),
                                                     static_cast<int>(cell % per_slice));
        points.push_back(p.head<2>());
    }
    return points;
}

/// The scan's objects as views in the map frame, with the hull of their returns grown by
/// margin_m; objects whose returns lie on the map's seen edges (`walls`, MappedStructure) are
/// left out and counted in `on_walls`.
std::vector<ObjectView> ViewsInMap(const geometry::Scan3D& scan,
                                   const scan_processing::ScanProcessingResult& r,
                                   const Eigen::Isometry3d& T_map_robot, double margin_m,
                                   const SeenEdges* walls, double min_share,
                                   std::size_t& on_walls) {
    const Eigen::Isometry3d T_map_level = T_map_robot * r.floor.T_level_robot.inverse();
    std::vector<ObjectView> out;
    const auto add = [&](const scan_processing::SegmentedObject& o, bool refine_only) {
        std::vector<Eigen::Vector2d> returns = ReturnsInMap(scan, o, T_map_robot);
        if (walls && walls->ShareOn(returns) >= min_share) {
            ++on_walls;
            return;
        }
        out.push_back({LevelToMap(o.box, T_map_level), LevelToMap(o.observed_box, T_map_level),
                       GrownHull(geometry::ConvexHull(std::move(returns)), margin_m),
                       refine_only});
    };
    for (const scan_processing::SegmentedObject& o : r.objects) add(o, false);
    for (const scan_processing::SegmentedObject& o : r.far_objects) add(o, true);
    return out;
}

// The seen free space's floor is the scan processing's.
SeenFreeConfig SeenFreeOnTheFloorOf(const MissionConfig& config) {
    SeenFreeConfig out = config.seen_free;
    out.floor_band_m = config.scan_processing.segmentation.floor_band_m;
    return out;
}

}  // namespace

const geometry::LabeledPolygon* PolygonAt(const mapping::SliceMap& map, const Eigen::Vector2d& p) {
    for (const geometry::LabeledPolygon& polygon : map.polygons) {
        if (geometry::PointInPolygon(polygon, p)) return &polygon;
    }
    return nullptr;
}

std::vector<geometry::Pose2> RouteToGoals(const std::vector<Eigen::Vector2d>& waypoints_m,
                                          const geometry::Pose2& T_map_view) {
    std::vector<geometry::Pose2> goals;
    for (std::size_t i = 0; i + 1 < waypoints_m.size(); ++i) {
        const Eigen::Vector2d d = waypoints_m[i + 1] - waypoints_m[i];
        goals.push_back({waypoints_m[i].x(), waypoints_m[i].y(), std::atan2(d.y(), d.x())});
    }
    goals.push_back(T_map_view);
    return goals;
}

Explorer::Explorer(const MissionConfig& config)
    : config_(config), registrar_(config.registration), map_(config.mapping),
      objects_(config.objects), returns_(config.return_obstacles),
      seen_free_(SeenFreeOnTheFloorOf(config)), unresolved_(config.planning.exhaustion) {}

Explorer::~Explorer() = default;

std::vector<geometry::OrientedBox> Explorer::ObstacleBoxes() const {
    return config_.objects_as_obstacles ? objects_.Boxes() : std::vector<geometry::OrientedBox>{};
}

std::shared_ptr<const control::CollisionScene> Explorer::Scene(
    const geometry::Pose2& T_map_robot) const {
    const mapping::SliceMap* first = map_.slices().empty() ? nullptr : &map_.slices().front().data();
    // Objects enter as their footprint polygons (ObjectMap::Footprints), tighter than their
    // boxes; the rollout's sweep cannot pass into a polygon without touching an edge.
    std::vector<geometry::LabeledSegment> edges = returns_.Segments();
    if (config_.objects_as_obstacles) {
        for (const ConvexRegion& region : objects_.Footprints(config_.scene.robot_height_m)) {
            for (std::size_t i = 0; i < region.size(); ++i) {
                edges.push_back({region[i], region[(i + 1) % region.size()],
                                 geometry::EdgeLabel::kSeen});
            }
        }
    }
    return MakeCollisionScene(first, {}, T_map_robot, config_.scene, std::move(edges));
}

planning::ReachabilityCheck Explorer::MakeCheck(const geometry::Pose2& T_map_robot) const {
    return RolloutCheckOn(Scene(T_map_robot), config_.rollout, config_.maneuver);
}

std::shared_ptr<const control::CollisionScene> MakeCollisionScene(
    const mapping::SliceMap* first_slice, std::vector<geometry::OrientedBox> boxes,
    const geometry::Pose2& T_map_robot, const control::SceneConfig& scene_config,
    std::vector<geometry::LabeledSegment> extra_edges) {
    std::optional<geometry::LabeledPolygon> free_space;
    if (first_slice != nullptr) {
        if (const auto* p = PolygonAt(*first_slice, T_map_robot.Translation())) free_space = *p;
    }
    return std::make_shared<const control::CollisionScene>(
        std::move(boxes), std::move(free_space), std::move(extra_edges), scene_config);
}

planning::ReachabilityCheck MakeRolloutCheck(const mapping::SliceMap* first_slice,
                                             std::vector<geometry::OrientedBox> boxes,
                                             const geometry::Pose2& T_map_robot,
                                             const control::RolloutConfig& rollout,
                                             const control::SceneConfig& scene_config,
                                             std::vector<geometry::LabeledSegment> extra_edges,
                                             const control::ManeuverConfig& maneuver) {
    return RolloutCheckOn(MakeCollisionScene(first_slice, std::move(boxes), T_map_robot,
                                             scene_config, std::move(extra_edges)),
                          rollout, maneuver);
}

planning::ReachabilityCheck RolloutCheckOn(std::shared_ptr<const control::CollisionScene> scene,
                                           const control::RolloutConfig& rollout,
                                           const control::ManeuverConfig& maneuver) {
    return ManeuverCheck(std::move(scene), rollout, maneuver).AsReachability();
}

void AddTurnsOnTheSpot(const ManeuverCheck& check, const geometry::Pose2& T_map_robot,
                       ViewChoice* choice) {
    if (choice->direction == control::DriveDirection::kReverse) return;
    std::vector<geometry::Pose2> goals;
    geometry::Pose2 from = T_map_robot;
    for (const geometry::Pose2& to : choice->goals) {
        const control::Maneuver m = check.Plan(from, to);
        if (m.collision_free) {
            goals.insert(goals.end(), m.goals.begin(), m.goals.end());
            if (m.stop_over) {  // the next scan is taken there; the next plan goes on
                choice->how += "; " + m.reason;
                break;
            }
        } else {
            goals.push_back(to);  // not checked this way by the planner (e.g. a baseline): as is
        }
        from = to;
    }
    choice->goals = std::move(goals);
}

scan_processing::ScanProcessingConfig Explorer::ProcessingConfigAt(
    const geometry::Pose2& T_map_robot) const {
    scan_processing::ScanProcessingConfig config = config_.scan_processing;
    if (!config_.ceiling_from_earlier_scans || ceilings_m_.empty()) return config;
    const Eigen::Vector2d xy = T_map_robot.Translation();
    const auto nearest = std::min_element(
        ceilings_m_.begin(), ceilings_m_.end(), [&](const auto& a, const auto& b) {
            return (a.template head<2>() - xy).squaredNorm() <
                   (b.template head<2>() - xy).squaredNorm();
        });
    config.classification.assumed_ceiling_z_m = nearest->z();
    return config;
}

ScanCycleResult Explorer::OnScan(const geometry::Scan3D& scan) {
    ScanCycleResult result;
    result.scan_index = scans_;
    result.T_odom_robot = scan.T_odom_robot;
    auto t0 = Clock::now();
    const scan_processing::ScanProcessingResult processed = scan_processing::ProcessScan(
        scan, ProcessingConfigAt(geometry::Compose(T_map_odom_, scan.T_odom_robot)));
    result.times.processing_ms = MsSince(t0);
    if (!processed.ok) {
        result.error = "scan processing: " + (processed.errors.empty() ? std::string("failed")
                                                                        : processed.errors.front());
        return result;
    }
    // Registration: the odometry guess, corrected by the last correction (eq. of 3DTK's metascan).
    t0 = Clock::now();
    const geometry::PointCloud cloud_robot = geometry::ToRobotCloud(scan);
    const geometry::Pose2 guess = geometry::Compose(T_map_odom_, scan.T_odom_robot);
    result.registration = registrar_.AddScan(cloud_robot, geometry::ToIsometry3(guess));
    result.T_map_robot = geometry::FromIsometry3(result.registration.T_map_robot);
    if (result.registration.registered) {
        T_map_odom_ =
            geometry::Compose(result.T_map_robot, geometry::Inverse(scan.T_odom_robot));
    }
    result.T_map_odom = T_map_odom_;
    result.times.registration_ms = MsSince(t0);
    const auto& found = processed.classification;
    if (found.ceiling_found && !found.ceiling_assumed) {
        const Eigen::Vector2d xy = result.T_map_robot.Translation();
        ceilings_m_.emplace_back(xy.x(), xy.y(), found.ceiling_z_m);
    }

    // Mapping: slices of the registered cloud, merged polygon by polygon; objects in the map.
    t0 = Clock::now();
    result.cloud_map = geometry::TransformCloud(result.registration.T_map_robot, cloud_robot);
    mapping::ScanMapResult slices = mapping::ProcessScan(
        result.cloud_map, mapping::MakeViewpoint(result.registration.T_map_robot, scan.geometry),
        config_.mapping);
    const bool mapped = result.registration.registered || config_.map_unregistered_scans;
    if (!mapped) {
        for (mapping::SliceScanResult& slice : slices.slices) slice.polygon.valid = false;
    }
    if (config_.standing_footprint_margin_m >= 0.0) {
        const auto& f = config_.rollout.footprint;
        const double margin = config_.standing_footprint_margin_m;
        const double nearest =
            config_.standing_disc_clear_of_returns
                ? NearestInBand(result.cloud_map, result.T_map_robot.Translation(),
                                config_.scan_processing.segmentation.floor_band_m,
                                config_.scene.robot_height_m)
                : std::numeric_limits<double>::infinity();
        const std::vector<geometry::LabeledPolygon> standing =
            config_.standing_turning_disc
                ? StandingRegion(f, result.T_map_robot, margin, nearest)
                : std::vector{StandingFootprint(f, result.T_map_robot, margin)};
        for (const geometry::LabeledPolygon& region : standing)
            AddStandingFootprint(slices, region, config_.mapping.merge);
    }
    result.merges = map_.MergeScan(slices);
    if (mapped) returns_.AddScan(result.cloud_map, result.T_map_robot.Translation());
    if (config_.standing_turning_disc && config_.standing_footprint_margin_m >= 0.0) {
        objects_.AddFreeDisc(result.T_map_robot.Translation(),
                             TurningRadius(config_.rollout.footprint,
                                           config_.standing_footprint_margin_m));
    }
    FreeDrivenPath(result.T_map_robot);
    std::optional<SeenEdges> walls;
    if (config_.mapped_structure.tolerance_m >= 0.0 && !map_.slices().empty())
        walls.emplace(map_.slices().front().data(), config_.mapped_structure.tolerance_m);
    const std::vector<ObjectView> views =
        mapped ? ViewsInMap(scan, processed, result.registration.T_map_robot,
                            config_.scan_processing.segmentation.box_margin_m,
                            walls ? &*walls : nullptr, config_.mapped_structure.min_share,
                            result.objects_on_walls)
               : std::vector<ObjectView>{};
    result.objects_in_scan = views.size();
    result.objects_merged = objects_.AddScanObjects(views);
    if (config_.seen_free.enabled && mapped) {
        seen_free_.AddScan(scan, result.registration.T_map_robot);
        result.objects_cut_free = objects_.CarveSeenFree(
            seen_free_, config_.seen_free.cell_m,
            config_.scan_processing.segmentation.floor_band_m, config_.scene.robot_height_m);
        result.return_cells_seen_through = returns_.CountSeenThrough(seen_free_);
    }
    result.objects_total = objects_.objects().size();
    if (!map_.slices().empty()) {
        result.free_area_m2 = map_.slices().front().area_m2();
        result.unseen_length_m = map_.slices().front().unseen_length_m();
    }
    result.times.mapping_ms = MsSince(t0);
    ++scans_;

    // A drive that left the robot where it stood failed at its start (MissionConfig).
    if (last_drive_from_) {
        const geometry::Pose2 d = geometry::Compose(geometry::Inverse(*last_drive_from_),
                                                    scan.T_odom_robot);
        const bool moved = d.Translation().norm() >= 0.01 ||
                           std::abs(d.yaw_rad) >= geometry::DegToRad(0.5);
        // A drive that ended far from the view it was sent to was stopped on the way (a
        // collision where the map shows free space); replanning there tends to repeat it.
        const bool arrived =
            !last_view_ || config_.max_arrival_error_m <= 0.0 ||
            (last_view_->Translation() - result.T_map_robot.Translation()).norm() <=
                config_.max_arrival_error_m;
        stalled_drives_ = moved && arrived ? 0 : stalled_drives_ + 1;
    }
    if (config_.plan_views) {
        t0 = Clock::now();
        Plan(result);
        result.planned = true;
        result.times.planning_ms = MsSince(t0);
        if (!result.finished && stalled_drives_ >= config_.max_stalled_drives) {
            result.finished = true;
            result.termination = "stuck";
        }
    }
    if (!result.finished && static_cast<int>(scans_) >= config_.max_scans) {
        result.finished = true;
        result.termination = "max_scans";
    }
    last_drive_from_.reset();
    last_view_.reset();
    last_route_m_.clear();
    if (!result.finished && config_.plan_views) {
        last_drive_from_ = scan.T_odom_robot;
        last_view_ = result.choice.goals.empty() ? result.choice.T_map_view
                                                 : result.choice.goals.back();
        last_route_m_.push_back(result.T_map_robot.Translation());
        for (const geometry::Pose2& g : result.choice.goals) last_route_m_.push_back(g.Translation());
    }
    result.ok = true;
    return result;
}

void Explorer::FreeDrivenPath(const geometry::Pose2& T_map_robot) {
    constexpr double kArrivedM = 0.15, kStepM = 0.2;
    const double radius_m = config_.driven_path_free_radius_m;
    if (radius_m < 0.0 || last_route_m_.size() < 2 ||
        (last_route_m_.back() - T_map_robot.Translation()).norm() > kArrivedM) {
        return;
    }
    for (const Eigen::Vector2d& p : PointsAlong(last_route_m_, kStepM)) {
        objects_.AddFreeDisc(p, radius_m);
    }
}

// The scan just merged was taken at the last planned view (if the drive got there and the scan
// registered, so its polygon is where the view was): what that view was aimed at and is still
// unseen counts one unresolved view.
void Explorer::TrackUnresolved(const ScanCycleResult& result) {
    if (aimed_view_ && result.registration.registered && !map_.slices().empty() &&
        (aimed_view_->Translation() - result.T_map_robot.Translation()).norm() <=
            config_.planning.exhaustion.reached_tolerance_m) {
        unresolved_.AddOutcome(aimed_targets_m_, mapping::Edges(map_.slices().front().data()));
    }
    aimed_view_.reset();
    aimed_targets_m_.clear();
}

void Explorer::Plan(ScanCycleResult& result) {
    TrackUnresolved(result);
    planning::PlanningInput input;
    for (const mapping::LabeledMap& slice : map_.slices()) {
        input.slices.push_back({slice.spec().height_m, slice.polygons()});
    }
    input.boxes = ObstacleBoxes();
    if (config_.objects_as_obstacles && config_.router_object_outlines) {
        for (ConvexRegion& region : objects_.Footprints(config_.scene.robot_height_m)) {
            if (region.size() >= 3) input.obstacle_outlines.push_back(std::move(region));
        }
    }
    input.T_map_robot = result.T_map_robot;
    input.exhausted_unseen_m = unresolved_.Exhausted();
    for (const Eigen::Isometry3d& T : registrar_.Poses()) {
        input.scan_positions_m.push_back(T.translation().head<2>());
    }
    planning::PlanningConfig planning = config_.planning;
    planning.seed = planning::DeriveSeed(config_.seed, scans_);
    const auto scene = Scene(result.T_map_robot);
    const ManeuverCheck maneuvers(scene, config_.rollout, config_.maneuver, config_.stop_over);
    const planning::ReachabilityCheck check = maneuvers.AsReachability();
    result.plan = planning::PlanNextBestView(input, planning, check);
    switch (config_.planner) {
        case PlannerKind::kNextBestView:
            result.choice = ChooseNextBestView(result.plan);
            if (result.plan.has_view) {
                aimed_view_ = result.plan.T_map_view;
                aimed_targets_m_ = result.plan.target_points_m;
            }
            break;
        case PlannerKind::kRandom:
            result.choice = ChooseRandomView(result.plan, check, planning.seed);
            break;
        case PlannerKind::kFrontier:
            result.choice = ChooseFrontierView(result.plan, map_.slices().front().data(), check);
            break;
    }
    if (result.choice.has_view) {
        back_offs_in_a_row_ = 0;
        const LegCheck leg_check = [&](const geometry::Pose2& from, const geometry::Pose2& to) {
            return maneuvers.Plan(from, to).collision_free;
        };
        CutRoute(result.T_map_robot, config_.route_cut, leg_check, &result.choice);
        AddTurnsOnTheSpot(maneuvers, result.T_map_robot, &result.choice);
    } else if (result.plan.status == planning::PlanStatus::kNoReachableView) {
        BackOffIfTrapped(*scene, result);
    }
    if (!result.choice.has_view) {
        result.finished = true;
        result.termination = std::string(planning::ToString(result.plan.status));
    }
}

// No view is reachable: if that is because the robot stands touching something, back up out
// of it (reverse), scan there and plan again (BackOff.hpp).
void Explorer::BackOffIfTrapped(const control::CollisionScene& scene, ScanCycleResult& result) {
    // After a drive that did not arrive (a collision the map did not predict) the map and the
    // world disagree here: a back-up checked on that map may hit the same unmapped obstacle.
    if (back_offs_in_a_row_ >= config_.back_off.max_in_a_row || stalled_drives_ > 0) return;
    const BackOffPlan b = PlanBackOff(config_.back_off, config_.rollout, scene, result.T_map_robot);
    if (!b.T_map_goal) return;
    ++back_offs_in_a_row_;
    result.choice = ViewChoice{};
    result.choice.has_view = true;
    result.choice.T_map_view = *b.T_map_goal;
    result.choice.goals = {*b.T_map_goal};
    result.choice.direction = control::DriveDirection::kReverse;
    result.choice.path_length_m = b.distance_m;
    result.choice.how = "back-off: no view reachable from where the robot stands; " + b.reason;
}

}  // namespace ariadne::mission
