#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mapping/LabeledMap.hpp"
#include "planning/EdgeGrid.hpp"

namespace ariadne::mission {

/// Objects that are the map's walls. A scan sees a door jamb, or a wall through a door, as a
/// patch too small or too low for the wall rules of scan processing, so it becomes an object,
/// and its box, grown into the unobserved space around it, narrows the door. When every return
/// of such an object lies on the seen edges of the slice map (within tolerance_m), it is a
/// vertical surface the map already holds: the rollout keeps the robot inside the map's polygon,
/// whose seen edges are its faces, and a box adds only the unobserved space around them, which
/// other scans may have seen free. Objects with a return off the seen edges (a table's top, a
/// chair's seat, anything a slice at one height does not explain) stay objects. Map frame.
struct MappedStructureConfig {
    double tolerance_m = 0.05;  ///< a return this close to a seen edge lies on it, m; < 0: off
    double min_share = 0.95;    ///< this share of the returns must lie on seen edges, (0, 1]
};

/// Field-named messages for every invalid value; empty when valid.
std::vector<std::string> Validate(const MappedStructureConfig& config);

/// The seen edges of a slice map, indexed for ShareOn.
class SeenEdges {
  public:
    SeenEdges(const mapping::SliceMap& map, double tolerance_m);

    /// The share of `points_m` (map frame) nearer than tolerance_m to a seen edge; 0 for no
    /// points.
    double ShareOn(const std::vector<Eigen::Vector2d>& points_m) const;

  private:
    planning::EdgeGrid grid_;
    double tolerance_m_;
};

}  // namespace ariadne::mission
