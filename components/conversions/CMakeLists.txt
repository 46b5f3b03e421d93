# ariadne_conversions (alias ariadne::conversions): the only code that knows both the IDL types
# and the common/ types. Incoming samples are validated here (dds::Decoded: value or reason).
add_library(ariadne_conversions STATIC
  conversions/PoseConversions.cpp
  conversions/ScanConversions.cpp
  conversions/MapConversions.cpp
  conversions/MotionConversions.cpp
  conversions/DriveConversions.cpp)
add_library(ariadne::conversions ALIAS ariadne_conversions)
target_include_directories(ariadne_conversions PUBLIC ${PROJECT_SOURCE_DIR}/components/conversions)
target_link_libraries(ariadne_conversions PUBLIC ariadne::idl ariadne::geometry ariadne::control ariadne::dds)
ariadne_set_target_options(ariadne_conversions)
