foreach(src uos_frame_test.cpp ply_reader_test.cpp pcd_reader_test.cpp vtk_reader_test.cpp
            delimited_text_reader_test.cpp uos_reader_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::io)
endforeach()
ariadne_add_gtest(real_scans_io_test.cpp LIBS ariadne::io LABELS realdata TIMEOUT 120)
