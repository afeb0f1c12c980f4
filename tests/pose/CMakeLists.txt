# Viewpoint pose on LM-O's photos (real data; renders, so under one xvfb-run).
vp_test_executable(vp_pose_realdata_tests SOURCES lmo_test.cpp)
target_link_libraries(vp_pose_realdata_tests PRIVATE vp_pose_core vp_render_core vp_edges_core)
target_include_directories(vp_pose_realdata_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
target_compile_definitions(vp_pose_realdata_tests PRIVATE VP_LMO_FLOOR=7)  # measured: 8 of 16 within 20°
vp_display_test(vp_pose_realdata_tests FIRST_SERVER 340 COMMAND $<TARGET_FILE:vp_pose_realdata_tests>)
set_tests_properties(vp_pose_realdata_tests PROPERTIES LABELS "realdata;render" TIMEOUT 600)
if(VP_SANITIZE)
  # Mesa's GL driver (its shader cache: sqlite, crypto) leaves a few hundred bytes at exit.
  set_tests_properties(vp_pose_realdata_tests PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
add_executable(vp_pose_tests selection_test.cpp relative_test.cpp)
target_link_libraries(vp_pose_tests PRIVATE vp_pose_core vp_render_core GTest::gtest GTest::gtest_main)
vp_set_warnings(vp_pose_tests)
gtest_discover_tests(vp_pose_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# The search on rendered drawings at known viewpoints (renders: under xvfb-run).
add_executable(vp_pose_render_tests search_test.cpp captured_views_test.cpp)
target_link_libraries(vp_pose_render_tests PRIVATE vp_pose_core vp_render_core vp_edges_core GTest::gtest GTest::gtest_main opencv_imgcodecs)  # the tests write and read their captured views
target_include_directories(vp_pose_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
vp_set_warnings(vp_pose_render_tests)
vp_display_test(vp_pose_render_tests FIRST_SERVER 350 COMMAND $<TARGET_FILE:vp_pose_render_tests>)
set_tests_properties(vp_pose_render_tests PROPERTIES LABELS "unit;render")
if(VP_SANITIZE)
  set_tests_properties(vp_pose_render_tests PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# estimate_pose.yaml through the CLI: the cache, and bad meshes and settings (renders: under xvfb-run).
vp_test_executable(vp_pose_cli_tests SOURCES cli_test.cpp)
add_dependencies(vp_pose_cli_tests vpipe_cli io edges contour render pose)
vp_display_test(vp_pose_cli_tests FIRST_SERVER 360 COMMAND $<TARGET_FILE:vp_pose_cli_tests>)
set_tests_properties(vp_pose_cli_tests PROPERTIES LABELS "cli;render" TIMEOUT 300)

# The STEFAN manual's parts (real data, Table III; renders: under xvfb-run). VP_STEFAN_POSE_IOU:
# the mean IoU of the best views' silhouettes with the drawings, a little under what was measured.
vp_test_executable(vp_pose_stefan_tests SOURCES stefan_pose_test.cpp)
target_compile_definitions(vp_pose_stefan_tests PRIVATE VP_STEFAN_POSE_IOU=0.55)  # measured: 0.63
add_dependencies(vp_pose_stefan_tests vpipe_cli io image edges contour render pose)
vp_display_test(vp_pose_stefan_tests FIRST_SERVER 370 COMMAND $<TARGET_FILE:vp_pose_stefan_tests>)
set_tests_properties(vp_pose_stefan_tests PROPERTIES LABELS "realdata;render" TIMEOUT 600)
