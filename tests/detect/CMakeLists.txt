# The detector on synthetic drawings (no X server needed).
add_executable(vp_detect_tests detector_test.cpp)
target_link_libraries(vp_detect_tests PRIVATE vp_detect_core GTest::gtest GTest::gtest_main)
vp_set_warnings(vp_detect_tests)
gtest_discover_tests(vp_detect_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# The detection pipelines on the generated kit, end to end (renders under xvfb-run; skips without
# an X server unless CI is set).
add_test(NAME detect_kit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kit_test.sh ${PROJECT_BINARY_DIR}/bin
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/kit_test)
set_tests_properties(detect_kit PROPERTIES LABELS "cli;render" SKIP_RETURN_CODE 77 TIMEOUT 600)
