#include "registration/PointCloudTarget.hpp"

namespace ariadne::registration {
namespace {

/// Walks an earlier association (in query order) alongside the queries 0, 1, 2, ...
class PreviousMatches {
  public:
    explicit PreviousMatches(const std::vector<Correspondence>* previous) : previous_(previous) {}
    /// The target index query i was matched to, or -1 (none, or no earlier association).
    std::int32_t Of(std::size_t i) {
        if (previous_ == nullptr) return -1;
        const std::vector<Correspondence>& p = *previous_;
        while (next_ < p.size() && p[next_].source_index < i) ++next_;
        return next_ < p.size() && p[next_].source_index == i ? p[next_].target_index : -1;
    }

  private:
    const std::vector<Correspondence>* previous_;
    std::size_t next_ = 0;
};

}  // namespace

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
                                           std::vector<Correspondence>& out,
                                           const std::vector<Correspondence>* previous) const {
    out.clear();
    const double max_d2 = max_distance_m * max_distance_m;
    PreviousMatches hints(previous);
    for (std::size_t i = 0; i < queries_target.size(); ++i) {
        const KdTree::Nearest nn = tree_.FindNearestWithin(queries_target[i], max_d2, hints.Of(i));
        if (nn.index < 0) continue;
        Correspondence c;
        c.source_index = static_cast<std::uint32_t>(i);
        c.target_index = nn.index;
        c.target_point = points_[static_cast<std::size_t>(nn.index)];
        if (!normals_.empty()) c.target_normal = normals_[static_cast<std::size_t>(nn.index)];
        c.distance2 = nn.distance2;
        out.push_back(c);
    }
}

void PointCloudTarget::FindFacingCorrespondences(
    const std::vector<Eigen::Vector3d>& queries_target,
    const std::vector<Eigen::Vector3d>& query_normals_target, double max_distance_m,
    double min_cos_angle, std::vector<Correspondence>& out,
    const std::vector<Correspondence>* previous) const {
    if (normals_.empty()) {  // nothing to refute a pair with
        FindCorrespondences(queries_target, max_distance_m, out, previous);
        return;
    }
    out.clear();
    const double max_d2 = max_distance_m * max_distance_m;
    std::vector<std::uint32_t> indices;
    std::vector<float> distances2;
    PreviousMatches hints(previous);
    for (std::size_t i = 0; i < queries_target.size(); ++i) {
        const Eigen::Vector3d& n_q = query_normals_target[i];
        const KdTree::Nearest nn = tree_.FindNearestWithin(queries_target[i], max_d2, hints.Of(i));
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
        c.target_index = static_cast<std::int32_t>(best);
        c.target_point = points_[static_cast<std::size_t>(best)];
        c.target_normal = normals_[static_cast<std::size_t>(best)];
        c.distance2 = best_d2;
        out.push_back(c);
    }
}

}  // namespace ariadne::registration
