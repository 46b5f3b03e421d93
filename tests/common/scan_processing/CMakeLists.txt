# Synthetic scenes (analytic ray caster) shared by the scan processing tests and benchmark.
add_library(ariadne_scan_processing_fixtures STATIC SyntheticScene.cpp SceneEvaluation.cpp ThreeDtkScan.cpp)
target_link_libraries(ariadne_scan_processing_fixtures PUBLIC ariadne::scan_processing ariadne_test_support)
ariadne_set_target_options(ariadne_scan_processing_fixtures)

foreach(src
    scan_processing_config_test.cpp slice_line_detector_test.cpp surface_merger_test.cpp
    surface_classifier_test.cpp floor_levelling_test.cpp box_fitting_test.cpp
    point_reduction_test.cpp organise_cloud_test.cpp bad_input_test.cpp export_test.cpp
    segmentation_test.cpp)
  ariadne_add_gtest(${src} LIBS ariadne_scan_processing_fixtures)
endforeach()
# Simulated scans of the shipped worlds (laser_sim, Embree) with exact per-cell ground truth.
add_library(ariadne_scan_processing_sim_fixtures STATIC SimulatedWorldEvaluation.cpp)
target_link_libraries(ariadne_scan_processing_sim_fixtures
  PUBLIC ariadne::scan_processing ariadne::laser_sim ariadne::world ariadne_test_support)
ariadne_set_target_options(ariadne_scan_processing_sim_fixtures)
ariadne_add_gtest(simulated_worlds_test.cpp LIBS ariadne_scan_processing_sim_fixtures)
ariadne_add_gtest(realdata_test.cpp LIBS ariadne_scan_processing_fixtures LABELS realdata)
