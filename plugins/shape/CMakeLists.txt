# The shape kernels are a library of their own so that tests call them directly.
add_library(vp_shape_core STATIC principal_axis.cpp normalize.cpp)
set_target_properties(vp_shape_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_shape_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_shape_core PUBLIC vpipe vp_vision_types opencv_imgproc)
vp_set_warnings(vp_shape_core)

vp_plugin(shape SOURCES plugin.cpp orientation_stage.cpp normalize_stage.cpp LIBRARIES vp_shape_core)
