#pragma once

#include <vector>

#include <Eigen/Core>

namespace ariadne::geometry {

/// An unorganised cloud: points in metres in the frame its owner names, with an optional
/// reflectance (0..1) per point. reflectance is either empty or the same size as points.
struct PointCloud {
    std::vector<Eigen::Vector3d> points;
    std::vector<float> reflectance;

    std::size_t size() const { return points.size(); }
    bool empty() const { return points.empty(); }
    bool HasReflectance() const { return !reflectance.empty(); }
};

}  // namespace ariadne::geometry
