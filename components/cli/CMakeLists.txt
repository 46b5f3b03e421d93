# ariadne: the command line (CLI11). One source file per subcommand; main.cpp registers each.
add_executable(ariadne
  main.cpp
  DriveCommand.cpp
  ChildProcess.cpp
  ExploreCommand.cpp
  RegisterCommand.cpp
  ScanCommand.cpp)
target_include_directories(ariadne PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ariadne PRIVATE ARIADNE_VERSION="${PROJECT_VERSION}")
target_link_libraries(ariadne PRIVATE ariadne::dds ariadne::mission ariadne::world ariadne::laser_sim
  ariadne::registration ariadne::io ariadne::motor_sim ariadne::control nlohmann_json::nlohmann_json
  CLI11::CLI11)
ariadne_set_target_options(ariadne)
install(TARGETS ariadne RUNTIME DESTINATION bin)
