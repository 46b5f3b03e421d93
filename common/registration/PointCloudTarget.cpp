#include "registration/PointCloudTarget.hpp"

namespace ariadne::registration {

PointCloudTarget::PointCloudTarget(std::vector<Eigen::Vector3d> points,
                                   const std::optional<NormalConfig>& normals,
                                   const Eigen::Vector3d& viewpoint)
    : points_(std::move(points)), tree_(points_) {
    if (normals) normals_ = EstimateNormals(points_, tree_, *normals, viewpoint);
}

PointCloudTarget::PointCloudTarget(std::vector<Eigen::Vector3d> points,
                                   std::vector<Eigen::Vector3d> normals)
    : points_(std::move(points)), normals_(std::move(normals)), tree_(points_) {
    if (normals_.size() != points_.size()) normals_.clear();
}

void PointCloudTarget::FindCorrespondences(const std::vector<Eigen::Vector3d>& queries_target,
                                           double max_distance_m,
                                           std::vector<Correspondence>& out) const {
    out.clear();
    const double max_d2 = max_distance_m * max_distance_m;
    for (std::size_t i = 0; i < queries_target.size(); ++i) {
        const KdTree::Nearest nn = tree_.FindNearestWithin(queries_target[i], max_d2);
        if (nn.index < 0) continue;
        Correspondence c;
        c.source_index = static_cast<std::uint32_t>(i);
        c.target_point = points_[static_cast<std::size_t>(nn.index)];
        if (!normals_.empty()) c.target_normal = normals_[static_cast<std::size_t>(nn.index)];
        c.distance2 = nn.distance2;
        out.push_back(c);
    }
}

void PointCloudTarget::FindFacingCorrespondences(
    const std::vector<Eigen::Vector3d>& queries_target,
    const std::vector<Eigen::Vector3d>& query_normals_target, double max_distance_m,
    double min_cos_angle, std::vector<Correspondence>& out) const {
    if (normals_.empty()) {  // nothing to refute a pair with
        FindCorrespondences(queries_target, max_distance_m, out);
        return;
    }
    out.clear();
    const double max_d2 = max_distance_m * max_distance_m;
    std::vector<std::uint32_t> indices;
    std::vector<float> distances2;
    for (std::size_t i = 0; i < queries_target.size(); ++i) {
        const Eigen::Vector3d& n_q = query_normals_target[i];
        const KdTree::Nearest nn = tree_.FindNearestWithin(queries_target[i], max_d2);
        if (nn.index < 0) continue;
        std::int64_t best = nn.index;
        double best_d2 = nn.distance2;
        if (!Faces(n_q, normals_[static_cast<std::size_t>(nn.index)], min_cos_angle)) {
            // The nearest point faces away (e.g. the other face of a thin wall): the nearest one
            // among the next candidates that faces the query, if any.
            best = -1;
            tree_.FindKnn(queries_target[i], kFacingCandidates, indices, distances2, max_d2);
            for (std::size_t k = 0; k < indices.size(); ++k) {
                if (static_cast<double>(distances2[k]) > max_d2) break;
                if (Faces(n_q, normals_[indices[k]], min_cos_angle)) {
                    best = indices[k];
                    best_d2 = static_cast<double>(distances2[k]);
                    break;
                }
            }
            if (best < 0) continue;
        }
        Correspondence c;
        c.source_index = static_cast<std::uint32_t>(i);
        c.target_point = points_[static_cast<std::size_t>(best)];
        c.target_normal = normals_[static_cast<std::size_t>(best)];
        c.distance2 = best_d2;
        out.push_back(c);
    }
}

}  // namespace ariadne::registration
