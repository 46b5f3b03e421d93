#include "dds/DdsOptions.hpp"

#include <string>

namespace ariadne::dds {

void AddDdsOptions(CLI::App& app, ParticipantConfig& config) {
    app.add_option("--domain", config.domain_id, "DDS domain id")
        ->envname("ARIADNE_DOMAIN_ID")
        ->check(CLI::Range(0, kMaxDomainId))
        ->capture_default_str()
        ->group("DDS");
    app.add_option("--dds-profile", config.profile,
                   "DDS participant profile of the profiles file (default: shared memory + UDP; "
                   "udp: UDP only)")
        ->envname("ARIADNE_DDS_PROFILE")
        ->capture_default_str()
        ->group("DDS");
    app.add_option("--dds-profiles-file", config.profiles_file,
                   "DDS XML profiles file (default: share/ariadne/dds/ariadne_profiles.xml "
                   "beside bin/)")
        ->envname("ARIADNE_DDS_PROFILES_FILE")
        ->group("DDS");
}

}  // namespace ariadne::dds
