# Synthetic scenes shared by the registration tests (and compiled into bench/registration).
add_library(ariadne_registration_testing STATIC SyntheticScene.cpp)
target_include_directories(ariadne_registration_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ariadne_registration_testing PUBLIC ariadne::geometry)
ariadne_set_target_options(ariadne_registration_testing)

foreach(src preprocessing_test.cpp icp_steps_test.cpp icp_test.cpp icp_accuracy_test.cpp facing_test.cpp
            voxel_hash_map_test.cpp pose_graph_test.cpp scan_registrar_test.cpp free_space_test.cpp
            pose_recovery_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::registration ariadne_registration_testing)
endforeach()
ariadne_add_gtest(real_scans_registration_test.cpp LIBS ariadne::registration ariadne::io LABELS realdata TIMEOUT 120)
# components/cli/RegisterCommand.cpp has no target of its own yet (the CLI is wired by the lead):
# compile it into its test so that it builds and works.
ariadne_add_gtest(register_command_test.cpp
  LIBS ariadne::registration ariadne::io ariadne_registration_testing CLI11::CLI11 nlohmann_json::nlohmann_json)
target_sources(test_registration_register_command_test PRIVATE ${PROJECT_SOURCE_DIR}/components/cli/RegisterCommand.cpp)
target_include_directories(test_registration_register_command_test PRIVATE ${PROJECT_SOURCE_DIR}/components/cli)
