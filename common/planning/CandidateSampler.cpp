#include "planning/CandidateSampler.hpp"

#include <limits>

namespace ariadne::planning {

std::size_t UniformRng::Index(std::size_t n) {
    const std::uint64_t range = static_cast<std::uint64_t>(n);
    const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t limit = max - max % range;  // accept [0, limit): no modulo bias
    std::uint64_t x = engine_();
    while (x >= limit) x = engine_();
    return static_cast<std::size_t>(x % range);
}

std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

std::vector<Eigen::Vector2d> SampleUniform(const EdgeGrid& grid, std::size_t n, UniformRng& rng) {
    std::vector<std::size_t> cells;  // row-major indices of cells not wholly outside
    for (int r = 0; r < grid.Rows(); ++r) {
        for (int c = 0; c < grid.Cols(); ++c) {
            if (grid.CellState(c, r) != EdgeGrid::Cell::kOutside) {
                cells.push_back(static_cast<std::size_t>(r) * grid.Cols() + c);
            }
        }
    }
    std::vector<Eigen::Vector2d> points;
    if (cells.empty()) return points;
    points.reserve(n);
    const std::size_t cols = static_cast<std::size_t>(grid.Cols());
    const double cell = grid.CellSize();
    std::size_t rejected = 0;
    const std::size_t max_rejected = 1000 * n + 1000;
    while (points.size() < n && rejected < max_rejected) {
        const std::size_t index = cells[rng.Index(cells.size())];
        const int c = static_cast<int>(index % cols), r = static_cast<int>(index / cols);
        const double u = rng.Uniform01(), v = rng.Uniform01();
        const Eigen::Vector2d p = grid.Origin() + cell * Eigen::Vector2d(c + u, r + v);
        const bool inside = grid.CellState(c, r) == EdgeGrid::Cell::kInside || grid.Contains(p);
        if (inside) {
            points.push_back(p);
        } else {
            ++rejected;
        }
    }
    return points;
}

}  // namespace ariadne::planning
