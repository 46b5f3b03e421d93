#include "evaluation/TrajectoryCsv.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace ariadne::evaluation {

namespace {

constexpr std::array<const char*, 10> kColumns = {
    "stamp_s",  "true_x_m",     "true_y_m",      "true_yaw_rad",  "odom_x_m",
    "odom_y_m", "odom_yaw_rad", "corrected_x_m", "corrected_y_m", "corrected_yaw_rad"};

std::vector<std::string> SplitFields(const std::string& line) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
}

bool ParseNumber(const std::string& field, double* value) {
    if (field.empty()) return false;
    char* end = nullptr;
    errno = 0;
    *value = std::strtod(field.c_str(), &end);
    return errno == 0 && end == field.c_str() + field.size() && std::isfinite(*value);
}

// Checks one data line; empty on success, else what is wrong.
std::string ParseRow(const std::string& line, TrajectoryRow* row) {
    const std::vector<std::string> fields = SplitFields(line);
    if (fields.size() != kColumns.size()) {
        return "expected " + std::to_string(kColumns.size()) + " comma-separated numbers, found " +
               std::to_string(fields.size()) + " fields";
    }
    std::array<double, 10> v{};
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (!ParseNumber(fields[i], &v[i])) {
            return std::string("column ") + kColumns[i] + ": '" + fields[i] +
                   "' is not a finite number";
        }
    }
    row->stamp_s = v[0];
    row->T_world_robot = {v[1], v[2], v[3]};
    row->T_odom_robot = {v[4], v[5], v[6]};
    row->T_map_robot = {v[7], v[8], v[9]};
    return {};
}

}  // namespace

TrajectoryCsvResult ParseTrajectoryCsv(const std::string& text, const std::string& name) {
    TrajectoryCsvResult r;
    std::istringstream in(text);
    std::string line;
    std::size_t number = 0;
    auto fail = [&](const std::string& what) {
        r.rows.clear();
        r.error = name + ":" + std::to_string(number) + ": " + what;
        return r;
    };
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (number == 1) {
            const std::vector<std::string> header = SplitFields(line);
            for (std::size_t i = 0; i < kColumns.size(); ++i) {
                if (i >= header.size() || header[i] != kColumns[i]) {
                    return fail(std::string("header: column ") + std::to_string(i + 1) +
                                " must be '" + kColumns[i] + "'");
                }
            }
            if (header.size() != kColumns.size()) return fail("header: extra columns");
            continue;
        }
        if (line.empty()) continue;
        TrajectoryRow row;
        const std::string error = ParseRow(line, &row);
        if (!error.empty()) return fail(error);
        if (!r.rows.empty() && row.stamp_s < r.rows.back().stamp_s) {
            return fail("stamp_s decreases (" + std::to_string(row.stamp_s) + " after " +
                        std::to_string(r.rows.back().stamp_s) + ")");
        }
        r.rows.push_back(row);
    }
    if (number == 0) return fail("empty file (expected the header line)");
    if (r.rows.empty()) {
        r.error = name + ": no trajectory rows after the header";
    }
    return r;
}

TrajectoryCsvResult ReadTrajectoryCsv(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        TrajectoryCsvResult r;
        r.error = path.string() + ": cannot open (missing or unreadable)";
        return r;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return ParseTrajectoryCsv(text.str(), path.string());
}

}  // namespace ariadne::evaluation
