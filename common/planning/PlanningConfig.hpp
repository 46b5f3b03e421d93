#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ariadne::planning {

/// The simulated laser that rates a candidate (paper, section 3): a 180 deg fan, cast over a
/// full turn so that the best half turn can be chosen.
struct LaserConfig {
    double angular_step_deg = 1.0;  ///< angle between neighbouring rays, deg; must divide 180
    double min_range_m = 0.5;       ///< hits nearer than this are not measured, m
    double max_range_m = 15.0;      ///< hits farther than this are not measured, m
    /// Seen edges up to this range count as overlap for registration (not as gain): the real
    /// scanner measures to 32 m and the registration uses the map to 30 m, so in a large hall
    /// the walls 15-30 m away are what registers the next scan. m
    double overlap_max_range_m = 30.0;
};

/// Range limits for the slice cut at one height; overrides LaserConfig's limits there.
struct SliceRangeConfig {
    double height_m = 0.5;      ///< the slice's height above the floor, m (matched to 1 cm)
    double min_range_m = 0.5;   ///< m
    double max_range_m = 15.0;  ///< m
};

/// The robot's body as the planner sees it. The footprint is a rectangle in the robot frame
/// (x forward, y left, origin at the axle midpoint).
struct RobotShapeConfig {
    double length_m = 0.8;             ///< footprint along x, m
    double width_m = 0.6;              ///< footprint along y, m
    double center_offset_x_m = 0.0;    ///< footprint centre ahead of the axle midpoint, m
    double height_m = 0.9;             ///< object boxes overlapping [0, height] are obstacles, m
    double clearance_margin_m = 0.05;  ///< added on every side of the footprint, m
};

/// Weights of the score V * exp(-c1 * d) * exp(-c2 * rotation) (paper, section 3).
/// Defaults come from the exploration ablation in docs/algorithms.md.
struct ScoreConfig {
    double c1_per_m = 0.2;    ///< c1, per metre of driven path (the paper prints 0.05 "cm^-1")
    double c2_per_rad = 0.2;  ///< c2, per radian of total rotation (the paper prints 0.01)
};

/// The waypoint router used when a candidate cannot be reached directly.
struct RouterConfig {
    bool enabled = true;                ///< route through waypoints when the direct path fails
    double resolution_m = 0.1;          ///< raster cell size, m (coarsened to respect max_cells)
    std::size_t max_cells = 4'000'000;  ///< upper bound on raster cells
    double window_margin_m = 10.0;      ///< first raster: robot and goal plus this margin, m
    double max_route_radius_m = 60.0;   ///< at most the map this far around the robot, m
    double clearance_weight = 2.0;      ///< extra cost for passing closer than the turning radius
    /// A narrow passage on the route (a door: no room to turn on the spot) is driven straight
    /// along its centre line, entered and left at points on that line with room to turn, so
    /// that the drive meets the door square and centred (RouteField, "Passes").
    bool door_passes = true;
    /// Room beyond the turning radius at a pass's entry and exit points, for the odometry's
    /// drift on the way there, m.
    double pass_turn_room_m = 0.10;
    double max_pass_approach_m = 1.5;  ///< entry and exit at most this far from the narrowest point, m
};

/// Approach views (beyond the paper): when no reachable view within max_view_step_m of the
/// scans sees unseen edges, but views beyond that limit do, the robot is sent part of the way
/// along the route to one of them, to the farthest position still within the step limit, so
/// that each scan keeps its overlap for registration and the next one can go farther.
struct ApproachConfig {
    bool enabled = true;                   ///< false: the planner gives up as in the paper
    std::size_t max_targets = 5;           ///< gaining views beyond the limit tried, best first
    std::size_t max_views_per_target = 4;  ///< positions on one route tried, farthest first
    double sample_step_m = 0.25;           ///< spacing of the positions tried along a route, m
    /// An approach view lies at least this far along the route from the robot: nearer ones
    /// would not bring the next scan's step limit closer to the target. m
    double min_progress_m = 1.0;
    std::size_t max_checks = 60;  ///< calls of the reachability check for approach views
    /// Targets beyond the step limit compete with the reachable views by score: a target whose
    /// V exp(-c1 d) exp(-c2 rotation) along its route beats the chosen view's score is
    /// approached instead (the paper's choice, which has no step limit); false: approach
    /// views only when no reachable view sees unseen edges. Off: on office_floor's 40 seeds it
    /// did not help (94.5 -> 94.3 % mean, the lowest run 78.1 -> 70.7 %; docs/mission.md).
    bool compete_with_views = false;
};

/// Unseen edges that views failed to resolve (beyond the paper; UnresolvedTargets): a point
/// of an unseen edge that max_unresolved_views views aimed at left unseen stops attracting
/// views, so that exploration ends instead of returning to what no view can resolve (corners
/// under a desk, the shadow behind a cabinet).
struct ExhaustionConfig {
    /// Views aimed at a point before it is given up; 0: never. 3: with the stray-return rule
    /// of the map, 5 seeds x 4 worlds collided 6 times with 3 and 10 times with 0, and
    /// small_room ended in 10 scans on average instead of 33 (docs/mission.md).
    int max_unresolved_views = 3;
    /// A target point still lies this close to an unseen edge after the scan: unresolved. m
    double match_radius_m = 0.15;
    /// Rays hitting an unseen edge this close to a given-up point give no gain; also the
    /// distance within which targets of different views count as the same point. m
    double exhausted_radius_m = 0.3;
    /// The scan only counts when it was taken this close to the planned view (the drive got
    /// there). m
    double reached_tolerance_m = 0.5;
};

/// Everything the next-best-view planner needs besides its input.
struct PlanningConfig {
    std::size_t num_candidates = 200;  ///< nc, positions drawn per slice
    /// Seed of the candidate draw: equal seeds give equal plans. Give every planning step its
    /// own (e.g. DeriveSeed(seed, step)) so an unchanged part of the map gets new candidates.
    std::uint64_t seed = 1;
    LaserConfig laser;                           ///< default laser model
    std::vector<SliceRangeConfig> slice_ranges;  ///< per-height range overrides (may be empty)
    RobotShapeConfig robot;
    ScoreConfig score;
    RouterConfig router;
    double min_gain_deg = 3.0;  ///< a view must see unseen edges over at least this fan angle, deg
    /// Share of the fan's rays that must hit seen edges, so the scan can be registered.
    double min_overlap_fraction = 0.2;
    /// A view must lie within this distance of an earlier scan position (PlanningInput::
    /// scan_positions_m), so that the scan-to-map registration finds its surroundings densely
    /// sampled and its odometry guess close: a 181 x 256 scan from 0.85 m samples the floor
    /// at <= 0.3 m (the registration's source voxel) only out to about 5.6 m, and the odometry
    /// drifts about 2 % of the distance driven. Without it the first castle_hall step went
    /// 18 m and failed to register (docs/mission.md). m
    double max_view_step_m = 6.0;
    /// Holes of the free space up to this area count as objects: all their edges are taken as
    /// seen. Such a hole is what the scans around a thin or small object left (a cluster's
    /// shadows intersect there); its unseen edges can never turn seen, and without this the
    /// robot kept circling a 0.2 m^2 one in small_room for 56 scans at 95.8 %. m^2
    double object_hole_max_area_m2 = 0.5;
    /// A view must leave the robot room to turn on the spot (the disc swept by the inflated
    /// footprint free), so that it can take the scan's heading and leave again; false: the
    /// footprint at the view's heading only has to fit.
    bool view_needs_turning_room = true;
    ApproachConfig approach;  ///< views towards unseen edges beyond the step limit
    ExhaustionConfig exhaustion;  ///< giving up unseen edges that views failed to resolve
    std::size_t max_reachability_checks = 200;  ///< calls of the reachability check per slice
    std::size_t max_slices = 5;                 ///< upper bound on the number of slices accepted
};

/// Every problem with the configuration, one message per field; empty when it is usable.
std::vector<std::string> Validate(const PlanningConfig& config);

/// The laser's range limits for a slice at height_m: the matching override or the defaults.
struct RangeLimits {
    double min_m = 0.5;          ///< m
    double max_m = 15.0;         ///< gain (unseen edges) up to here, m
    double overlap_max_m = 0.0;  ///< overlap (seen edges) up to here; below max_m: max_m, m
};
RangeLimits RangeForHeight(const PlanningConfig& config, double height_m);

/// Number of rays over a full turn (360 / angular_step_deg) and in one half-turn window
/// (180 / angular_step_deg + 1, both ends included, as the real 181-point fan).
int RaysPerTurn(const LaserConfig& laser);
int RaysPerWindow(const LaserConfig& laser);

/// The gain threshold in rays: ceil(min_gain_deg / angular_step_deg), at least 1.
int MinGainRays(const PlanningConfig& config);

}  // namespace ariadne::planning
