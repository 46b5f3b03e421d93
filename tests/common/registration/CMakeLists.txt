# Synthetic scenes shared by the registration tests (and compiled into bench/registration).
add_library(ariadne_registration_testing STATIC SyntheticScene.cpp)
target_include_directories(ariadne_registration_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ariadne_registration_testing PUBLIC ariadne::geometry)
ariadne_set_target_options(ariadne_registration_testing)

foreach(src preprocessing_test.cpp icp_steps_test.cpp icp_test.cpp icp_accuracy_test.cpp
            voxel_hash_map_test.cpp pose_graph_test.cpp scan_registrar_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::registration ariadne_registration_testing)
endforeach()
