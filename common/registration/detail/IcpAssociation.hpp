#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "registration/Correspondence.hpp"
#include "registration/IcpConfig.hpp"

/// The correspondence search of AlignIcp (step 1) and the state it works on.
namespace ariadne::registration::detail {

/// The source: points (source frame, m) and their oriented unit normals (source frame; empty when
/// unknown, zero vectors for points without one).
struct SourceView {
    const std::vector<Eigen::Vector3d>& points;
    const std::vector<Eigen::Vector3d>& normals;
    std::size_t size() const { return points.size(); }
};

struct IcpState {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    double distance_m = 0.0;
    std::vector<Eigen::Vector3d> source_target;   // the source at T
    std::vector<Eigen::Vector3d> normals_target;  // its normals at T (facing rule only)
    std::vector<Correspondence> matches;
    std::vector<Correspondence> previous_matches;  // the association before `matches`
    // What `matches` was computed for: an association is reused when nothing changed.
    const std::vector<Eigen::Vector3d>* associated_source = nullptr;
    Eigen::Matrix4d associated_T = Eigen::Matrix4d::Zero();
    double associated_distance_m = -1.0;
};

/// True when the facing rule applies: on, with source and target normals.
bool FacingApplies(const SourceView& source, const CorrespondenceFinder& target,
                   const IcpConfig& config);

/// Step 1: nearest neighbours within d_k; with the facing rule, the nearest target point whose
/// oriented normal n_t satisfies (R n_s) . n_t >= cos(max_facing_angle) (Faces()).
void DataAssociation(const SourceView& source, const CorrespondenceFinder& target,
                     const IcpConfig& config, IcpState& s);

}  // namespace ariadne::registration::detail
