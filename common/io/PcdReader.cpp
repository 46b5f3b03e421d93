#include "io/PcdReader.hpp"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "io/detail/BinaryFields.hpp"
#include "io/detail/Lzf.hpp"
#include "io/detail/TextParsing.hpp"

namespace ariadne::io {
namespace {

using detail::ScalarType;

struct PcdField {
    std::string name;
    std::size_t size = 4;
    char type = 'F';
    std::size_t count = 1;
    ScalarType scalar = ScalarType::kFloat32;
    std::size_t offset = 0;  // byte offset within a point (binary) or first token index (ascii)
};

enum class PcdData { kAscii, kBinary, kBinaryCompressed };

struct PcdHeader {
    std::vector<PcdField> fields;
    std::size_t points = 0;
    std::size_t width = 0;
    std::size_t height = 1;
    bool have_points = false;
    PcdData data = PcdData::kAscii;
    std::size_t body_offset = 0;
    std::size_t body_first_line = 0;
    std::size_t point_size = 0;  // bytes
    std::size_t point_tokens = 0;
    int xyz[3] = {-1, -1, -1};
    int intensity = -1;
};

std::string SetFieldColumn(const std::filesystem::path& path, std::size_t line, PcdHeader& h,
                           const std::vector<std::string_view>& tok, const char* key) {
    if (tok.size() - 1 != h.fields.size()) {
        return detail::AtLine(path, line,
                              std::string(key) + " has " + std::to_string(tok.size() - 1) +
                                  " entries for " + std::to_string(h.fields.size()) + " FIELDS");
    }
    for (std::size_t i = 0; i < h.fields.size(); ++i) {
        PcdField& f = h.fields[i];
        const std::string_view t = tok[i + 1];
        if (std::strcmp(key, "TYPE") == 0) {
            if (t.size() != 1) return detail::AtLine(path, line, "TYPE entries must be I, U or F");
            f.type = t[0];
        } else if (!detail::ParseSize(t, std::strcmp(key, "SIZE") == 0 ? f.size : f.count)) {
            return detail::AtLine(
                path, line, std::string(key) + " entry '" + std::string(t) + "' is not a count");
        }
    }
    return {};
}

std::string ParseHeaderLine(const std::filesystem::path& path, std::size_t n,
                            const std::vector<std::string_view>& tok, PcdHeader& h, bool& done) {
    const std::string key = detail::ToLower(tok[0]);
    if (key == "version" || key == "viewpoint") return {};
    if (key == "fields") {
        for (std::size_t i = 1; i < tok.size(); ++i) h.fields.push_back({std::string(tok[i])});
        return {};
    }
    if (key == "size") return SetFieldColumn(path, n, h, tok, "SIZE");
    if (key == "type") return SetFieldColumn(path, n, h, tok, "TYPE");
    if (key == "count") return SetFieldColumn(path, n, h, tok, "COUNT");
    std::size_t value = 0;
    if ((key == "width" || key == "height" || key == "points") &&
        (tok.size() != 2 || !detail::ParseSize(tok[1], value))) {
        return detail::AtLine(path, n, "expected '" + std::string(tok[0]) + " <count>'");
    }
    if (key == "width")
        h.width = value;
    else if (key == "height")
        h.height = value;
    else if (key == "points") {
        h.points = value;
        h.have_points = true;
    } else if (key == "data") {
        const std::string kind = tok.size() == 2 ? detail::ToLower(tok[1]) : "";
        if (kind == "ascii")
            h.data = PcdData::kAscii;
        else if (kind == "binary")
            h.data = PcdData::kBinary;
        else if (kind == "binary_compressed")
            h.data = PcdData::kBinaryCompressed;
        else
            return detail::AtLine(path, n, "expected 'DATA ascii|binary|binary_compressed'");
        done = true;
    } else {
        return detail::AtLine(path, n, "unexpected header keyword '" + std::string(tok[0]) + "'");
    }
    return {};
}

std::string FinishHeader(const std::filesystem::path& path, PcdHeader& h) {
    if (h.fields.empty()) return detail::InFile(path, "header has no FIELDS line");
    if (!h.have_points) h.points = h.width * h.height;
    for (std::size_t i = 0; i < h.fields.size(); ++i) {
        PcdField& f = h.fields[i];
        const auto scalar = detail::PcdScalarType(f.type, f.size);
        if (!scalar) {
            return detail::InFile(path, "field '" + f.name + "' has unsupported TYPE " + f.type +
                                            " with SIZE " + std::to_string(f.size));
        }
        f.scalar = *scalar;
        f.offset = h.data == PcdData::kAscii ? h.point_tokens : h.point_size;
        h.point_size += f.size * f.count;
        h.point_tokens += f.count;
        const std::string lower = detail::ToLower(f.name);
        const int idx = static_cast<int>(i);
        if (lower == "x" && f.count == 1) h.xyz[0] = idx;
        if (lower == "y" && f.count == 1) h.xyz[1] = idx;
        if (lower == "z" && f.count == 1) h.xyz[2] = idx;
        if ((lower == "intensity" || lower == "reflectance" || lower == "i") && f.count == 1)
            h.intensity = idx;
    }
    for (int a = 0; a < 3; ++a) {
        if (h.xyz[a] < 0)
            return detail::InFile(path,
                                  std::string("no scalar field '") + "xyz"[a] + "' in FIELDS");
    }
    return {};
}

std::string ParseHeader(const std::filesystem::path& path, std::string_view text, PcdHeader& h) {
    detail::LineReader lines(text);
    std::string_view line;
    std::vector<std::string_view> tok;
    bool done = false;
    while (!done && lines.Next(line)) {
        const std::string_view t = detail::Trim(line);
        if (t.empty() || t.front() == '#') continue;
        detail::SplitTokens(t, 0, tok);
        std::string error = ParseHeaderLine(path, lines.LineNumber(), tok, h, done);
        if (!error.empty()) return error;
    }
    if (!done) return detail::InFile(path, "header has no DATA line");
    h.body_offset = lines.Offset();
    h.body_first_line = lines.LineNumber() + 1;
    return FinishHeader(path, h);
}

std::string ReadAscii(const std::filesystem::path& path, std::string_view body, const PcdHeader& h,
                      detail::CloudBuilder& builder) {
    detail::LineReader lines(body);
    std::string_view line;
    std::vector<std::string_view> tok;
    std::size_t read = 0;
    while (read < h.points && lines.Next(line)) {
        if (detail::Trim(line).empty()) continue;
        const std::size_t n = h.body_first_line + lines.LineNumber() - 1;
        detail::SplitTokens(line, 0, tok);
        if (tok.size() != h.point_tokens) {
            return detail::AtLine(path, n,
                                  "expected " + std::to_string(h.point_tokens) +
                                      " numbers, found " + std::to_string(tok.size()));
        }
        double v[4] = {0, 0, 0, 0};
        const int want[4] = {h.xyz[0], h.xyz[1], h.xyz[2], h.intensity};
        for (int k = 0; k < 4; ++k) {
            if (want[k] < 0) continue;
            const std::string_view s = tok[h.fields[want[k]].offset];
            if (!detail::ParseDouble(s, v[k])) {
                return detail::AtLine(
                    path, n,
                    detail::Quoted(s) + " is not a number (field " + h.fields[want[k]].name + ")");
            }
        }
        builder.Add({v[0], v[1], v[2]}, v[3]);
        ++read;
    }
    if (read < h.points) {
        return detail::InFile(path, "file ends after " + std::to_string(read) + " of " +
                                        std::to_string(h.points) + " points");
    }
    return {};
}

/// Binary layouts: AoS (binary: point after point) or SoA (binary_compressed: field after field).
void ReadBinaryPoints(const unsigned char* data, const PcdHeader& h, bool soa,
                      detail::CloudBuilder& builder) {
    const int want[4] = {h.xyz[0], h.xyz[1], h.xyz[2], h.intensity};
    for (std::size_t p = 0; p < h.points; ++p) {
        double v[4] = {0, 0, 0, 0};
        for (int k = 0; k < 4; ++k) {
            if (want[k] < 0) continue;
            const PcdField& f = h.fields[want[k]];
            const std::size_t at =
                soa ? f.offset * h.points + p * f.size : p * h.point_size + f.offset;
            v[k] = detail::DecodeScalar(data + at, f.scalar, false);
        }
        builder.Add({v[0], v[1], v[2]}, v[3]);
    }
}

std::string ReadBinary(const std::filesystem::path& path, std::string_view body, const PcdHeader& h,
                       detail::CloudBuilder& builder) {
    const std::size_t needed = h.points * h.point_size;
    if (h.data == PcdData::kBinary) {
        if (body.size() < needed) {
            return detail::InFile(path, "binary data truncated: " + std::to_string(h.points) +
                                            " points of " + std::to_string(h.point_size) +
                                            " bytes need " + std::to_string(needed) +
                                            " bytes, found " + std::to_string(body.size()));
        }
        ReadBinaryPoints(reinterpret_cast<const unsigned char*>(body.data()), h, false, builder);
        return {};
    }
    std::uint32_t sizes[2] = {0, 0};
    if (body.size() < 8) return detail::InFile(path, "binary_compressed data has no size header");
    std::memcpy(sizes, body.data(), 8);
    if (sizes[1] != needed || body.size() < 8 + static_cast<std::size_t>(sizes[0])) {
        return detail::InFile(path, "binary_compressed sizes do not match the header (" +
                                        std::to_string(sizes[0]) + " compressed, " +
                                        std::to_string(sizes[1]) + " uncompressed, expected " +
                                        std::to_string(needed) + ")");
    }
    std::vector<unsigned char> raw;
    if (!detail::LzfDecompress(body.substr(8, sizes[0]), needed, raw)) {
        return detail::InFile(path, "binary_compressed data is corrupt (LZF)");
    }
    ReadBinaryPoints(raw.data(), h, true, builder);
    return {};
}

}  // namespace

CloudReadResult ReadPcd(const std::filesystem::path& path, const ReaderConfig& config) {
    CloudReadResult result;
    std::string text;
    if (!detail::ReadWholeFile(path, text, result.error)) return result;
    PcdHeader h;
    result.error = ParseHeader(path, text, h);
    if (!result.ok()) return result;
    const bool with_intensity = h.intensity >= 0;
    detail::CloudBuilder builder(config, result, with_intensity);
    builder.Reserve(h.points);
    const std::string_view body = std::string_view(text).substr(h.body_offset);
    result.error = h.data == PcdData::kAscii ? ReadAscii(path, body, h, builder)
                                             : ReadBinary(path, body, h, builder);
    if (!result.ok()) {
        result.cloud = {};
        return result;
    }
    builder.Finish(with_intensity ? detail::UnsignedMax(h.fields[h.intensity].scalar) : 0.0);
    return result;
}

}  // namespace ariadne::io
