foreach(src deploy_profiles_test.cpp profiles_test.cpp reader_writer_test.cpp shared_memory_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne::dds ariadne::conversions ariadne_process_harness LABELS unit)
endforeach()
