#include "scan_processing/SliceProfile.hpp"

#include <cmath>

#include "geometry/Angles.hpp"

namespace ariadne::scan_processing {

RayModel::RayModel(const geometry::ScannerGeometry& geometry)
    : geometry_(geometry), slices_(geometry.slices), points_(geometry.points_per_slice) {
    const auto n_slices = static_cast<std::size_t>(slices_);
    origins_.resize(n_slices);
    cos_pitch_.resize(n_slices);
    sin_pitch_.resize(n_slices);
    for (int s = 0; s < slices_; ++s) SetSlicePitch(s, geometry::NominalSlicePitchRad(geometry, s));
    pitch_step_rad_ = geometry::DegToRad(geometry.pitch_max_deg - geometry.pitch_min_deg) /
                      static_cast<double>(slices_ - 1);
    cos_azimuth_.resize(static_cast<std::size_t>(points_));
    sin_azimuth_.resize(static_cast<std::size_t>(points_));
    for (int p = 0; p < points_; ++p) {
        const double azimuth = geometry::RayAzimuthRad(geometry, p);
        cos_azimuth_[static_cast<std::size_t>(p)] = std::cos(azimuth);
        sin_azimuth_[static_cast<std::size_t>(p)] = std::sin(azimuth);
    }
    azimuth_step_rad_ = geometry::DegToRad(geometry.fan_deg) / static_cast<double>(points_ - 1);
}

RayModel::RayModel(const geometry::Scan3D& scan) : RayModel(scan.geometry) {
    for (int s = 0; s < slices_; ++s)
        SetSlicePitch(s, scan.slice_pitch_rad[static_cast<std::size_t>(s)]);
}

void RayModel::SetSlicePitch(int slice, double pitch_rad) {
    const auto s = static_cast<std::size_t>(slice);
    origins_[s] = geometry::RayOriginInRobot(geometry_, pitch_rad);
    cos_pitch_[s] = std::cos(pitch_rad);
    sin_pitch_[s] = std::sin(pitch_rad);
}

Eigen::Vector3d RayModel::Direction(int slice, int point) const {
    // Same convention as geometry::RayDirectionInRobot, from the precomputed tables.
    const auto s = static_cast<std::size_t>(slice);
    const double ca = cos_azimuth_[static_cast<std::size_t>(point)];
    return {ca * cos_pitch_[s], sin_azimuth_[static_cast<std::size_t>(point)], ca * sin_pitch_[s]};
}

SliceProfile RayModel::ExtractSlice(const geometry::Scan3D& scan, int slice) const {
    SliceProfile profile;
    profile.slice = slice;
    profile.origin_robot = Origin(slice);
    profile.points.reserve(static_cast<std::size_t>(points_));
    const bool explicit_points = !scan.cell_points_robot.empty();
    for (int p = 0; p < points_; ++p) {
        const std::size_t i = scan.Index(slice, p);
        if (!scan.valid[i]) continue;
        ProfilePoint point;
        point.ray = p;
        if (explicit_points) {
            point.p_robot = scan.cell_points_robot[i].cast<double>();
            point.range_m = (point.p_robot - profile.origin_robot).norm();
        } else {
            point.range_m = scan.range_m[i];
            point.p_robot = profile.origin_robot + point.range_m * Direction(slice, p);
        }
        if (!point.p_robot.allFinite() || !std::isfinite(point.range_m) || point.range_m <= 0.0) {
            ++profile.non_finite;
            continue;
        }
        profile.points.push_back(point);
    }
    return profile;
}

}  // namespace ariadne::scan_processing
