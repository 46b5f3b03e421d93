#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace ariadne::io {

/// The grid of an organised scan as a user gives it: "<points per slice>x<slices>", e.g.
/// "181x256" (the syntax of `ariadne explore --resolution`; "181 x 256" and 'X' are accepted too,
/// as 3DTK's old "W x H" header line). Any scanner, so any size from 2 x 2 up to kMaxGridCells.
struct ScanGridParse {
    int points_per_slice = 0;  ///< W: cells per slice (grid width)
    int slices = 0;            ///< H: slices (grid height)
    std::string error;         ///< what is wrong with the text, empty on success

    bool ok() const { return error.empty(); }
    std::size_t Cells() const {
        return static_cast<std::size_t>(points_per_slice) * static_cast<std::size_t>(slices);
    }
};

/// Upper bound on W * H (far above any scanner's: 721 x 256 = 184,576 cells; 3DTK's own data:
/// 360 x 226), so that a typo cannot make a reader reserve gigabytes.
inline constexpr std::size_t kMaxGridCells = 100'000'000;

/// Parses "WxH"; the error quotes the text and says what is wrong. Never throws.
ScanGridParse ParseScanGrid(std::string_view text);

/// "W x H", as the messages and 3DTK's header line write a grid.
std::string GridText(int points_per_slice, int slices);

}  // namespace ariadne::io
