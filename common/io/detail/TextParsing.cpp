#include "io/detail/TextParsing.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>

namespace ariadne::io::detail {

bool ReadWholeFile(const std::filesystem::path& path, std::string& content, std::string& error) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        error = InFile(path, "no such file");
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = InFile(path, "cannot open for reading");
        return false;
    }
    const auto size = std::filesystem::file_size(path, ec);
    content.resize(ec ? 0 : static_cast<std::size_t>(size));
    in.read(content.data(), static_cast<std::streamsize>(content.size()));
    if (static_cast<std::size_t>(in.gcount()) != content.size()) {
        error = InFile(path, "read failed after " + std::to_string(in.gcount()) + " bytes");
        return false;
    }
    return true;
}

bool LineReader::Next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++line_number_;
    return true;
}

std::string_view Trim(std::string_view s) {
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (!s.empty() && blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && blank(s.back())) s.remove_suffix(1);
    return s;
}

std::string ToLower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

bool ParseDouble(std::string_view token, double& value) {
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    if (token.empty()) return false;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && ptr == token.data() + token.size();
}

bool ParseSize(std::string_view token, std::size_t& value) {
    if (token.empty()) return false;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && ptr == token.data() + token.size();
}

void SplitTokens(std::string_view line, char delimiter, std::vector<std::string_view>& tokens) {
    tokens.clear();
    if (delimiter == 0) {
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
            const std::size_t start = i;
            while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
            if (i > start) tokens.push_back(line.substr(start, i - start));
        }
        return;
    }
    std::size_t start = 0;
    while (true) {
        const std::size_t end = line.find(delimiter, start);
        tokens.push_back(
            Trim(line.substr(start, end == std::string_view::npos ? end : end - start)));
        if (end == std::string_view::npos) break;
        start = end + 1;
    }
}

std::string Quoted(std::string_view s) {
    std::string out = "'";
    out.append(s);
    out += '\'';
    return out;
}

std::string AtLine(const std::filesystem::path& path, std::size_t line,
                   const std::string& message) {
    return path.string() + ":" + std::to_string(line) + ": " + message;
}

std::string InFile(const std::filesystem::path& path, const std::string& message) {
    return path.string() + ": " + message;
}

CloudBuilder::CloudBuilder(const ReaderConfig& config, CloudReadResult& result, bool with_intensity)
    : config_(config),
      result_(result),
      with_intensity_(with_intensity && config.read_reflectance) {}

void CloudBuilder::Reserve(std::size_t n) {
    result_.cloud.points.reserve(n);
    if (with_intensity_) raw_intensity_.reserve(n);
}

void CloudBuilder::Add(const Eigen::Vector3d& p, double intensity) {
    ReadStats& stats = result_.stats;
    ++stats.points_in_file;
    if (!p.allFinite()) {
        ++stats.dropped_non_finite;
        return;
    }
    if (config_.drop_origin_points && p.x() == 0.0 && p.y() == 0.0 && p.z() == 0.0) {
        ++stats.dropped_origin;
        return;
    }
    const double range = p.norm();
    if (range < config_.min_range_m || range > config_.max_range_m) {
        ++stats.dropped_range;
        return;
    }
    result_.cloud.points.push_back(p);
    if (with_intensity_) raw_intensity_.push_back(std::isfinite(intensity) ? intensity : 0.0);
}

void CloudBuilder::Finish(double type_max) {
    if (!with_intensity_) return;
    double scale = 1.0;
    if (type_max > 0.0) {
        scale = 1.0 / type_max;
    } else {
        double max_value = 0.0;
        for (double v : raw_intensity_) max_value = std::max(max_value, v);
        if (max_value > 1.0) scale = 1.0 / max_value;
    }
    result_.stats.reflectance_scale = scale;
    auto& out = result_.cloud.reflectance;
    out.resize(raw_intensity_.size());
    for (std::size_t i = 0; i < raw_intensity_.size(); ++i) {
        out[i] = static_cast<float>(std::clamp(raw_intensity_[i] * scale, 0.0, 1.0));
    }
}

}  // namespace ariadne::io::detail
