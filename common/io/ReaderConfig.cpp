#include "io/ReaderConfig.hpp"

#include <cmath>

namespace ariadne::io {

std::vector<std::string> Validate(const ReaderConfig& config) {
    std::vector<std::string> errors;
    if (!(config.min_range_m >= 0.0)) errors.push_back("min_range_m must be >= 0");
    if (!(config.max_range_m > config.min_range_m)) {
        errors.push_back("max_range_m must exceed min_range_m");
    }
    if (config.headerless_reflectance_column < -1) {
        errors.push_back("headerless_reflectance_column must be -1 (none) or a column index");
    }
    if (config.headerless_reflectance_column >= 0 && config.headerless_reflectance_column < 3) {
        errors.push_back("headerless_reflectance_column must not be one of the x y z columns 0..2");
    }
    return errors;
}

}  // namespace ariadne::io
