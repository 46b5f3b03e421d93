foreach(src planning_config_test.cpp edge_grid_test.cpp view_gain_test.cpp candidate_sampler_test.cpp
            view_score_test.cpp router_test.cpp next_best_view_test.cpp plan_io_test.cpp
            approach_view_test.cpp unresolved_targets_test.cpp robot_footprint_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::planning)
endforeach()
