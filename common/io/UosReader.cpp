#include "io/UosReader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "io/UosFrame.hpp"
#include "io/detail/TextParsing.hpp"

namespace ariadne::io {
namespace {

bool ParseGridHeader(const std::vector<std::string_view>& tok, int& width, int& height) {
    std::size_t w = 0, h = 0;
    if (tok.size() != 3 || (tok[1] != "x" && tok[1] != "X")) return false;
    if (!detail::ParseSize(tok[0], w) || !detail::ParseSize(tok[2], h)) return false;
    width = static_cast<int>(w);
    height = static_cast<int>(h);
    return true;
}

std::string ReadPoints(const std::filesystem::path& path, std::string_view text,
                       const ReaderConfig& config, UosScan& scan) {
    detail::LineReader lines(text);
    std::string_view line;
    std::vector<std::string_view> tok;
    CloudReadResult partial;
    std::unique_ptr<detail::CloudBuilder> builder;
    bool first = true;
    while (lines.Next(line)) {
        detail::SplitTokens(line, 0, tok);
        if (tok.empty()) continue;
        if (first) {
            first = false;
            if (ParseGridHeader(tok, scan.grid_width, scan.grid_height)) continue;
        }
        if (!builder) {
            builder = std::make_unique<detail::CloudBuilder>(config, partial, tok.size() == 4);
            builder->Reserve(text.size() / 24);
        }
        std::array<double, 4> v{0, 0, 0, 0};
        if (tok.size() < 3) {
            return detail::AtLine(path, lines.LineNumber(),
                                  "expected 3 numbers, found " + std::to_string(tok.size()));
        }
        const std::size_t used = std::min<std::size_t>(tok.size(), 4);
        for (std::size_t k = 0; k < used; ++k) {
            if (!detail::ParseDouble(tok[k], v[k])) {
                return detail::AtLine(path, lines.LineNumber(),
                                      detail::Quoted(tok[k]) + " is not a number");
            }
        }
        builder->Add(UosPointToOurs({v[0], v[1], v[2]}), v[3]);
    }
    if (!builder) return detail::InFile(path, "no points");
    builder->Finish();
    scan.cloud_scan = std::move(partial.cloud);
    scan.stats = partial.stats;
    return {};
}

std::string ReadNumberLines(const std::filesystem::path& path, std::size_t lines_wanted,
                            std::size_t per_line, std::vector<std::vector<double>>& rows,
                            bool allow_more) {
    std::string text, error;
    if (!detail::ReadWholeFile(path, text, error)) return error;
    detail::LineReader lines(text);
    std::string_view line;
    std::vector<std::string_view> tok;
    while (lines.Next(line)) {
        detail::SplitTokens(line, 0, tok);
        if (tok.empty()) continue;
        if (!allow_more && rows.size() == lines_wanted) {
            return detail::AtLine(path, lines.LineNumber(), "unexpected extra line");
        }
        if (tok.size() != per_line) {
            return detail::AtLine(path, lines.LineNumber(),
                                  "expected " + std::to_string(per_line) + " numbers, found " +
                                      std::to_string(tok.size()));
        }
        std::vector<double>& row = rows.emplace_back(per_line);
        for (std::size_t k = 0; k < per_line; ++k) {
            if (!detail::ParseDouble(tok[k], row[k]) || !std::isfinite(row[k])) {
                return detail::AtLine(path, lines.LineNumber(),
                                      detail::Quoted(tok[k]) + " is not a finite number");
            }
        }
    }
    if (rows.size() < lines_wanted) {
        return detail::InFile(path, "expected " + std::to_string(lines_wanted) + " lines, found " +
                                        std::to_string(rows.size()));
    }
    return {};
}

}  // namespace

ReaderConfig Uos3dtkDatRangeFilter() {
    ReaderConfig config;
    config.min_range_m = 0.48;
    config.max_range_m = 32.70;
    return config;
}

UosScan ReadUosScan(const std::filesystem::path& scan_3d_path, const ReaderConfig& config) {
    UosScan scan;
    std::string text;
    if (!detail::ReadWholeFile(scan_3d_path, text, scan.error)) return scan;
    scan.error = ReadPoints(scan_3d_path, text, config, scan);
    if (!scan.ok()) {
        scan.cloud_scan = {};
        return scan;
    }
    std::filesystem::path pose_path = scan_3d_path;
    pose_path.replace_extension(".pose");
    std::error_code ec;
    if (std::filesystem::exists(pose_path, ec)) {
        const UosPoseReadResult pose = ReadUosPose(pose_path);
        if (!pose.ok()) {
            scan.error = pose.error;
            scan.cloud_scan = {};
            return scan;
        }
        scan.T_world_scan = pose.T_world_scan;
    }
    return scan;
}

UosPoseReadResult ReadUosPose(const std::filesystem::path& pose_path) {
    UosPoseReadResult result;
    std::vector<std::vector<double>> rows;
    result.error = ReadNumberLines(pose_path, 2, 3, rows, false);
    if (!result.ok()) return result;
    result.T_world_scan =
        UosPoseToOurs({rows[0][0], rows[0][1], rows[0][2]}, {rows[1][0], rows[1][1], rows[1][2]});
    return result;
}

UosFramesReadResult ReadUosFrames(const std::filesystem::path& frames_path) {
    UosFramesReadResult result;
    std::vector<std::vector<double>> rows;
    result.error = ReadNumberLines(frames_path, 1, 17, rows, true);
    if (!result.ok()) return result;
    for (const auto& row : rows) {
        std::array<double, 16> values{};
        std::copy(row.begin(), row.begin() + 16, values.begin());
        result.T_world_scan.push_back(UosTransformToOurs(FromColumnMajor(values)));
        result.tags.push_back(static_cast<int>(std::lround(row[16])));
    }
    return result;
}

}  // namespace ariadne::io
