#include "dds/ReturnCode.hpp"

#include <array>
#include <stdexcept>

namespace ariadne::dds {

std::string ReturnCodeName(const ReturnCode& code) {
    static constexpr std::array<const char*, 14> kNames = {"RETCODE_OK",
                                                           "RETCODE_ERROR",
                                                           "RETCODE_UNSUPPORTED",
                                                           "RETCODE_BAD_PARAMETER",
                                                           "RETCODE_PRECONDITION_NOT_MET",
                                                           "RETCODE_OUT_OF_RESOURCES",
                                                           "RETCODE_NOT_ENABLED",
                                                           "RETCODE_IMMUTABLE_POLICY",
                                                           "RETCODE_INCONSISTENT_POLICY",
                                                           "RETCODE_ALREADY_DELETED",
                                                           "RETCODE_TIMEOUT",
                                                           "RETCODE_NO_DATA",
                                                           "RETCODE_ILLEGAL_OPERATION",
                                                           "RETCODE_NOT_ALLOWED_BY_SECURITY"};
    const auto value = code();
    if (value < kNames.size()) return kNames[value];
    return "RETCODE_" + std::to_string(value);
}

void ThrowUnlessOk(const ReturnCode& code, std::string_view what) {
    if (code != ReturnCode::RETCODE_OK) {
        throw std::runtime_error(std::string(what) + ": " + ReturnCodeName(code));
    }
}

}  // namespace ariadne::dds
