#include "mission/MappedStructure.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ariadne::mission {
namespace {

std::vector<geometry::LabeledSegment> SeenOnly(const mapping::SliceMap& map) {
    std::vector<geometry::LabeledSegment> edges = mapping::Edges(map);
    std::erase_if(edges, [](const auto& e) { return e.label != geometry::EdgeLabel::kSeen; });
    return edges;
}

double DistanceToSegment(const Eigen::Vector2d& p, const geometry::LabeledSegment& s) {
    const Eigen::Vector2d d = s.b - s.a;
    const double length2 = d.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - s.a).dot(d) / length2, 0.0, 1.0) : 0.0;
    return (s.a + t * d - p).norm();
}

}  // namespace

std::vector<std::string> Validate(const MappedStructureConfig& config) {
    std::vector<std::string> errors;
    if (std::isnan(config.tolerance_m))
        errors.push_back("mapped_structure.tolerance_m must be a number (< 0 disables)");
    if (!(config.min_share > 0.0 && config.min_share <= 1.0))
        errors.push_back("mapped_structure.min_share must be in (0, 1]");
    return errors;
}

SeenEdges::SeenEdges(const mapping::SliceMap& map, double tolerance_m)
    : index_(SeenOnly(map), tolerance_m), tolerance_m_(tolerance_m) {}

double SeenEdges::ShareOn(const std::vector<Eigen::Vector2d>& points_m) const {
    if (points_m.empty()) return 0.0;
    std::vector<std::size_t> near;
    std::size_t on = 0;
    for (const Eigen::Vector2d& p : points_m) {
        index_.Near(p, p, near);
        const bool hit = std::any_of(near.begin(), near.end(), [&](std::size_t i) {
            return DistanceToSegment(p, index_.edges()[i]) <= tolerance_m_;
        });
        on += hit ? 1 : 0;
    }
    return static_cast<double>(on) / static_cast<double>(points_m.size());
}

}  // namespace ariadne::mission
