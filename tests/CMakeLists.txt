# Test suite. Labels: unit (pure, in-process), loopback (several processes over DDS on this machine),
# realdata (reads ../shared/data; skips where it is absent), netns (several network namespaces; root).
include(GoogleTest)

# ariadne_add_gtest(<source.cpp> LIBS ... [LABELS ...] [TIMEOUT s])
# One executable per test file, its tests discovered into CTest with the given labels (default unit).
function(ariadne_add_gtest source)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LIBS;LABELS" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  get_filename_component(dir ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(target test_${dir}_${name})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} ariadne_test_support GTest::gtest GTest::gmock GTest::gtest_main)
  ariadne_set_target_options(${target})
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  gtest_discover_tests(${target}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(support)
add_subdirectory(dependency_rule)
file(GLOB_RECURSE test_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*/CMakeLists.txt
     ${CMAKE_CURRENT_SOURCE_DIR}/components/*/CMakeLists.txt
     ${CMAKE_CURRENT_SOURCE_DIR}/integration/CMakeLists.txt)
list(SORT test_lists)
foreach(list_file IN LISTS test_lists)
  get_filename_component(test_dir ${list_file} DIRECTORY)
  add_subdirectory(${test_dir})
endforeach()
