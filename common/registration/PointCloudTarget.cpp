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

}  // namespace ariadne::registration
