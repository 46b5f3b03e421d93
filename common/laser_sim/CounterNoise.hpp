#pragma once

#include <cstdint>

namespace ariadne::laser_sim {

/// SplitMix64's finalizer: a bijective 64-bit mix.
constexpr std::uint64_t Mix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31U);
}

/// Counter-based random bits: the same (seed, stream, index) always gives the same value, in
/// any order and on any thread, so noise does not depend on how work is split.
constexpr std::uint64_t CounterBits(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
    return Mix64(Mix64(Mix64(seed) ^ stream) ^ index);
}

/// Fills n1[i], n2[i] (i < count) with two independent standard normal deviates for counter
/// first_index + i of (seed, stream), by the Box-Muller transform (vectorised).
void GaussianPairs(std::uint64_t seed, std::uint64_t stream, std::uint64_t first_index, int count,
                   float* n1, float* n2);

}  // namespace ariadne::laser_sim
