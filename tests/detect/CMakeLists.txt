# The detector on synthetic drawings (no X server needed).
add_executable(vp_detect_tests detector_test.cpp)
target_link_libraries(vp_detect_tests PRIVATE vp_detect_core GTest::gtest GTest::gtest_main)
vp_set_warnings(vp_detect_tests)
gtest_discover_tests(vp_detect_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# The detection pipelines on the generated kit, end to end (renders under xvfb-run; skips without
# an X server unless CI is set).
# One X server for the whole script (each xvfb-run of its own can fail cleaning up after another).
vp_display_test(detect_kit FIRST_SERVER 220 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kit_test.sh ${PROJECT_BINARY_DIR}/bin
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/kit_test)
set_tests_properties(detect_kit PROPERTIES LABELS "cli;render" SKIP_RETURN_CODE 77 TIMEOUT 600)

# The STEFAN chair's parts matched to its manual's drawings (real data; renders, so under one
# xvfb-run like detect_kit). VP_STEFAN_FLOOR: query sets right (of 12), one under the 7 measured when
# it was written (llvmpipe may raster a pixel differently on another CPU).
vp_test_executable(vp_detect_realdata_tests SOURCES stefan_test.cpp)
target_compile_definitions(vp_detect_realdata_tests PRIVATE VP_STEFAN_FLOOR=6)  # measured: 7
add_dependencies(vp_detect_realdata_tests vpipe_cli io image edges contour render detect)
vp_display_test(vp_detect_realdata_tests FIRST_SERVER 320 COMMAND $<TARGET_FILE:vp_detect_realdata_tests>)
set_tests_properties(vp_detect_realdata_tests PROPERTIES LABELS "realdata;render" TIMEOUT 600)
