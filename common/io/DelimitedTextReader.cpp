#include "io/DelimitedTextReader.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "io/detail/TextParsing.hpp"

namespace ariadne::io {
namespace {

struct Columns {
    std::array<int, 3> xyz{0, 1, 2};
    int intensity = -1;
    std::size_t needed = 3;  // tokens a data line must have at least
};

char DetectDelimiter(std::string_view line) {
    if (line.find(',') != std::string_view::npos) return ',';
    if (line.find(';') != std::string_view::npos) return ';';
    return 0;  // tabs and spaces
}

std::string CleanName(std::string_view name) {
    std::string s = detail::ToLower(detail::Trim(name));
    if (s.rfind("//", 0) == 0) s.erase(0, 2);
    if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) {
        s = s.substr(1, s.size() - 2);
    }
    return std::string(detail::Trim(s));
}

bool IsHeader(const std::vector<std::string_view>& tokens) {
    double v = 0.0;
    for (const auto& t : tokens) {
        if (!detail::ParseDouble(t, v)) return true;
    }
    return false;
}

std::string ColumnsFromHeader(const std::filesystem::path& path, std::size_t line,
                              const std::vector<std::string_view>& tokens, Columns& c) {
    c.xyz = {-1, -1, -1};
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        const std::string name = CleanName(tokens[i]);
        const int idx = static_cast<int>(i);
        if (name == "x")
            c.xyz[0] = idx;
        else if (name == "y")
            c.xyz[1] = idx;
        else if (name == "z")
            c.xyz[2] = idx;
        else if (name == "intensity" || name == "reflectance" || name == "scalar_intensity")
            c.intensity = idx;
    }
    static constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        if (c.xyz[a] < 0)
            return detail::AtLine(path, line,
                                  std::string("header has no column '") + kAxes[a] + "'");
    }
    return {};
}

std::string ParseLine(const std::filesystem::path& path, std::size_t n,
                      const std::vector<std::string_view>& tok, const Columns& c,
                      detail::CloudBuilder& builder) {
    if (tok.size() < c.needed) {
        return detail::AtLine(path, n,
                              "expected " + std::to_string(c.needed) + " numbers, found " +
                                  std::to_string(tok.size()));
    }
    static constexpr std::array<const char*, 4> kNames{"x", "y", "z", "reflectance"};
    const std::array<int, 4> want{c.xyz[0], c.xyz[1], c.xyz[2], c.intensity};
    std::array<double, 4> v{0, 0, 0, 0};
    for (int k = 0; k < 4; ++k) {
        if (want[k] < 0) continue;
        if (!detail::ParseDouble(tok[want[k]], v[k])) {
            return detail::AtLine(
                path, n,
                detail::Quoted(tok[want[k]]) + " is not a number (column " + kNames[k] + ")");
        }
    }
    builder.Add({v[0], v[1], v[2]}, v[3]);
    return {};
}

CloudReadResult ReadDelimited(const std::filesystem::path& path, const ReaderConfig& config,
                              bool detect_delimiter) {
    CloudReadResult result;
    std::string text;
    if (!detail::ReadWholeFile(path, text, result.error)) return result;
    detail::LineReader lines(text);
    std::string_view line;
    std::vector<std::string_view> tok;
    Columns columns;
    columns.intensity = config.headerless_reflectance_column;
    bool first = true;
    char delimiter = 0;
    std::unique_ptr<detail::CloudBuilder> builder;
    while (lines.Next(line)) {
        const std::string_view t = detail::Trim(line);
        if (t.empty() || t.front() == '#') continue;
        if (first) {
            first = false;
            delimiter = detect_delimiter ? DetectDelimiter(t) : 0;
            detail::SplitTokens(t, delimiter, tok);
            if (IsHeader(tok)) {
                result.error = ColumnsFromHeader(path, lines.LineNumber(), tok, columns);
                if (!result.ok()) return result;
            }
            int max_col =
                std::max({columns.xyz[0], columns.xyz[1], columns.xyz[2], columns.intensity});
            columns.needed = static_cast<std::size_t>(max_col) + 1;
            builder =
                std::make_unique<detail::CloudBuilder>(config, result, columns.intensity >= 0);
            builder->Reserve(text.size() / 32);
            if (IsHeader(tok)) continue;
        }
        detail::SplitTokens(t, delimiter, tok);
        result.error = ParseLine(path, lines.LineNumber(), tok, columns, *builder);
        if (!result.ok()) {
            result.cloud = {};
            return result;
        }
    }
    if (!builder) {
        result.error = detail::InFile(path, "no points (file is empty or only comments)");
        return result;
    }
    builder->Finish();
    return result;
}

}  // namespace

CloudReadResult ReadCsv(const std::filesystem::path& path, const ReaderConfig& config) {
    return ReadDelimited(path, config, true);
}

CloudReadResult ReadXyz(const std::filesystem::path& path, const ReaderConfig& config) {
    return ReadDelimited(path, config, false);
}

}  // namespace ariadne::io
