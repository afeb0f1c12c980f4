# The detector on synthetic drawings (no X server needed).
add_executable(vp_detect_tests detector_test.cpp)
target_link_libraries(vp_detect_tests PRIVATE vp_detect_core GTest::gtest GTest::gtest_main)
vp_set_warnings(vp_detect_tests)
gtest_discover_tests(vp_detect_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# The detection pipelines on the generated kit, end to end (renders under xvfb-run; skips without
# an X server unless CI is set).
# One X server for the whole script (each xvfb-run of its own can fail cleaning up after another),
# from server number 220 on so as not to race the render tests for one.
find_program(VP_XVFB_RUN xvfb-run)
set(VP_KIT_TEST bash ${CMAKE_CURRENT_SOURCE_DIR}/kit_test.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/kit_test)
if(VP_XVFB_RUN)
  add_test(NAME detect_kit COMMAND ${VP_XVFB_RUN} -a -n 220 ${VP_KIT_TEST})
else()
  add_test(NAME detect_kit COMMAND ${VP_KIT_TEST})
endif()
set_tests_properties(detect_kit PROPERTIES LABELS "cli;render" SKIP_RETURN_CODE 77 TIMEOUT 600)

# The STEFAN chair's parts matched to its manual's drawings (real data; renders, so under one
# xvfb-run like detect_kit). VP_STEFAN_FLOOR: query sets right (of 12), one under the 7 measured when
# it was written (llvmpipe may raster a pixel differently on another CPU).
vp_test_executable(vp_detect_realdata_tests SOURCES stefan_test.cpp)
target_compile_definitions(vp_detect_realdata_tests PRIVATE VP_STEFAN_FLOOR=6)  # measured: 7
add_dependencies(vp_detect_realdata_tests vpipe_cli io image edges contour render detect)
if(VP_XVFB_RUN)
  add_test(NAME vp_detect_realdata_tests COMMAND ${VP_XVFB_RUN} -a -n 320 $<TARGET_FILE:vp_detect_realdata_tests>)
else()
  add_test(NAME vp_detect_realdata_tests COMMAND vp_detect_realdata_tests)
endif()
set_tests_properties(vp_detect_realdata_tests PROPERTIES LABELS "realdata;render" TIMEOUT 600)
