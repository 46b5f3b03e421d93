foreach(src
    indiveri_controller_test.cpp
    global_stability_test.cpp
    velocity_limiter_test.cpp
    robot_simulator_test.cpp
    motion_executor_test.cpp
    map_odom_correction_test.cpp
    sim_pacer_test.cpp
    collision_scene_test.cpp
    rollout_test.cpp
    maneuver_test.cpp
    simulate_drive_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::control)
endforeach()
