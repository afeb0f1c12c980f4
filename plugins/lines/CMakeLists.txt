# The line-fitting kernel is a library of its own so that tests, benchmarks and the fdcm plugin
# call it directly.
add_library(vp_lines_core STATIC chains.cpp fit_lines.cpp merge_pieces.cpp coverage.cpp)
set_target_properties(vp_lines_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_lines_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_lines_core PUBLIC vpipe vp_vision_types opencv_core opencv_imgproc)
vp_set_warnings(vp_lines_core)

vp_plugin(lines SOURCES plugin.cpp fit_stage.cpp LIBRARIES vp_lines_core vp_vision_types)
