#include "registration/EveryNth.hpp"

#include <algorithm>

namespace ariadne::registration {

std::size_t StrideFor(std::size_t n, std::size_t max_samples) {
    return std::max<std::size_t>(1, n / std::max<std::size_t>(1, max_samples));
}

PointsWithNormals EveryNth(const std::vector<Eigen::Vector3d>& points,
                           const std::vector<Eigen::Vector3d>& normals, std::size_t stride) {
    stride = std::max<std::size_t>(1, stride);
    const bool with_normals = normals.size() == points.size();
    PointsWithNormals out;
    out.points.reserve(points.size() / stride + 1);
    if (with_normals) out.normals.reserve(points.size() / stride + 1);
    for (std::size_t i = 0; i < points.size(); i += stride) {
        out.points.push_back(points[i]);
        if (with_normals) out.normals.push_back(normals[i]);
    }
    return out;
}

}  // namespace ariadne::registration
