# Integration tests: real executables as separate processes on this machine (label loopback).

# The process harness (support/): real executables as separate processes, captured output,
# waits with timeouts, guaranteed teardown, a unique DDS domain per test. Declared here, not in
# support/CMakeLists.txt, because tests/CMakeLists.txt globs the CMakeLists below this folder.
add_library(ariadne_process_harness STATIC support/Process.cpp support/Netns.cpp)
target_include_directories(ariadne_process_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ariadne_process_harness PUBLIC ariadne_test_support GTest::gtest
                      PRIVATE ariadne::dds)
ariadne_set_target_options(ariadne_process_harness)

foreach(src dds_loopback_test.cpp dds_bad_input_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne_process_harness LABELS loopback TIMEOUT 90)
  get_filename_component(name ${src} NAME_WE)
  add_dependencies(test_integration_${name} ariadne-dds-probe)
endforeach()

# The harness's own tests (in-process, fast).
ariadne_add_gtest(process_harness_test.cpp LIBS ariadne_process_harness LABELS unit)

# ariadne-sensor: the real executable against a test-side participant (motor + mapper).
ariadne_add_gtest(sensor_loopback_test.cpp LIBS ariadne_process_harness ariadne::dds
                  ariadne::conversions ariadne::laser_sim ariadne::world LABELS loopback TIMEOUT 240)
ariadne_add_gtest(sensor_replay_test.cpp LIBS ariadne_process_harness ariadne::dds
                  ariadne::conversions ariadne::io LABELS "loopback;realdata" TIMEOUT 180)
ariadne_add_gtest(sensor_bad_input_test.cpp LIBS ariadne_process_harness LABELS unit TIMEOUT 120)
add_dependencies(test_integration_sensor_loopback_test ariadne-sensor ariadne)
add_dependencies(test_integration_sensor_replay_test ariadne-sensor)
add_dependencies(test_integration_sensor_bad_input_test ariadne-sensor)

# The motor's loopback tests: the real ariadne-motor, a goal writer they can kill -9, and the test
# process itself as observer (odometry, status, ground truth) and as writer of goals, stops and
# corrections.
add_executable(ariadne-test-goal-writer helpers/goal_writer.cpp)
target_link_libraries(ariadne-test-goal-writer PRIVATE ariadne::dds ariadne::conversions
                      ariadne::motor_sim CLI11::CLI11)
ariadne_set_target_options(ariadne-test-goal-writer)
set_target_properties(ariadne-test-goal-writer PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/tests)
ariadne_add_gtest(motor_loopback_test.cpp
                  LIBS ariadne_process_harness ariadne::dds ariadne::conversions
                  LABELS loopback TIMEOUT 60)
add_dependencies(test_integration_motor_loopback_test ariadne-motor ariadne-test-goal-writer)

# Three hosts in network namespaces (support/Netns.hpp), once per discovery mode; root only
# (the tests skip with the reason otherwise). docs/deployment.md.
ariadne_add_gtest(netns_discovery_test.cpp LIBS ariadne_process_harness ariadne::dds
                  ariadne::conversions ariadne::laser_sim ariadne::world LABELS netns TIMEOUT 120)
add_dependencies(test_integration_netns_discovery_test ariadne-sensor ariadne-dds-probe)
# The whole mission across the three namespaces, then `ariadne evaluate` of the run; and the
# same with the offboard link cut for 2 s while the robot drives.
ariadne_add_gtest(netns_exploration_test.cpp LIBS ariadne_process_harness
                  nlohmann_json::nlohmann_json LABELS netns TIMEOUT 300)
add_dependencies(test_integration_netns_exploration_test ariadne-sensor ariadne-motor
                 ariadne-mapper ariadne)
ariadne_add_gtest(netns_harness_test.cpp LIBS ariadne_process_harness LABELS netns TIMEOUT 60)
add_dependencies(test_integration_netns_harness_test ariadne-dds-probe)

# The mission over DDS: ariadne explore (three processes), and sensor/motor killed mid-run.
ariadne_add_gtest(mission_loopback_test.cpp LIBS ariadne_process_harness ariadne::mission
                  nlohmann_json::nlohmann_json LABELS loopback TIMEOUT 240)
add_dependencies(test_integration_mission_loopback_test ariadne ariadne-sensor ariadne-motor
                 ariadne-mapper)
ariadne_add_gtest(mapper_bad_input_test.cpp LIBS ariadne_process_harness
                  nlohmann_json::nlohmann_json LABELS unit TIMEOUT 120)
add_dependencies(test_integration_mapper_bad_input_test ariadne-mapper)

# Component swapping, no rebuild: replay backend -> map-only mapper, the ideal motor; and the
# replay of 3DTK's real recording through the map-only mapper (docs/deployment.md).
ariadne_add_gtest(component_swap_test.cpp LIBS ariadne_process_harness
                  nlohmann_json::nlohmann_json LABELS loopback TIMEOUT 300)
add_dependencies(test_integration_component_swap_test ariadne ariadne-sensor ariadne-motor
                 ariadne-mapper)
ariadne_add_gtest(mapper_realdata_replay_test.cpp LIBS ariadne_process_harness ariadne::io
                  ariadne::geometry nlohmann_json::nlohmann_json LABELS "loopback;realdata"
                  TIMEOUT 180)
add_dependencies(test_integration_mapper_realdata_replay_test ariadne-sensor ariadne-mapper)
