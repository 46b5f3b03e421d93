# ariadne: the command line (CLI11). One source file per subcommand; main.cpp registers each.
add_executable(ariadne
  main.cpp
  ChildProcess.cpp
  DriveCommand.cpp
  EvaluateCommand.cpp
  ExploreCommand.cpp
  FinalizeRun.cpp
  PlanCommand.cpp
  RegisterCommand.cpp
  ScanCommand.cpp
  SegmentCommand.cpp)
target_include_directories(ariadne PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ariadne PRIVATE ARIADNE_VERSION="${PROJECT_VERSION}")
target_link_libraries(ariadne PRIVATE ariadne::dds ariadne::evaluation ariadne::mission ariadne::world
  ariadne::laser_sim ariadne::scan_processing ariadne::planning ariadne::control ariadne::mapping
  ariadne::registration ariadne::io ariadne::motor_sim nlohmann_json::nlohmann_json CLI11::CLI11)
ariadne_set_target_options(ariadne)
install(TARGETS ariadne RUNTIME DESTINATION bin)
