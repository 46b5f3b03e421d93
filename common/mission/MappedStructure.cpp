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
    : grid_(SeenOnly(map)), tolerance_m_(tolerance_m) {}

double SeenEdges::ShareOn(const std::vector<Eigen::Vector2d>& points_m) const {
    if (points_m.empty()) return 0.0;
    const auto on = std::count_if(points_m.begin(), points_m.end(), [&](const Eigen::Vector2d& p) {
        return grid_.AnyEdgeWithin(p, tolerance_m_);
    });
    return static_cast<double>(on) / static_cast<double>(points_m.size());
}

}  // namespace ariadne::mission
