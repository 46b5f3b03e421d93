#pragma once

#include <sstream>
#include <string>

namespace ariadne::planning {

/// A number with 4 significant digits, for the human-readable reasons of a plan.
inline std::string FormatNumber(double value) {
    std::ostringstream s;
    s.precision(4);
    s << value;
    return s.str();
}

}  // namespace ariadne::planning
