#pragma once

#include <optional>
#include <string>
#include <utility>

namespace ariadne::dds {

/// The outcome of decoding (converting and validating) one received sample: a value, or the
/// reason the sample was rejected. Rejection is data, not an exception: the reader counts it.
template <class T>
struct Decoded {
    std::optional<T> value;
    std::string error;  ///< why the sample was rejected; empty when value holds

    bool ok() const { return value.has_value(); }
    static Decoded Ok(T v) { return Decoded{std::move(v), {}}; }
    static Decoded Error(std::string reason) { return Decoded{std::nullopt, std::move(reason)}; }
};

}  // namespace ariadne::dds
