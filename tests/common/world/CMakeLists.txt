file(GLOB world_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(SORT world_tests)
foreach(src IN LISTS world_tests)
  get_filename_component(name ${src} NAME)
  # OpenCV only to write test images, Clipper to erode free space.
  ariadne_add_gtest(${name} LIBS ariadne::world ${OpenCV_LIBS} PkgConfig::POLYCLIPPING)
endforeach()
