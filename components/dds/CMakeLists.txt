# ariadne_dds (alias ariadne::dds): the DDS layer every component builds on. Participants from the
# XML profiles of deploy/dds/, typed writers and readers, topic names, CLI options for DDS.
add_library(ariadne_dds STATIC
  dds/DdsOptions.cpp
  dds/Endpoints.cpp
  dds/FastDdsLog.cpp
  dds/Participant.cpp
  dds/Profiles.cpp
  dds/ReturnCode.cpp
  dds/Shutdown.cpp
  dds/SharedMemory.cpp)
add_library(ariadne::dds ALIAS ariadne_dds)
target_include_directories(ariadne_dds PUBLIC ${PROJECT_SOURCE_DIR}/components/dds)
target_link_libraries(ariadne_dds
  PUBLIC ariadne::idl fastrtps fastcdr spdlog::spdlog CLI11::CLI11 Threads::Threads
  PRIVATE tinyxml2::tinyxml2)
ariadne_set_target_options(ariadne_dds)

# The profiles travel with the executables: <prefix>/share/ariadne/dds/ beside <prefix>/bin, in
# the build tree as in an installation (Participant finds them relative to the executable).
configure_file(${PROJECT_SOURCE_DIR}/deploy/dds/ariadne_profiles.xml
               ${PROJECT_BINARY_DIR}/share/ariadne/dds/ariadne_profiles.xml COPYONLY)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/dds/ariadne_profiles.xml DESTINATION share/ariadne/dds)
# make-profiles.sh writes the unicast / Discovery Server variants of that file on a robot host
# (docs/deployment.md); it reads the ariadne_profiles.xml beside it.
configure_file(${PROJECT_SOURCE_DIR}/deploy/dds/make-profiles.sh
               ${PROJECT_BINARY_DIR}/share/ariadne/dds/make-profiles.sh COPYONLY)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/dds/make-profiles.sh DESTINATION share/ariadne/dds)

# The hosts' launch scripts and systemd unit templates (deploy/<host>/, docs/deployment.md):
# <prefix>/share/ariadne/ariadne-host.sh and <prefix>/share/ariadne/<host>/.
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/ariadne-host.sh ${PROJECT_SOURCE_DIR}/deploy/install-host.sh
        DESTINATION share/ariadne)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/ariadne.env.example DESTINATION share/ariadne)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/sysctl DESTINATION share/ariadne)
foreach(host robot-pc pc104 offboard)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/${host} DESTINATION share/ariadne
          USE_SOURCE_PERMISSIONS)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/docs/deployment.md DESTINATION share/doc/ariadne OPTIONAL)
