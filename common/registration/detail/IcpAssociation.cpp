#include "registration/detail/IcpAssociation.hpp"

#include <cmath>
#include <utility>

namespace ariadne::registration::detail {

bool FacingApplies(const SourceView& source, const CorrespondenceFinder& target,
                   const IcpConfig& config) {
    return config.facing_rule && !source.normals.empty() && target.HasNormals();
}

void DataAssociation(const SourceView& source, const CorrespondenceFinder& target,
                     const IcpConfig& config, IcpState& s) {
    const bool same_source = s.associated_source == &source.points;
    if (same_source && s.associated_distance_m == s.distance_m && s.associated_T == s.T.matrix()) {
        return;  // e.g. the final analysis and statistics at an unchanged estimate
    }
    // The last association of these points warm-starts this one (same result, less search).
    std::swap(s.previous_matches, s.matches);
    const std::vector<Correspondence>* previous = same_source ? &s.previous_matches : nullptr;
    s.associated_source = &source.points;
    s.associated_T = s.T.matrix();
    s.associated_distance_m = s.distance_m;
    s.source_target.resize(source.size());
    for (std::size_t i = 0; i < source.size(); ++i) s.source_target[i] = s.T * source.points[i];
    if (!FacingApplies(source, target, config)) {
        target.FindCorrespondences(s.source_target, s.distance_m, s.matches, previous);
        return;
    }
    const Eigen::Matrix3d R = s.T.linear();
    s.normals_target.resize(source.size());
    for (std::size_t i = 0; i < source.size(); ++i) s.normals_target[i] = R * source.normals[i];
    target.FindFacingCorrespondences(s.source_target, s.normals_target, s.distance_m,
                                     std::cos(config.max_facing_angle_rad), s.matches, previous);
}

}  // namespace ariadne::registration::detail
