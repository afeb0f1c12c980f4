# dnn.Feature's kernel on a network the test writes with python3-onnx.
add_executable(vp_dnn_tests onnx_test.cpp)
target_link_libraries(vp_dnn_tests PRIVATE vp_dnn_core GTest::gmock GTest::gtest GTest::gtest_main)
vp_set_warnings(vp_dnn_tests)
gtest_discover_tests(vp_dnn_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# dnn.Feature through the CLI: the network's channels pooled by voxel.BackProject.
vp_test(vp_dnn_cli_tests SOURCES cli_test.cpp LABELS cli)
target_include_directories(vp_dnn_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(vp_dnn_cli_tests PRIVATE vp_vision_types vp_voxel_core)
add_dependencies(vp_dnn_cli_tests vpipe_cli io dnn voxel)
