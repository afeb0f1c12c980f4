# Part detection: the detector is a library of its own so that tests and benchmarks call it directly.
add_library(vp_detect_core STATIC part_shape.cpp shape_frame.cpp detector.cpp)
set_target_properties(vp_detect_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_detect_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_detect_core PUBLIC vpipe vp_vision_types vp_fdcm_core vp_geom_core vp_shape_core
  vp_contour_core vp_edges_core opencv_imgproc)
vp_set_warnings(vp_detect_core)

vp_plugin(detect SOURCES plugin.cpp templates_stage.cpp parts_stage.cpp draw_stage.cpp LIBRARIES vp_detect_core)
