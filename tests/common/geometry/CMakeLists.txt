foreach(src angles_test.cpp pose2_test.cpp oriented_box_test.cpp polygon2_test.cpp convex_hull_test.cpp scan3d_test.cpp
    point_moments_test.cpp principal_axes_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::geometry)
endforeach()
