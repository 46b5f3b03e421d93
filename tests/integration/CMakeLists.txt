# Integration tests: real executables as separate processes on this machine (label loopback).

# The process harness (support/): real executables as separate processes, captured output,
# waits with timeouts, guaranteed teardown, a unique DDS domain per test. Declared here, not in
# support/CMakeLists.txt, because tests/CMakeLists.txt globs the CMakeLists below this folder.
add_library(ariadne_process_harness STATIC support/Process.cpp)
target_include_directories(ariadne_process_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ariadne_process_harness PUBLIC ariadne_test_support GTest::gtest
                      PRIVATE ariadne::dds)
ariadne_set_target_options(ariadne_process_harness)

foreach(src dds_loopback_test.cpp dds_bad_input_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne_process_harness LABELS loopback TIMEOUT 90)
  get_filename_component(name ${src} NAME_WE)
  add_dependencies(test_integration_${name} ariadne-dds-probe)
endforeach()
