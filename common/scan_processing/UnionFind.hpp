#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ariadne::scan_processing {

/// Root of element i in the union-find forest `parent` (parent[r] == r at a root), halving the
/// path on the way.
inline int FindRoot(std::vector<int>& parent, int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
        const int grand = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
        parent[static_cast<std::size_t>(i)] = grand;
        i = grand;
    }
    return i;
}

/// Joins the sets of a and b; the smaller root becomes the root of both.
inline void Unite(std::vector<int>& parent, int a, int b) {
    a = FindRoot(parent, a);
    b = FindRoot(parent, b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
}

}  // namespace ariadne::scan_processing
