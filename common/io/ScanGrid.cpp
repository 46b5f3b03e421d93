#include "io/ScanGrid.hpp"

#include <charconv>

namespace ariadne::io {
namespace {

std::string_view Trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

// A positive decimal integer made of digits only (no sign, no point, no exponent).
bool ParseCount(std::string_view s, int& value) {
    if (s.empty() || s.size() > 9) return false;
    for (char c : s) {
        if (c < '0' || c > '9') return false;
    }
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

ScanGridParse ParseScanGrid(std::string_view text) {
    ScanGridParse grid;
    std::string quoted(1, '\'');  // built by appending: GCC 12 warns on "'" + string (-Wrestrict)
    quoted.append(text).push_back('\'');
    const std::size_t x = text.find_first_of("xX");
    if (x == std::string_view::npos || text.find_first_of("xX", x + 1) != std::string_view::npos ||
        !ParseCount(Trim(text.substr(0, x)), grid.points_per_slice) ||
        !ParseCount(Trim(text.substr(x + 1)), grid.slices)) {
        grid = {};
        grid.error = quoted + " is not POINTSxSLICES (two whole numbers, e.g. 181x256)";
        return grid;
    }
    if (grid.points_per_slice < 2 || grid.slices < 2) {
        grid.error = quoted + ": points per slice and slices must both be at least 2";
    } else if (grid.Cells() > kMaxGridCells) {
        grid.error = quoted + ": " + std::to_string(grid.Cells()) + " cells, more than any " +
                     "scanner's (at most " + std::to_string(kMaxGridCells) + ")";
    }
    if (!grid.ok()) grid.points_per_slice = grid.slices = 0;
    return grid;
}

std::string GridText(int points_per_slice, int slices) {
    return std::to_string(points_per_slice) + " x " + std::to_string(slices);
}

}  // namespace ariadne::io
