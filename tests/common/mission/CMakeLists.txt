foreach(src object_map_test.cpp convex_region_test.cpp mission_record_test.cpp explorer_test.cpp back_off_test.cpp return_obstacles_test.cpp route_cut_test.cpp standing_region_test.cpp mapped_structure_test.cpp mission_config_test.cpp maneuver_check_test.cpp seen_free_space_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::mission)
endforeach()
# A whole mission on the small world (scanner simulation, drive simulation, the Explorer).
ariadne_add_gtest(simulated_mission_test.cpp LIBS ariadne::mission LABELS unit mission TIMEOUT 300)
