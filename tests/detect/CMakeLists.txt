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
