# The homography kernels against known warps and their degenerate cases.
add_executable(vp_geom_tests homography_test.cpp quadrant_test.cpp rigid_fit_test.cpp)
target_link_libraries(vp_geom_tests PRIVATE vp_geom_core GTest::gtest GTest::gtest_main)
vp_set_warnings(vp_geom_tests)
gtest_discover_tests(vp_geom_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

vp_test(vp_geom_cli_tests SOURCES cli_test.cpp LABELS cli)
target_link_libraries(vp_geom_cli_tests PRIVATE vp_vision_types)
target_include_directories(vp_geom_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(vp_geom_cli_tests vpipe_cli io edges contour geom)

vp_test(vp_geom_realdata_tests SOURCES realdata_test.cpp LABELS realdata)
target_link_libraries(vp_geom_realdata_tests PRIVATE yaml-cpp vp_vision_types)
target_include_directories(vp_geom_realdata_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(vp_geom_realdata_tests vpipe_cli io geom)
