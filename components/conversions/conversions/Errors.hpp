#pragma once

#include <string>
#include <vector>

namespace ariadne::conversions {

/// Joins validation messages with "; " for one rejection reason.
inline std::string JoinErrors(const std::vector<std::string>& errors) {
    std::string out;
    for (const auto& e : errors) out += (out.empty() ? "" : "; ") + e;
    return out;
}

}  // namespace ariadne::conversions
