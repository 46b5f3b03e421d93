ariadne_add_gtest(cli_test.cpp LIBS ariadne_process_harness nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(test_cli_cli_test ariadne)
target_compile_definitions(test_cli_cli_test PRIVATE ARIADNE_TEST_VERSION="${PROJECT_VERSION}")
ariadne_add_gtest(scan_command_test.cpp LIBS ariadne_process_harness ariadne::io ariadne::geometry
                  ${OpenCV_LIBS} LABELS unit TIMEOUT 180)
add_dependencies(test_cli_scan_command_test ariadne)
ariadne_add_gtest(plan_command_test.cpp LIBS ariadne_process_harness ariadne::mapping
                  ariadne::planning ${OpenCV_LIBS} LABELS unit TIMEOUT 120)
add_dependencies(test_cli_plan_command_test ariadne)
# ariadne explore --inprocess of small_room, then ariadne evaluate on its folder.
ariadne_add_gtest(evaluate_command_test.cpp LIBS ariadne_process_harness nlohmann_json::nlohmann_json
                  LABELS unit TIMEOUT 400)
add_dependencies(test_cli_evaluate_command_test ariadne)
ariadne_add_gtest(segment_command_test.cpp LIBS ariadne_process_harness ariadne::geometry
                  nlohmann_json::nlohmann_json ${OpenCV_LIBS} LABELS unit TIMEOUT 180)
add_dependencies(test_cli_segment_command_test ariadne)
