add_library(ariadne_mapping_test_scene STATIC SyntheticScene.cpp ReferenceUnion.cpp)
target_include_directories(ariadne_mapping_test_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ariadne_mapping_test_scene PUBLIC ariadne::mapping ariadne::geometry
                      PRIVATE PkgConfig::POLYCLIPPING)
ariadne_set_target_options(ariadne_mapping_test_scene)

foreach(src
    slice_test.cpp
    line_detection_test.cpp
    scan_polygon_test.cpp
    stray_returns_test.cpp
    end_extension_test.cpp
    edge_index_test.cpp
    labeled_union_test.cpp
    hole_pieces_test.cpp
    box_clip_test.cpp
    grid_round_test.cpp
    polygon_cleaning_test.cpp
    ring_intersection_test.cpp
    room_mapping_test.cpp
    labeled_map_test.cpp
    geojson_test.cpp
    map_picture_test.cpp
    mapping_config_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::mapping ariadne_mapping_test_scene)
endforeach()
ariadne_add_gtest(realdata_mapping_test.cpp LIBS ariadne::mapping ariadne_mapping_test_scene
                  LABELS realdata)
