# The edge kernels are a library of their own so that tests and benchmarks call them directly.
add_library(vp_edges_core STATIC gray8.cpp canny.cpp line_art.cpp thinning.cpp)
set_target_properties(vp_edges_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_edges_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_edges_core PUBLIC vpipe vp_vision_types opencv_imgproc)
vp_set_warnings(vp_edges_core)

vp_plugin(edges SOURCES plugin.cpp canny_stage.cpp line_art_stage.cpp LIBRARIES vp_edges_core)
