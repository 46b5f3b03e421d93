#include "planning/UnresolvedTargets.hpp"

#include <algorithm>

namespace ariadne::planning {
namespace {

bool NearUnseen(const Eigen::Vector2d& p, const std::vector<geometry::LabeledSegment>& unseen,
                double radius_m) {
    return std::any_of(unseen.begin(), unseen.end(), [&](const geometry::LabeledSegment& e) {
        return geometry::DistanceToSegment(p, e.a, e.b) <= radius_m;
    });
}

}  // namespace

void UnresolvedTargets::AddOutcome(const std::vector<Eigen::Vector2d>& targets_m,
                                   const std::vector<geometry::LabeledSegment>& edges) {
    if (config_.max_unresolved_views <= 0) return;
    std::vector<geometry::LabeledSegment> unseen;
    for (const geometry::LabeledSegment& e : edges) {
        if (e.label == geometry::EdgeLabel::kUnseen) unseen.push_back(e);
    }
    // What a later scan resolved is forgotten.
    std::erase_if(points_, [&](const Point& t) {
        return !NearUnseen(t.p_m, unseen, config_.match_radius_m);
    });
    const double merge2 = config_.exhausted_radius_m * config_.exhausted_radius_m;
    std::vector<bool> counted(points_.size(), false);  // one count per view and point
    for (const Eigen::Vector2d& target : targets_m) {
        if (!NearUnseen(target, unseen, config_.match_radius_m)) continue;
        auto it = std::find_if(points_.begin(), points_.end(), [&](const Point& t) {
            return (t.p_m - target).squaredNorm() <= merge2;
        });
        if (it == points_.end()) {
            points_.push_back({target, 1});
            counted.push_back(true);
            continue;
        }
        const auto i = static_cast<std::size_t>(it - points_.begin());
        if (!counted[i]) ++it->unresolved;
        counted[i] = true;
    }
}

std::vector<Eigen::Vector2d> UnresolvedTargets::Exhausted() const {
    std::vector<Eigen::Vector2d> out;
    if (config_.max_unresolved_views <= 0) return out;
    for (const Point& t : points_) {
        if (t.unresolved >= config_.max_unresolved_views) out.push_back(t.p_m);
    }
    return out;
}

}  // namespace ariadne::planning
