#pragma once

#include <string>
#include <vector>

#include "support/Process.hpp"
#include "support/TestPaths.hpp"

namespace ariadne::test {

/// Starts ariadne-dds-probe with `args` on the lease's domain, logging into `log_dir`.
inline ProcessSpec ProbeSpec(const std::string& name, std::vector<std::string> args,
                             const DomainLease& domain, const std::filesystem::path& log_dir) {
    args.push_back("--domain");
    args.push_back(std::to_string(domain.id()));
    return ProcessSpec{
        name, BinaryDir() / "bin" / "ariadne-dds-probe", std::move(args), {}, log_dir};
}

}  // namespace ariadne::test
