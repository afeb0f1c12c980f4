# The matcher's kernels (field, search, template files) are a library of their own so that tests
# and benchmarks call them directly.
add_library(vp_fdcm_core STATIC channels.cpp field.cpp page_buffer.cpp match.cpp row_sums.cpp template_files.cpp)
set_target_properties(vp_fdcm_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_fdcm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_fdcm_core PUBLIC vpipe vp_vision_types vp_lines_core vp_edges_core opencv_imgcodecs yaml-cpp TBB::tbb)
vp_set_warnings(vp_fdcm_core)

vp_plugin(fdcm SOURCES plugin.cpp templates_stage.cpp field_stage.cpp match_stage.cpp draw_stage.cpp LIBRARIES vp_fdcm_core)
