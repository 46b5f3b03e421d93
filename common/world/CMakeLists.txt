ariadne_add_library(world
  SOURCES
    World.cpp
    YamlReader.cpp
    Solids.cpp
    Tessellation.cpp
    WallGeometry.cpp
    OccupancyGeometry.cpp
    WorldBuilder.cpp
    CollisionChecker.cpp
    MeshImport.cpp
    OccupancyImage.cpp
    ShapeParsers.cpp
    ObjectParsers.cpp
    WorldLoader.cpp
    FreeSpace.cpp
    FreeSpaceRaster.cpp
    SurfaceSampling.cpp
    WorldLookup.cpp
  DEPS
    ariadne::geometry
    Eigen3::Eigen
    yaml-cpp
  PRIVATE_DEPS
    assimp::assimp
    ${OpenCV_LIBS}
    PkgConfig::POLYCLIPPING
)
# Where FindWorld() looks for worlds by name in a build tree (after $ARIADNE_WORLDS_DIR).
set_source_files_properties(WorldLookup.cpp PROPERTIES
  COMPILE_DEFINITIONS "ARIADNE_WORLDS_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}/deploy/worlds\"")
# Installed beside the programs: FindWorld() also looks in <bin>/../share/ariadne/worlds.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/worlds/ DESTINATION share/ariadne/worlds
        PATTERN "*.py" EXCLUDE)
