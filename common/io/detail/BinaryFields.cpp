#include "io/detail/BinaryFields.hpp"

#include <algorithm>
#include <array>

namespace ariadne::io::detail {

std::size_t ScalarSize(ScalarType type) {
    switch (type) {
        case ScalarType::kInt8:
        case ScalarType::kUInt8:
            return 1;
        case ScalarType::kInt16:
        case ScalarType::kUInt16:
            return 2;
        case ScalarType::kInt32:
        case ScalarType::kUInt32:
        case ScalarType::kFloat32:
            return 4;
        case ScalarType::kFloat64:
            return 8;
    }
    return 0;
}

double UnsignedMax(ScalarType type) {
    switch (type) {
        case ScalarType::kUInt8:
            return 255.0;
        case ScalarType::kUInt16:
            return 65535.0;
        default:
            return 0.0;
    }
}

std::optional<ScalarType> PlyScalarType(std::string_view name) {
    if (name == "char" || name == "int8") return ScalarType::kInt8;
    if (name == "uchar" || name == "uint8") return ScalarType::kUInt8;
    if (name == "short" || name == "int16") return ScalarType::kInt16;
    if (name == "ushort" || name == "uint16") return ScalarType::kUInt16;
    if (name == "int" || name == "int32") return ScalarType::kInt32;
    if (name == "uint" || name == "uint32") return ScalarType::kUInt32;
    if (name == "float" || name == "float32") return ScalarType::kFloat32;
    if (name == "double" || name == "float64") return ScalarType::kFloat64;
    return std::nullopt;
}

std::optional<ScalarType> PcdScalarType(char type, std::size_t size) {
    if (type == 'F' && size == 4) return ScalarType::kFloat32;
    if (type == 'F' && size == 8) return ScalarType::kFloat64;
    if (type == 'I' && size == 1) return ScalarType::kInt8;
    if (type == 'I' && size == 2) return ScalarType::kInt16;
    if (type == 'I' && size == 4) return ScalarType::kInt32;
    if (type == 'U' && size == 1) return ScalarType::kUInt8;
    if (type == 'U' && size == 2) return ScalarType::kUInt16;
    if (type == 'U' && size == 4) return ScalarType::kUInt32;
    return std::nullopt;
}

namespace {

template <typename T>
T Load(const unsigned char* data, bool swap) {
    std::array<unsigned char, sizeof(T)> bytes;
    std::memcpy(bytes.data(), data, sizeof(T));
    if (swap) std::reverse(bytes.begin(), bytes.end());
    T value;
    std::memcpy(&value, bytes.data(), sizeof(T));
    return value;
}

}  // namespace

double DecodeScalar(const unsigned char* data, ScalarType type, bool big_endian) {
    const bool swap = big_endian != (std::endian::native == std::endian::big);
    switch (type) {
        case ScalarType::kInt8:
            return static_cast<double>(Load<std::int8_t>(data, false));
        case ScalarType::kUInt8:
            return static_cast<double>(Load<std::uint8_t>(data, false));
        case ScalarType::kInt16:
            return static_cast<double>(Load<std::int16_t>(data, swap));
        case ScalarType::kUInt16:
            return static_cast<double>(Load<std::uint16_t>(data, swap));
        case ScalarType::kInt32:
            return static_cast<double>(Load<std::int32_t>(data, swap));
        case ScalarType::kUInt32:
            return static_cast<double>(Load<std::uint32_t>(data, swap));
        case ScalarType::kFloat32:
            return static_cast<double>(Load<float>(data, swap));
        case ScalarType::kFloat64:
            return Load<double>(data, swap);
    }
    return 0.0;
}

}  // namespace ariadne::io::detail
