# Unit tests of the vision plugins' kernels (edges, contour, shape), linked to their core libraries.
function(vp_kernel_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gtest_main)
  vp_set_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
endfunction()

vp_kernel_test(vp_edges_tests SOURCES edges_test.cpp thinning_test.cpp LIBRARIES vp_edges_core opencv_ximgproc)
vp_kernel_test(vp_contour_tests SOURCES ray_cast_test.cpp LIBRARIES vp_contour_core opencv_imgproc)
vp_kernel_test(vp_lines_tests SOURCES lines_test.cpp LIBRARIES vp_lines_core opencv_imgproc)
vp_kernel_test(vp_shape_tests SOURCES shape_test.cpp LIBRARIES vp_shape_core)
vp_kernel_test(vp_vision_type_tests SOURCES types_test.cpp LIBRARIES vpipe vp_vision_types)

add_executable(vp_vision_realdata_tests realdata_test.cpp)
target_link_libraries(vp_vision_realdata_tests PRIVATE vp_edges_core vp_contour_core nlohmann_json::nlohmann_json opencv_imgcodecs
  GTest::gtest GTest::gtest_main)
target_include_directories(vp_vision_realdata_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(vp_vision_realdata_tests PRIVATE VP_TEST_DATA_DIR="${VP_DATA_DIR}")
vp_set_warnings(vp_vision_realdata_tests)
gtest_discover_tests(vp_vision_realdata_tests PROPERTIES LABELS realdata DISCOVERY_TIMEOUT 30)

vp_test(vp_vision_cli_tests SOURCES stages_cli_test.cpp LABELS cli)
target_include_directories(vp_vision_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(vp_vision_cli_tests vpipe_cli io image edges contour shape vp_make_shapes)
