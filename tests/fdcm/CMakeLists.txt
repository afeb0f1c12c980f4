# The matcher's kernels against their definitions, its template files, and its real-data parity.
add_executable(vp_fdcm_tests field_test.cpp match_test.cpp suppression_test.cpp template_files_test.cpp)
target_link_libraries(vp_fdcm_tests PRIVATE vp_fdcm_core opencv_imgcodecs GTest::gtest GTest::gtest_main)
vp_set_warnings(vp_fdcm_tests)
gtest_discover_tests(vp_fdcm_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

add_executable(vp_fdcm_realdata_tests realdata_test.cpp)
target_link_libraries(vp_fdcm_realdata_tests PRIVATE vp_fdcm_core vp_edges_core opencv_imgcodecs yaml-cpp GTest::gtest GTest::gtest_main)
target_include_directories(vp_fdcm_realdata_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(vp_fdcm_realdata_tests PRIVATE VP_TEST_DATA_DIR="${VP_DATA_DIR}"
  VP_FDCM_LABELS="${CMAKE_CURRENT_SOURCE_DIR}/data/bottle_boxes.yaml")
vp_set_warnings(vp_fdcm_realdata_tests)
gtest_discover_tests(vp_fdcm_realdata_tests PROPERTIES LABELS realdata DISCOVERY_TIMEOUT 30)

vp_test(vp_fdcm_cli_tests SOURCES cli_test.cpp LABELS cli)
target_include_directories(vp_fdcm_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(vp_fdcm_cli_tests vpipe_cli io edges lines contour fdcm)
