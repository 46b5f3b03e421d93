#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/OrientedBox.hpp"
#include "geometry/Pose2.hpp"
#include "geometry/Scan3D.hpp"

namespace ariadne::scan_processing::test {

/// Labels of what a ray hit: object ids are >= 0, structure is negative.
inline constexpr int kLabelFloor = -1;
inline constexpr int kLabelCeiling = -2;
inline constexpr int kLabelWall = -3;
inline constexpr int kLabelNothing = -4;

/// A world of analytic primitives (world frame, z up, floor z = 0, metres) and a ray caster
/// that scans it with the pitched scanner's rays: horizontal planes, boxes oriented in the floor
/// plane, vertical cylinders, tables (a top box on four leg cylinders). Ground truth for the
/// scan processing tests until laser_sim worlds are available.
class SyntheticScene {
  public:
    /// What a test knows about an object.
    struct Object {
        std::string name;
        geometry::OrientedBox
            footprint;       ///< true extent: for a table its top's footprint, from the floor
        bool table = false;  ///< a top on legs
    };

    /// Floor z = 0 and ceiling z = height (unbounded planes).
    void AddFloorAndCeiling(double height);
    /// Floor z = 0, ceiling z = height and four walls (boxes of `thickness` outside the bounds).
    void AddRoom(double x_min, double x_max, double y_min, double y_max, double height,
                 double thickness = 0.15);
    /// One wall piece (labelled wall): a box centred at center_xy, size length x thickness, yaw.
    void AddWall(const Eigen::Vector2d& center_xy, double length, double thickness, double yaw_rad,
                 double z_min, double z_max);
    /// A box object standing at z_min; returns its id.
    int AddBox(const std::string& name, const Eigen::Vector2d& center_xy,
               const Eigen::Vector2d& size_xy, double yaw_rad, double z_min, double z_max);
    /// A vertical cylinder object; returns its id.
    int AddCylinder(const std::string& name, const Eigen::Vector2d& center_xy, double radius,
                    double z_min, double z_max);
    /// A table: top of size_xy and `top_thickness` at `height`, legs of leg_radius inset from the
    /// top's edges by leg_inset (leg centres); returns its id.
    int AddTable(const std::string& name, const Eigen::Vector2d& center_xy,
                 const Eigen::Vector2d& size_xy, double yaw_rad, double height,
                 double top_thickness = 0.04, double leg_radius = 0.025, double leg_inset = 0.06);

    const std::vector<Object>& Objects() const { return objects_; }

    /// Nearest hit along a world-frame ray (unit dir): distance (infinity when nothing), label and
    /// the surface's unit normal there (optional).
    double Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, int* label,
                Eigen::Vector3d* normal = nullptr) const;

    /// Scans from the robot pose with Gaussian range noise (seeded). labels (optional) receive
    /// the label of every cell (kLabelNothing where invalid).
    geometry::Scan3D Scan(const geometry::ScannerGeometry& geometry,
                          const geometry::Pose2& T_world_robot, double noise_sigma_m,
                          std::uint32_t seed, std::vector<int>* labels = nullptr) const;

    /// A visible surface point and the angle between its surface and the ray that sees it.
    struct Sample {
        Eigen::Vector3d p_world = Eigen::Vector3d::Zero();
        double incidence_rad = 0.0;  ///< 90 deg: seen head-on, 0: grazing
    };

    /// Points of an object's surface the scanner could see from the pose (world frame): hits of
    /// a dense, jittered ray grid (step_deg, independent of the scan's rays) within the scanner's
    /// field of view and range, not occluded by anything else.
    std::vector<Sample> VisibleSamples(int object, const geometry::ScannerGeometry& geometry,
                                       const geometry::Pose2& T_world_robot, double step_deg,
                                       std::uint32_t seed) const;

  private:
    struct Primitive {
        enum class Shape { kPlane, kBox, kCylinder } shape = Shape::kPlane;
        int label = kLabelNothing;
        Eigen::Vector2d center = Eigen::Vector2d::Zero();
        Eigen::Vector2d half = Eigen::Vector2d::Zero();  // box half sizes; cylinder radius in x
        double yaw = 0.0;
        double z_min = 0.0, z_max = 0.0;  // plane: z_min is its height
    };

    static double Intersect(const Primitive& prim, const Eigen::Vector3d& o,
                            const Eigen::Vector3d& d, Eigen::Vector3d* normal);
    std::vector<Eigen::Vector3d> Corners(int object) const;

    std::vector<Primitive> primitives_;
    std::vector<Object> objects_;
};

/// An 8 x 6 x 2.7 m office: a door in the north wall onto a corridor, two tables, a box, a bin,
/// a stool, a 2 m cupboard and a sideboard near the walls.
SyntheticScene MakeOfficeScene();

/// A 16 x 2.4 x 2.6 m corridor with a crate, a bin, a desk and a cabinet along it.
SyntheticScene MakeCorridorScene();

}  // namespace ariadne::scan_processing::test
