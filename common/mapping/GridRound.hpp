#pragma once

#include <cstdint>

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

}  // namespace ariadne::mapping
