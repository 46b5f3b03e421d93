foreach(src pose_conversions_test.cpp scan_conversions_test.cpp map_conversions_test.cpp
            motion_conversions_test.cpp drive_conversions_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::conversions LABELS unit)
endforeach()
