# Benchmarks: Google Benchmark binaries or bench programs that print a table.
# Results with machine and date go to docs/benchmarks.md. Nothing here runs in CTest.
file(GLOB bench_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
list(SORT bench_lists)
foreach(list_file IN LISTS bench_lists)
  get_filename_component(bench_dir ${list_file} DIRECTORY)
  add_subdirectory(${bench_dir})
endforeach()
