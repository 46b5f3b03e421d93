# The scenes come from the test fixtures (analytic ray caster), built only with the tests.
if(TARGET ariadne_scan_processing_fixtures AND TARGET ariadne_scan_processing_sim_fixtures)
  add_executable(bench_scan_processing scan_processing_bench.cpp)
  target_link_libraries(bench_scan_processing PRIVATE ariadne_scan_processing_fixtures
    ariadne_scan_processing_sim_fixtures benchmark::benchmark)
  ariadne_set_target_options(bench_scan_processing)
endif()
