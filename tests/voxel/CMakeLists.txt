# Back-projection, the visual hull and the camera files against synthetic rigs with known answers.
add_executable(vp_voxel_tests back_project_test.cpp cameras_test.cpp)
target_link_libraries(vp_voxel_tests PRIVATE vp_voxel_core vp_io_core GTest::gmock GTest::gtest GTest::gtest_main)
vp_set_warnings(vp_voxel_tests)
gtest_discover_tests(vp_voxel_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# The Middlebury dino's hull and LM-O's ground-truth projections (real data).
vp_test(vp_voxel_realdata_tests SOURCES dino_test.cpp lmo_projection_test.cpp LABELS realdata)
target_link_libraries(vp_voxel_realdata_tests PRIVATE vp_voxel_core vp_io_core)

# visual_hull.yaml through the CLI.
vp_test(vp_voxel_cli_tests SOURCES cli_test.cpp LABELS cli)
target_link_libraries(vp_voxel_cli_tests PRIVATE vp_vision_types)
add_dependencies(vp_voxel_cli_tests vpipe_cli io image voxel)
