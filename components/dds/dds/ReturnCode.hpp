#pragma once

#include <fastrtps/types/TypesBase.h>

#include <string>
#include <string_view>

namespace ariadne::dds {

using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

/// The name of a Fast DDS return code, e.g. "RETCODE_TIMEOUT".
std::string ReturnCodeName(const ReturnCode& code);

/// Throws std::runtime_error("<what>: <code name>") unless code is RETCODE_OK.
void ThrowUnlessOk(const ReturnCode& code, std::string_view what);

}  // namespace ariadne::dds
