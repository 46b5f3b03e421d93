# ariadne-dds-probe: checked DDS traffic for the loopback tests and the DDS benchmark.
add_executable(ariadne-dds-probe main.cpp ProbeRoles.cpp ProbeData.cpp)
target_link_libraries(ariadne-dds-probe PRIVATE ariadne::dds ariadne::conversions CLI11::CLI11 spdlog::spdlog)
ariadne_set_target_options(ariadne-dds-probe)
install(TARGETS ariadne-dds-probe RUNTIME DESTINATION bin)
