# Viewpoint pose on LM-O's photos (real data; renders, so under one xvfb-run).
vp_test_executable(vp_pose_realdata_tests SOURCES lmo_test.cpp)
target_link_libraries(vp_pose_realdata_tests PRIVATE vp_pose_core vp_render_core vp_edges_core)
target_include_directories(vp_pose_realdata_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/render)
vp_display_test(vp_pose_realdata_tests FIRST_SERVER 340 COMMAND $<TARGET_FILE:vp_pose_realdata_tests>)
set_tests_properties(vp_pose_realdata_tests PROPERTIES LABELS "realdata;render" TIMEOUT 600)
