# ariadne_motor_sim: the simulated drive's setup shared by ariadne-motor and `ariadne drive`
# (pose arguments, a world's collision checker as the control module's CollisionQuery, the sim
# and ideal backends). No DDS.
add_library(ariadne_motor_sim STATIC SimSetup.cpp)
add_library(ariadne::motor_sim ALIAS ariadne_motor_sim)
target_include_directories(ariadne_motor_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ariadne_motor_sim PUBLIC ariadne::control ariadne::world CLI11::CLI11)
ariadne_set_target_options(ariadne_motor_sim)

# ariadne-motor: the component (PC-104).
add_executable(ariadne-motor main.cpp MotorNode.cpp)
target_link_libraries(ariadne-motor PRIVATE ariadne_motor_sim ariadne::conversions ariadne::dds
                      CLI11::CLI11 spdlog::spdlog)
ariadne_set_target_options(ariadne-motor)
install(TARGETS ariadne-motor RUNTIME DESTINATION bin)
