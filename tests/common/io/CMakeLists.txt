foreach(src uos_frame_test.cpp ply_reader_test.cpp pcd_reader_test.cpp vtk_reader_test.cpp
            delimited_text_reader_test.cpp uos_reader_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::io)
endforeach()
ariadne_add_gtest(real_scans_io_test.cpp LIBS ariadne::io LABELS realdata TIMEOUT 120)
foreach(src ply_writer_test.cpp uos_writer_test.cpp uos_directory_test.cpp recorded_scan_test.cpp
            scan_grid_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::io)
endforeach()
ariadne_add_gtest(scan_images_test.cpp LIBS ariadne::io ${OpenCV_LIBS})
ariadne_add_gtest(recorded_scan_real_test.cpp LIBS ariadne::io LABELS realdata TIMEOUT 120)
