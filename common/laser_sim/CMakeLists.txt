ariadne_add_library(laser_sim
  SOURCES
    ParallelFor.cpp
    CounterNoise.cpp
    RayCaster.cpp
    LaserSimConfig.cpp
    LaserSimConfigLoader.cpp
    LaserSimulator.cpp
  DEPS
    ariadne::world
    ariadne::geometry
    Eigen3::Eigen
  PRIVATE_DEPS
    embree
    Threads::Threads
)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/config/scanner.yaml DESTINATION share/ariadne/config)
