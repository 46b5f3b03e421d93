# ariadne-mapper: the offboard PC's component. A thin adapter around mission::Explorer: the DDS
# side (MapperNode), the cycle (MapperMission, as mission::RunSimulatedMission runs it in one
# process) and the outgoing messages (MapperConversions).
# ariadne_mapper_pose_log: what the report needs of the received poses, without DDS entities,
# so tests can drive it directly.
add_library(ariadne_mapper_pose_log STATIC PoseLog.cpp)
target_include_directories(ariadne_mapper_pose_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ariadne_mapper_pose_log PUBLIC ariadne::mission ariadne::conversions)
ariadne_set_target_options(ariadne_mapper_pose_log)

add_executable(ariadne-mapper main.cpp MapperNode.cpp MapperNodeWaits.cpp MapperNodeRequests.cpp
               MapperMission.cpp MapperConversions.cpp)
target_include_directories(ariadne-mapper PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ariadne-mapper PRIVATE ariadne_mapper_pose_log ariadne::mission
                      ariadne::conversions ariadne::dds CLI11::CLI11 spdlog::spdlog)
ariadne_set_target_options(ariadne-mapper)
install(TARGETS ariadne-mapper RUNTIME DESTINATION bin)
