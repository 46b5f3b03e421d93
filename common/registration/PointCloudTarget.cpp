#include "registration/PointCloudTarget.hpp"

#include <cmath>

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

/// Squared distance as nanoflann computes it (float, axis by axis).
float Distance2(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    float d2 = 0.0f;
    for (int axis = 0; axis < 3; ++axis) d2 += (a[axis] - b[axis]) * (a[axis] - b[axis]);
    return d2;
}

}  // namespace

PointCloudTarget::PointCloudTarget(std::vector<Eigen::Vector3d> points,
                                   const std::optional<NormalConfig>& normals,
                                   const Eigen::Vector3d& viewpoint)
    : points_(std::move(points)), tree_(points_) {
    if (!normals) return;
    // EstimateNormals, keeping each point's nearest neighbours for the warm-started search.
    const std::size_t n = points_.size(), k = kShellNeighbours;
    normals_.resize(n);
    points_f_.resize(n);
    shell_neighbours_.resize(n * k);
    shell_radius_.resize(n);
    NormalEstimator estimate(points_, tree_, *normals, viewpoint);
    const float max_d2 = static_cast<float>(normals->max_radius_m * normals->max_radius_m);
    for (std::size_t i = 0; i < n; ++i) {
        normals_[i] = estimate(i);
        points_f_[i] = points_[i].cast<float>();
        const std::vector<std::uint32_t>& near = estimate.neighbours();
        const std::vector<float>& d2 = estimate.neighbour_distances2();
        // The first k + 1 found (i itself among them): every point not among their first k is
        // at least as far as the (k + 1)-th, or beyond the radius when fewer were found.
        std::size_t used = 0;
        for (std::size_t m = 0; m < near.size() && m < k && d2[m] < max_d2; ++m)
            shell_neighbours_[i * k + used++] = near[m];
        for (; used < k; ++used) shell_neighbours_[i * k + used] = static_cast<std::uint32_t>(i);
        const bool full = near.size() > k && d2[k] < max_d2;
        shell_radius_[i] = full ? std::sqrt(d2[k]) : std::sqrt(max_d2);
    }
}

PointCloudTarget::PointCloudTarget(std::vector<Eigen::Vector3d> points,
                                   std::vector<Eigen::Vector3d> normals)
    : points_(std::move(points)), normals_(std::move(normals)), tree_(points_) {
    if (normals_.size() != points_.size()) normals_.clear();
}

KdTree::Nearest PointCloudTarget::Nearest(const Eigen::Vector3d& q, double max_d2,
                                          std::int32_t hint) const {
    if (hint < 0 || shell_radius_.empty()) return tree_.FindNearestWithin(q, max_d2, hint);
    const Eigen::Vector3f qf = q.cast<float>();
    const std::size_t h = static_cast<std::size_t>(hint);
    const float to_hint2 = Distance2(qf, points_f_[h]);
    std::uint32_t best = static_cast<std::uint32_t>(h);
    float best2 = to_hint2;
    bool tie = false;
    for (std::size_t m = 0; m < kShellNeighbours; ++m) {
        const std::uint32_t c = shell_neighbours_[h * kShellNeighbours + m];
        if (c == best || c == h) continue;
        const float d2 = Distance2(qf, points_f_[c]);
        if (d2 < best2) {
            best = c;
            best2 = d2;
            tie = false;
        } else if (d2 == best2) {
            tie = true;  // the tree's choice between equals depends on its traversal: ask it
        }
    }
    // Any point outside the shell is at least shell - |q - hint| from q; 0.1 mm covers the
    // float rounding of the distances (~1e-7 relative).
    const double certain = static_cast<double>(shell_radius_[h]) -
                           std::sqrt(static_cast<double>(to_hint2)) - 1e-4;
    if (tie || !(std::sqrt(static_cast<double>(best2)) < certain))
        return tree_.FindNearestWithin(q, max_d2, hint);
    KdTree::Nearest out;
    if (best2 < static_cast<float>(max_d2)) {  // the tree's strict bound
        out.index = static_cast<std::int32_t>(best);
        out.distance2 = static_cast<double>(best2);
    }
    return out;
}

void PointCloudTarget::FindCorrespondences(const std::vector<Eigen::Vector3d>& queries_target,
                                           double max_distance_m,
                                           std::vector<Correspondence>& out,
                                           const std::vector<Correspondence>* previous) const {
    out.clear();
    const double max_d2 = max_distance_m * max_distance_m;
    PreviousMatches hints(previous);
    for (std::size_t i = 0; i < queries_target.size(); ++i) {
        const KdTree::Nearest nn = Nearest(queries_target[i], max_d2, hints.Of(i));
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
        const KdTree::Nearest nn = Nearest(queries_target[i], max_d2, hints.Of(i));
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
