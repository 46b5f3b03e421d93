#pragma once

#include <cstdint>
#include <polyclipping/clipper.hpp>

namespace ariadne::mapping {

/// std::llround(v) for |v| < 2^63, inline (std::llround is a library call here): the nearest
/// integer, halves away from zero. Exact: v minus its integer part is a representable double.
inline std::int64_t RoundHalfAway(double v) {
    const auto i = static_cast<std::int64_t>(v);  // towards zero
    const double fraction = v - static_cast<double>(i);
    if (fraction >= 0.5) return i + 1;
    if (fraction <= -0.5) return i - 1;
    return i;
}

/// Coordinates within ±2^30 units keep differences below 2^31, so that squared distances and
/// cross products of differences are exact in 64 bits (107 km at 10^4 units per metre).
constexpr ClipperLib::cInt kMaxExactCoordinate = ClipperLib::cInt{1} << 30;

inline bool InExactRange(const ClipperLib::IntPoint& p) {
    return p.X > -kMaxExactCoordinate && p.X < kMaxExactCoordinate && p.Y > -kMaxExactCoordinate &&
           p.Y < kMaxExactCoordinate;
}

}  // namespace ariadne::mapping
