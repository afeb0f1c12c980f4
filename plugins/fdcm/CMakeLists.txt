# The matcher's kernels (field, search, template files) are a library of their own so that tests
# and benchmarks call them directly.
add_library(vp_fdcm_core STATIC channels.cpp field.cpp page_buffer.cpp match.cpp suppression.cpp row_sums.cpp row_sums_base.cpp
  template_files.cpp)
# The row kernel built again for each x86 instruction set it has a width for, and the x-major
# prefix sums for AVX2; row_sums.cpp and field.cpp pick one at run time. VP_PORTABLE builds the
# 16-byte kernels only, as on ARM.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT VP_PORTABLE)
  target_sources(vp_fdcm_core PRIVATE row_sums_avx2.cpp row_sums_avx512.cpp prefix_x_major_avx2.cpp)
  set_source_files_properties(row_sums_avx2.cpp prefix_x_major_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(row_sums_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw")
  set_source_files_properties(row_sums.cpp field.cpp PROPERTIES COMPILE_DEFINITIONS VP_FDCM_X86_KERNELS)
endif()
# field.cpp's hot loops are target clones (AVX2 and the baseline) over 32-byte vectors: GCC warns
# that the baseline clone passes them differently, which only matters across a call (they are inlined).
set_source_files_properties(field.cpp PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
set_target_properties(vp_fdcm_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_fdcm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_fdcm_core PUBLIC vpipe vp_vision_types vp_lines_core vp_edges_core yaml-cpp TBB::tbb)
vp_set_warnings(vp_fdcm_core)

vp_plugin(fdcm SOURCES plugin.cpp templates_stage.cpp templates_from_lines_stage.cpp field_stage.cpp match_stage.cpp draw_stage.cpp
  segment_file_writer.cpp LIBRARIES vp_fdcm_core)
