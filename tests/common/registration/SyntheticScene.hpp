#pragma once

#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/PointCloud.hpp"
#include "geometry/Scan3D.hpp"

/// Analytic indoor scenes and an exact ray caster for registration tests and benchmarks: a room
/// (the inside of a box: floor, ceiling, four walls) with solid boxes in it (pillars, furniture),
/// scanned along the rays of geometry::ScannerGeometry with Gaussian range noise.
/// Stand-in for the laser_sim worlds until that simulator is available.
namespace ariadne::test {

struct Scene {
    std::string name;
    geometry::OrientedBox room;                          ///< rays hit its inside
    std::vector<geometry::OrientedBox> solids;           ///< rays hit their outside
    std::vector<Eigen::Isometry3d> T_world_robot_poses;  ///< sensible scan poses inside
};

/// 10 x 7 x 3 m office: two pillars, a desk, a cabinet and two boxes at various yaws.
Scene OfficeScene();

/// 16 x 10 x 4 m hall: four pillars, shelves and crates.
Scene HallScene();

/// A 120 m x 2.4 m x 2.8 m corridor with smooth walls: from the middle, no end wall is within
/// the scanner's 32 m, so translation along x is unconstrained.
Scene CorridorScene();

/// Two 5 x 10 x 3 m rooms separated by a 0.4 m thick wall (x in [0, 0.4] m) with a 1.4 x 2.1 m
/// door at y in [-0.7, 0.7] m (castle_hall's library door): the near room is x < 0, the far room x
/// > 0.4; each has furniture. The two faces of the wall are 0.4 m apart and face opposite rooms.
/// Poses: three in the near room (turning from the door to the room), the last in the far room
/// facing the door.
Scene TwoRoomsScene();

/// The wall of TwoRoomsScene: its near face (facing the near room) at x = 0, its far face at
/// x = kTwoRoomsWallThickness_m.
inline constexpr double kTwoRoomsWallThickness_m = 0.4;

/// Distance along the unit ray (origin, direction) to the first surface, or +inf.
double CastRay(const Scene& scene, const Eigen::Vector3d& origin_world,
               const Eigen::Vector3d& direction_world);

/// A full organised scan from T_world_robot, ranges with N(0, sigma) noise, invalid beyond
/// the geometry's range limits.
geometry::Scan3D SimulateScan(const Scene& scene, const geometry::ScannerGeometry& geometry,
                              const Eigen::Isometry3d& T_world_robot, double range_sigma_m,
                              std::mt19937& rng);

/// SimulateScan + ToRobotCloud: the valid points in the robot frame.
geometry::PointCloud SimulateCloud(const Scene& scene, const geometry::ScannerGeometry& geometry,
                                   const Eigen::Isometry3d& T_world_robot, double range_sigma_m,
                                   std::mt19937& rng);

/// True when a robot at (x, y) stays `margin_m` inside the room and away from every solid.
bool IsFree(const Scene& scene, double x_m, double y_m, double margin_m);

/// A pair of overlapping scan poses (T_world_robot) as a robot takes them between stops:
/// the second 0.5-1.5 m from the first, within +-40 degrees of its heading, its yaw changed by
/// at most +-30 degrees, both in free space.
struct ScanPair {
    Eigen::Isometry3d T_world_target = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d T_world_source = Eigen::Isometry3d::Identity();
};
std::vector<ScanPair> RandomScanPairs(const Scene& scene, int count, std::mt19937& rng);

/// The scanner's optical centre in the robot frame at zero pitch, m (the viewpoint of its clouds).
Eigen::Vector3d SensorInRobot(const geometry::ScannerGeometry& geometry);

/// A planar robot pose (x, y, yaw) as an isometry.
Eigen::Isometry3d PlanarPose(double x_m, double y_m, double yaw_rad);

/// A random rigid perturbation: translation uniform in direction with norm uniform in
/// [0, max_translation_m], rotation about a uniform random axis by an angle uniform in
/// [0, max_rotation_rad].
Eigen::Isometry3d RandomPerturbation(double max_translation_m, double max_rotation_rad,
                                     std::mt19937& rng);

/// Percentile (0..100) of values by linear interpolation between order statistics.
double Percentile(std::vector<double> values, double percent);

}  // namespace ariadne::test
