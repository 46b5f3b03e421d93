#include "registration/KdTree.hpp"

#include <algorithm>
#include <nanoflann.hpp>

namespace ariadne::registration {

/// nanoflann dataset adaptor over the float copy.
struct FloatCloudAdaptor {
    std::vector<Eigen::Vector3f> points;
    std::size_t kdtree_get_point_count() const { return points.size(); }
    float kdtree_get_pt(std::size_t i, std::size_t dim) const {
        return points[i][static_cast<Eigen::Index>(dim)];
    }
    template <class BBox>
    bool kdtree_get_bbox(BBox& /*bb*/) const {
        return false;
    }
};

using NanoflannTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, FloatCloudAdaptor>,
                                        FloatCloudAdaptor, 3, std::uint32_t>;

/// nanoflann result set keeping the single nearest point inside an initial radius.
class NearestWithinResultSet {
  public:
    using DistanceType = float;
    explicit NearestWithinResultSet(float max_distance2) : best_(max_distance2) {}
    std::size_t size() const { return found_ ? 1 : 0; }
    bool full() const { return found_; }
    bool addPoint(float distance2, std::uint32_t index) {
        if (distance2 < best_) {
            best_ = distance2;
            index_ = index;
            found_ = true;
        }
        return true;
    }
    float worstDist() const { return best_; }
    std::uint32_t index() const { return index_; }

  private:
    float best_;
    std::uint32_t index_ = 0;
    bool found_ = false;
};

struct KdTree::Impl {
    FloatCloudAdaptor cloud;
    std::unique_ptr<NanoflannTree> tree;
};

KdTree::KdTree(const std::vector<Eigen::Vector3d>& points) : impl_(std::make_unique<Impl>()) {
    impl_->cloud.points.reserve(points.size());
    for (const auto& p : points) impl_->cloud.points.push_back(p.cast<float>());
    impl_->tree = std::make_unique<NanoflannTree>(3, impl_->cloud,
                                                  nanoflann::KDTreeSingleIndexAdaptorParams(10));
    if (!points.empty()) impl_->tree->buildIndex();
}

KdTree::~KdTree() = default;
KdTree::KdTree(KdTree&&) noexcept = default;
KdTree& KdTree::operator=(KdTree&&) noexcept = default;

std::size_t KdTree::size() const { return impl_->cloud.points.size(); }

KdTree::Nearest KdTree::FindNearest(const Eigen::Vector3d& q) const {
    Nearest out;
    if (impl_->cloud.points.empty()) return out;
    const Eigen::Vector3f qf = q.cast<float>();
    std::uint32_t index = 0;
    float d2 = 0.0f;
    nanoflann::KNNResultSet<float, std::uint32_t> result(1);
    result.init(&index, &d2);
    impl_->tree->findNeighbors(result, qf.data(), nanoflann::SearchParams(32, 0.0f, false));
    out.index = static_cast<std::int32_t>(index);
    out.distance2 = static_cast<double>(d2);
    return out;
}

KdTree::Nearest KdTree::FindNearestWithin(const Eigen::Vector3d& q, double max_distance2,
                                          std::int32_t hint) const {
    Nearest out;
    if (impl_->cloud.points.empty()) return out;
    const Eigen::Vector3f qf = q.cast<float>();
    float bound = static_cast<float>(max_distance2);
    if (hint >= 0 && static_cast<std::size_t>(hint) < impl_->cloud.points.size()) {
        // The hint's distance as nanoflann computes it (float, axis by axis); the margin of
        // ~100 float ulps keeps the hint and any point as near inside the strict bound, so the
        // nearest point (and, between equally near ones, the first the traversal meets) is the
        // unbounded search's.
        const Eigen::Vector3f& h = impl_->cloud.points[static_cast<std::size_t>(hint)];
        float d2 = 0.0f;
        for (int a = 0; a < 3; ++a) d2 += (qf[a] - h[a]) * (qf[a] - h[a]);
        bound = std::min(bound, d2 * (1.0f + 1e-5f) + std::numeric_limits<float>::min());
    }
    NearestWithinResultSet result(bound);
    impl_->tree->findNeighbors(result, qf.data(), nanoflann::SearchParams(32, 0.0f, false));
    if (result.size() == 1) {
        out.index = static_cast<std::int32_t>(result.index());
        out.distance2 = static_cast<double>(result.worstDist());
    }
    return out;
}

void KdTree::FindKnn(const Eigen::Vector3d& q, std::size_t k, std::vector<std::uint32_t>& indices,
                     std::vector<float>& distances2, double max_distance2) const {
    k = std::min(k, impl_->cloud.points.size());
    indices.resize(k);
    distances2.resize(k);
    if (k == 0) return;
    const Eigen::Vector3f qf = q.cast<float>();
    nanoflann::KNNResultSet<float, std::uint32_t> result(k);
    result.init(indices.data(), distances2.data());
    // KNNResultSet's worst distance is its last slot: seeding it with the bound keeps farther
    // points out and prunes the search from the start.
    if (max_distance2 < static_cast<double>(std::numeric_limits<float>::max())) {
        distances2[k - 1] = static_cast<float>(max_distance2);
    }
    impl_->tree->findNeighbors(result, qf.data(), nanoflann::SearchParams());
    indices.resize(result.size());
    distances2.resize(result.size());
}

}  // namespace ariadne::registration
