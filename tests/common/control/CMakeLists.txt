foreach(src
    indiveri_controller_test.cpp
    global_stability_test.cpp
    velocity_limiter_test.cpp
    robot_simulator_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::control)
endforeach()
