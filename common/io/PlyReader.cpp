#include "io/PlyReader.hpp"

#include <array>
#include <string>
#include <vector>

#include "io/detail/BinaryFields.hpp"
#include "io/detail/TextParsing.hpp"

namespace ariadne::io {
namespace {

using detail::ScalarType;

struct PlyProperty {
    std::string name;
    ScalarType type = ScalarType::kFloat32;  // item type for lists
    bool is_list = false;
    ScalarType count_type = ScalarType::kUInt8;
};

struct PlyElement {
    std::string name;
    std::size_t count = 0;
    std::vector<PlyProperty> properties;
};

enum class PlyFormat { kAscii, kBinaryLittle, kBinaryBig };

struct PlyHeader {
    PlyFormat format = PlyFormat::kAscii;
    std::vector<PlyElement> elements;
    std::size_t body_offset = 0;
    std::size_t body_first_line = 0;
};

/// Which properties of the vertex element carry x, y, z and intensity (-1 = absent).
struct VertexLayout {
    std::array<int, 3> xyz{-1, -1, -1};
    int intensity = -1;
};

bool IsIntensityName(const std::string& lower) {
    return lower == "intensity" || lower == "reflectance" || lower == "scalar_intensity" ||
           lower == "scalar_reflectance";
}

std::string ParseHeader(const std::filesystem::path& path, std::string_view text,
                        PlyHeader& header) {
    detail::LineReader lines(text);
    std::string_view line;
    if (!lines.Next(line) || detail::Trim(line) != "ply") {
        return detail::AtLine(path, 1, "not a PLY file (first line must be 'ply')");
    }
    std::vector<std::string_view> tok;
    bool have_format = false;
    while (lines.Next(line)) {
        const std::size_t n = lines.LineNumber();
        detail::SplitTokens(line, 0, tok);
        if (tok.empty() || tok[0] == "comment" || tok[0] == "obj_info") continue;
        if (tok[0] == "end_header") {
            if (!have_format) return detail::AtLine(path, n, "end_header before any format line");
            header.body_offset = lines.Offset();
            header.body_first_line = n + 1;
            return {};
        }
        if (tok[0] == "format") {
            if (tok.size() != 3) return detail::AtLine(path, n, "expected 'format <type> 1.0'");
            if (tok[1] == "ascii")
                header.format = PlyFormat::kAscii;
            else if (tok[1] == "binary_little_endian")
                header.format = PlyFormat::kBinaryLittle;
            else if (tok[1] == "binary_big_endian")
                header.format = PlyFormat::kBinaryBig;
            else
                return detail::AtLine(path, n, "unknown format '" + std::string(tok[1]) + "'");
            have_format = true;
        } else if (tok[0] == "element") {
            PlyElement element;
            if (tok.size() != 3 || !detail::ParseSize(tok[2], element.count)) {
                return detail::AtLine(path, n, "expected 'element <name> <count>'");
            }
            element.name = std::string(tok[1]);
            header.elements.push_back(std::move(element));
        } else if (tok[0] == "property") {
            if (header.elements.empty())
                return detail::AtLine(path, n, "property before any element");
            PlyProperty prop;
            const bool list = tok.size() == 5 && tok[1] == "list";
            if (!list && tok.size() != 3) {
                return detail::AtLine(path, n,
                                      "expected 'property <type> <name>' or 'property list <count "
                                      "type> <type> <name>'");
            }
            const auto type = detail::PlyScalarType(list ? tok[3] : tok[1]);
            const auto count_type = list ? detail::PlyScalarType(tok[2]) : type;
            if (!type || !count_type) return detail::AtLine(path, n, "unknown property type");
            prop = {std::string(tok.back()), *type, list, *count_type};
            header.elements.back().properties.push_back(prop);
        } else {
            return detail::AtLine(path, n,
                                  "unexpected header keyword '" + std::string(tok[0]) + "'");
        }
    }
    return detail::InFile(path, "header has no end_header line");
}

std::string FindVertexLayout(const std::filesystem::path& path, const PlyElement& vertex,
                             VertexLayout& layout) {
    static constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};
    for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
        const PlyProperty& p = vertex.properties[i];
        const std::string lower = detail::ToLower(p.name);
        for (int a = 0; a < 3; ++a) {
            if (lower == kAxes[a] && !p.is_list) layout.xyz[a] = static_cast<int>(i);
        }
        if (IsIntensityName(lower) && !p.is_list) layout.intensity = static_cast<int>(i);
    }
    for (int a = 0; a < 3; ++a) {
        if (layout.xyz[a] < 0) {
            return detail::InFile(
                path, std::string("vertex element has no scalar property '") + kAxes[a] + "'");
        }
    }
    return {};
}

std::string ReadAsciiBody(const std::filesystem::path& path, std::string_view body,
                          const PlyHeader& h, const VertexLayout& layout,
                          detail::CloudBuilder& builder) {
    detail::LineReader lines(body);
    std::string_view line;
    std::vector<std::string_view> tok;
    std::vector<double> values;
    const auto line_no = [&] { return h.body_first_line + lines.LineNumber() - 1; };
    for (const PlyElement& element : h.elements) {
        const bool is_vertex = element.name == "vertex";
        for (std::size_t k = 0; k < element.count; ++k) {
            do {
                if (!lines.Next(line)) {
                    return detail::InFile(path, "file ends after " + std::to_string(k) + " of " +
                                                    std::to_string(element.count) + " " +
                                                    element.name + " lines");
                }
            } while (detail::Trim(line).empty());
            if (!is_vertex) continue;  // one instance per line: skipping the line skips it
            detail::SplitTokens(line, 0, tok);
            values.assign(element.properties.size(), 0.0);
            std::size_t t = 0;
            for (std::size_t i = 0; i < element.properties.size(); ++i) {
                const PlyProperty& p = element.properties[i];
                double v = 0.0;
                if (t >= tok.size()) {
                    return detail::AtLine(path, line_no(),
                                          "expected " + std::to_string(element.properties.size()) +
                                              " vertex values, found " +
                                              std::to_string(tok.size()));
                }
                if (!detail::ParseDouble(tok[t], v)) {
                    return detail::AtLine(
                        path, line_no(),
                        detail::Quoted(tok[t]) + " is not a number (property " + p.name + ")");
                }
                ++t;
                if (p.is_list) t += static_cast<std::size_t>(v);  // skip the list's items
                values[i] = v;
            }
            const Eigen::Vector3d point(values[layout.xyz[0]], values[layout.xyz[1]],
                                        values[layout.xyz[2]]);
            builder.Add(point, layout.intensity >= 0 ? values[layout.intensity] : 0.0);
        }
    }
    return {};
}

std::string ReadBinaryBody(const std::filesystem::path& path, std::string_view body,
                           const PlyHeader& h, const VertexLayout& layout,
                           detail::CloudBuilder& builder) {
    const bool big = h.format == PlyFormat::kBinaryBig;
    const auto* data = reinterpret_cast<const unsigned char*>(body.data());
    std::size_t pos = 0;
    std::vector<double> values;
    for (const PlyElement& element : h.elements) {
        const bool is_vertex = element.name == "vertex";
        values.assign(element.properties.size(), 0.0);
        for (std::size_t k = 0; k < element.count; ++k) {
            for (std::size_t i = 0; i < element.properties.size(); ++i) {
                const PlyProperty& p = element.properties[i];
                const ScalarType first = p.is_list ? p.count_type : p.type;
                if (pos + detail::ScalarSize(first) > body.size()) {
                    return detail::InFile(path, "binary body truncated in " + element.name + " " +
                                                    std::to_string(k) + " of " +
                                                    std::to_string(element.count) + " (byte " +
                                                    std::to_string(h.body_offset + pos) + ")");
                }
                const double v = detail::DecodeScalar(data + pos, first, big);
                pos += detail::ScalarSize(first);
                if (p.is_list) {
                    if (!(v >= 0.0))
                        return detail::InFile(path, "negative list length in " + element.name);
                    pos += static_cast<std::size_t>(v) * detail::ScalarSize(p.type);
                }
                values[i] = v;
            }
            if (pos > body.size()) {
                return detail::InFile(
                    path, "binary body truncated in " + element.name + " " + std::to_string(k));
            }
            if (is_vertex) {
                const Eigen::Vector3d point(values[layout.xyz[0]], values[layout.xyz[1]],
                                            values[layout.xyz[2]]);
                builder.Add(point, layout.intensity >= 0 ? values[layout.intensity] : 0.0);
            }
        }
    }
    return {};
}

}  // namespace

CloudReadResult ReadPly(const std::filesystem::path& path, const ReaderConfig& config) {
    CloudReadResult result;
    std::string text;
    if (!detail::ReadWholeFile(path, text, result.error)) return result;
    PlyHeader header;
    result.error = ParseHeader(path, text, header);
    if (!result.ok()) return result;
    const PlyElement* vertex = nullptr;
    for (const PlyElement& e : header.elements) {
        if (e.name == "vertex") vertex = &e;
    }
    if (vertex == nullptr) {
        result.error = detail::InFile(path, "no 'element vertex' in the header");
        return result;
    }
    VertexLayout layout;
    result.error = FindVertexLayout(path, *vertex, layout);
    if (!result.ok()) return result;
    const bool with_intensity = layout.intensity >= 0;
    detail::CloudBuilder builder(config, result, with_intensity);
    builder.Reserve(vertex->count);
    const std::string_view body = std::string_view(text).substr(header.body_offset);
    result.error = header.format == PlyFormat::kAscii
                       ? ReadAsciiBody(path, body, header, layout, builder)
                       : ReadBinaryBody(path, body, header, layout, builder);
    if (!result.ok()) {
        result.cloud = {};
        return result;
    }
    builder.Finish(with_intensity ? detail::UnsignedMax(vertex->properties[layout.intensity].type)
                                  : 0.0);
    return result;
}

}  // namespace ariadne::io
