# ariadne-sensor: serves scan requests over DDS through a scanner backend chosen by flag.
# ariadne_sensor_backends is DDS-free (the backends and their options), so tests can drive the
# backends without DDS; the executable adds the node (the only DDS-aware code here).
add_library(ariadne_sensor_backends STATIC
  SimBackend.cpp
  ReplayBackend.cpp
  BackendOptions.cpp)
target_include_directories(ariadne_sensor_backends PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ariadne_sensor_backends
  PUBLIC ariadne::laser_sim ariadne::world ariadne::io ariadne::geometry CLI11::CLI11)
ariadne_set_target_options(ariadne_sensor_backends)

add_executable(ariadne-sensor main.cpp SensorNode.cpp)
target_link_libraries(ariadne-sensor PRIVATE ariadne_sensor_backends ariadne::dds
                      ariadne::conversions ariadne::control spdlog::spdlog CLI11::CLI11)
ariadne_set_target_options(ariadne-sensor)
install(TARGETS ariadne-sensor RUNTIME DESTINATION bin)
