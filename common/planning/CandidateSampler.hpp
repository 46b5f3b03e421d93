#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "planning/EdgeGrid.hpp"

namespace ariadne::planning {

/// Seeded random numbers whose sequence does not depend on the standard library: mt19937_64
/// (fixed by the standard) turned into doubles from its top 53 bits and into indices by
/// rejection, so equal seeds give equal candidates everywhere.
class UniformRng {
  public:
    explicit UniformRng(std::uint64_t seed) : engine_(seed) {}
    /// Uniform in [0, 1).
    double Uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    /// Uniform in {0, ..., n - 1}; n > 0.
    std::size_t Index(std::size_t n);

  private:
    std::mt19937_64 engine_;
};

/// A seed for stream `stream` derived from `seed` (SplitMix64), e.g. one stream per slice.
std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t stream);

/// Draws up to n points exactly uniformly over the map's interior (map frame, metres).
/// Rejection sampling over the grid cells that are not wholly outside: the cells have equal
/// area, so picking one uniformly and a point uniformly in it, then keeping the point when it
/// is inside the map, gives the uniform law on the map. Wholly inside cells need no test.
/// Stops early (fewer points) only after 1000 n + 1000 rejected tries, i.e. for a map of no area.
std::vector<Eigen::Vector2d> SampleUniform(const EdgeGrid& grid, std::size_t n, UniformRng& rng);

}  // namespace ariadne::planning
