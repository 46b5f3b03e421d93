#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/Scan3D.hpp"

namespace ariadne::scan_processing {

/// One valid return of a slice: its point in the robot frame, its range and its ray.
struct ProfilePoint {
    Eigen::Vector3d p_robot = Eigen::Vector3d::Zero();  ///< robot frame, m
    double range_m = 0.0;                               ///< distance from the slice's ray origin, m
    int ray = 0;                                        ///< index of the ray within the slice
};

/// The ordered 2D profile one slice of a pitched scanner measures: its valid, finite returns in
/// ray order (right to left). Owns its points.
struct SliceProfile {
    int slice = 0;  ///< index of the slice in the scan
    Eigen::Vector3d origin_robot =
        Eigen::Vector3d::Zero();       ///< ray origin of the slice, robot frame
    std::vector<ProfilePoint> points;  ///< valid finite returns, ray order
    int non_finite = 0;  ///< cells flagged valid whose range or point was not finite (dropped)
};

/// The ray geometry of one scan: ray origins per slice, nominal ray directions per cell and the
/// angular spacing of neighbouring rays. Copies what it needs; does not keep the scan.
class RayModel {
  public:
    /// Nominal slice pitches of a valid geometry (geometry::Validate is empty).
    explicit RayModel(const geometry::ScannerGeometry& geometry);
    /// Measured slice pitches of a scan whose grid agrees with its geometry.
    explicit RayModel(const geometry::Scan3D& scan);

    /// Ray origin of a slice, robot frame, m.
    const Eigen::Vector3d& Origin(int slice) const {
        return origins_[static_cast<std::size_t>(slice)];
    }
    /// Unit direction of the nominal ray of a cell, robot frame.
    Eigen::Vector3d Direction(int slice, int point) const;
    /// Angle between neighbouring rays of a slice, rad.
    double AzimuthStepRad() const { return azimuth_step_rad_; }
    /// Nominal angle between neighbouring slices, rad.
    double PitchStepRad() const { return pitch_step_rad_; }
    int Slices() const { return slices_; }
    int PointsPerSlice() const { return points_; }

    /// Takes the measured pitch of one slice (during acquisition it is known only then).
    void SetSlicePitch(int slice, double pitch_rad);

    /// The profile of one slice of `scan` (a scan of the geometry this model was made for).
    SliceProfile ExtractSlice(const geometry::Scan3D& scan, int slice) const;

  private:
    geometry::ScannerGeometry geometry_;
    int slices_ = 0;
    int points_ = 0;
    std::vector<Eigen::Vector3d> origins_;
    std::vector<double> cos_pitch_, sin_pitch_, cos_azimuth_, sin_azimuth_;
    double azimuth_step_rad_ = 0.0;
    double pitch_step_rad_ = 0.0;
};

}  // namespace ariadne::scan_processing
