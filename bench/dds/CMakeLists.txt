# DDS benchmarks (not in CTest; results in docs/benchmarks.md, "## DDS transport"):
#   bench_dds_scan_codec   in-process: conversion and CDR (de)serialisation of scans
#   bench_dds_transport    two processes (ariadne-dds-probe): latency and throughput of scans and
#                          odometry over SHM and UDP-only, RELIABLE, counting losses
add_executable(bench_dds_scan_codec scan_codec_bench.cpp)
target_link_libraries(bench_dds_scan_codec PRIVATE ariadne::conversions ariadne::dds benchmark::benchmark)
ariadne_set_target_options(bench_dds_scan_codec)

# Reuses the process harness of the loopback tests (tests/integration/support).
if(TARGET ariadne_process_harness)
  add_executable(bench_dds_transport transport_bench.cpp)
  target_link_libraries(bench_dds_transport PRIVATE ariadne_process_harness)
  ariadne_set_target_options(bench_dds_transport)
  add_dependencies(bench_dds_transport ariadne-dds-probe)
else()
  message(STATUS "bench_dds_transport needs ARIADNE_BUILD_TESTS=ON (process harness): skipped")
endif()
