#include <algorithm>
#include <cmath>
#include <limits>

#include "world/FreeSpace.hpp"

namespace ariadne::world {
namespace {

void CollectCrossings(const geometry::Ring2& ring, double y, std::vector<double>& xs) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Eigen::Vector2d& a = ring[i];
        const Eigen::Vector2d& b = ring[j];
        if ((a.y() > y) != (b.y() > y))
            xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
}

}  // namespace

bool FreeSpaceRaster::IsFree(const Eigen::Vector2d& p) const {
    const double c = std::floor((p.x() - origin_xy.x()) / resolution_m);
    const double r = std::floor((p.y() - origin_xy.y()) / resolution_m);
    if (!(c >= 0 && r >= 0 && c < cols && r < rows)) return false;
    return free[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
                static_cast<std::size_t>(c)] != 0;
}

double FreeSpaceRaster::FreeArea() const {
    const auto n = std::count(free.begin(), free.end(), std::uint8_t{1});
    return static_cast<double>(n) * resolution_m * resolution_m;
}

FreeSpaceRaster Rasterize(const std::vector<geometry::LabeledPolygon>& polygons,
                          double resolution_m) {
    FreeSpaceRaster raster;
    raster.resolution_m = resolution_m;
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const auto& p : polygons) {
        for (const auto& v : p.outer.vertices) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
    }
    if (!(resolution_m > 0.0) || !(lo.x() <= hi.x())) return raster;
    raster.origin_xy = {std::floor(lo.x() / resolution_m) * resolution_m,
                        std::floor(lo.y() / resolution_m) * resolution_m};
    raster.cols = static_cast<int>(std::ceil((hi.x() - raster.origin_xy.x()) / resolution_m));
    raster.rows = static_cast<int>(std::ceil((hi.y() - raster.origin_xy.y()) / resolution_m));
    raster.free.assign(
        static_cast<std::size_t>(raster.cols) * static_cast<std::size_t>(raster.rows), 0);
    std::vector<double> xs;
    for (int r = 0; r < raster.rows; ++r) {
        const double y = raster.origin_xy.y() + (r + 0.5) * resolution_m;
        xs.clear();
        for (const auto& p : polygons) {
            CollectCrossings(p.outer.vertices, y, xs);
            for (const auto& h : p.holes) CollectCrossings(h.vertices, y, xs);
        }
        std::sort(xs.begin(), xs.end());
        for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
            // Cells whose centre x_c = origin + (c + 0.5) res lies in [xs[k], xs[k + 1]).
            const double c0 = std::ceil((xs[k] - raster.origin_xy.x()) / resolution_m - 0.5);
            const double c1 = std::ceil((xs[k + 1] - raster.origin_xy.x()) / resolution_m - 0.5);
            const int from = std::max(0, static_cast<int>(c0));
            const int to = std::min(raster.cols, static_cast<int>(c1));
            for (int c = from; c < to; ++c)
                raster.free[static_cast<std::size_t>(r * raster.cols + c)] = 1;
        }
    }
    return raster;
}

}  // namespace ariadne::world
