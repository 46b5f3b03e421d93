#include "io/VtkReader.hpp"

#include <string>
#include <vector>

#include "io/detail/TextParsing.hpp"

namespace ariadne::io {
namespace {

/// Whitespace-separated tokens across lines, with the line number of the last token.
class TokenCursor {
  public:
    explicit TokenCursor(std::string_view text) : text_(text) {}
    bool Next(std::string_view& token) {
        while (pos_ < text_.size() && IsBlank(text_[pos_])) {
            if (text_[pos_] == '\n') ++line_;
            ++pos_;
        }
        if (pos_ >= text_.size()) return false;
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !IsBlank(text_[pos_])) ++pos_;
        token = text_.substr(start, pos_ - start);
        return true;
    }
    std::size_t Line() const { return line_; }

  private:
    static bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
};

std::string ReadHeader(const std::filesystem::path& path, std::string_view text,
                       std::size_t& offset) {
    detail::LineReader lines(text);
    std::string_view line;
    if (!lines.Next(line) || detail::Trim(line).rfind("# vtk DataFile", 0) != 0) {
        return detail::AtLine(path, 1,
                              "not a legacy VTK file (expected '# vtk DataFile Version ...')");
    }
    lines.Next(line);  // title
    if (!lines.Next(line)) return detail::InFile(path, "file ends inside the header");
    const std::string format = detail::ToLower(detail::Trim(line));
    if (format != "ascii") {
        return detail::AtLine(
            path, 3,
            "only ASCII legacy VTK is supported, found '" + std::string(detail::Trim(line)) + "'");
    }
    std::vector<std::string_view> tok;
    do {
        if (!lines.Next(line)) return detail::InFile(path, "file ends before the DATASET line");
        detail::SplitTokens(line, 0, tok);
    } while (tok.empty());
    if (tok.size() != 2 || detail::ToLower(tok[0]) != "dataset" ||
        detail::ToLower(tok[1]) != "polydata") {
        return detail::AtLine(
            path, lines.LineNumber(),
            "expected 'DATASET POLYDATA', found '" + std::string(detail::Trim(line)) + "'");
    }
    offset = lines.Offset();
    return {};
}

struct VtkCursor {
    TokenCursor tokens;
    std::size_t line_offset;  // lines before the cursor's text
    std::size_t Line() const { return line_offset + tokens.Line(); }
};

std::string ReadNumbers(const std::filesystem::path& path, VtkCursor& c, std::size_t n,
                        std::vector<double>& out) {
    out.resize(n);
    std::string_view tok;
    for (std::size_t i = 0; i < n; ++i) {
        if (!c.tokens.Next(tok)) {
            return detail::InFile(path, "file ends after " + std::to_string(i) + " of " +
                                            std::to_string(n) + " numbers");
        }
        if (!detail::ParseDouble(tok, out[i])) {
            return detail::AtLine(path, c.Line(), detail::Quoted(tok) + " is not a number");
        }
    }
    return {};
}

/// Looks for POINT_DATA SCALARS intensity|reflectance; stops quietly at anything it does not
/// know (attributes are optional, the points are already read).
void ReadIntensity(VtkCursor& c, std::size_t n, std::vector<double>& intensity) {
    std::string_view tok, name, type;
    bool in_point_data = false;
    std::vector<double> values;
    while (c.tokens.Next(tok)) {
        const std::string key = detail::ToLower(tok);
        std::size_t a = 0, b = 0;
        if (key == "vertices" || key == "lines" || key == "polygons" || key == "triangle_strips") {
            if (!c.tokens.Next(name) || !c.tokens.Next(type) || !detail::ParseSize(name, a) ||
                !detail::ParseSize(type, b)) {
                return;
            }
            for (std::size_t i = 0; i < b; ++i) c.tokens.Next(tok);
            continue;
        }
        if (key == "point_data") {
            if (!c.tokens.Next(tok) || !detail::ParseSize(tok, a)) return;
            in_point_data = a == n;
            continue;
        }
        // SCALARS <name> <type> [numComp] LOOKUP_TABLE <table>, then n * numComp values.
        if (key != "scalars" || !in_point_data) return;
        if (!c.tokens.Next(name) || !c.tokens.Next(type) || !c.tokens.Next(tok)) return;
        std::size_t components = 1;
        if (detail::ParseSize(tok, components) && !c.tokens.Next(tok)) return;
        if (detail::ToLower(tok) != "lookup_table" || !c.tokens.Next(tok)) return;
        if (!ReadNumbers({}, c, n * components, values).empty()) return;
        const std::string lower = detail::ToLower(name);
        if (components == 1 && (lower == "intensity" || lower == "reflectance")) {
            intensity = std::move(values);
            return;
        }
    }
}

}  // namespace

CloudReadResult ReadVtk(const std::filesystem::path& path, const ReaderConfig& config) {
    CloudReadResult result;
    std::string text;
    if (!detail::ReadWholeFile(path, text, result.error)) return result;
    std::size_t offset = 0;
    result.error = ReadHeader(path, text, offset);
    if (!result.ok()) return result;
    const std::string_view body = std::string_view(text).substr(offset);
    std::size_t header_lines = 0;
    for (std::size_t i = 0; i < offset; ++i) header_lines += text[i] == '\n' ? 1 : 0;
    VtkCursor c{TokenCursor(body), header_lines};
    std::string_view tok, count, type;
    while (c.tokens.Next(tok) && detail::ToLower(tok) != "points") {
    }
    std::size_t n = 0;
    if (detail::ToLower(tok) != "points" || !c.tokens.Next(count) || !c.tokens.Next(type) ||
        !detail::ParseSize(count, n)) {
        result.error = detail::InFile(path, "no 'POINTS <count> <type>' line");
        return result;
    }
    std::vector<double> xyz, intensity;
    result.error = ReadNumbers(path, c, 3 * n, xyz);
    if (!result.ok()) return result;
    if (config.read_reflectance) ReadIntensity(c, n, intensity);
    const bool with_intensity = intensity.size() == n && n > 0;
    detail::CloudBuilder builder(config, result, with_intensity);
    builder.Reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        builder.Add({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]},
                    with_intensity ? intensity[i] : 0.0);
    }
    builder.Finish();
    return result;
}

}  // namespace ariadne::io
