# Multi-view voxels: the kernels are a library of their own so that tests and benchmarks call them.
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOPLY IOXML)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# PCL for point clouds: its own CMake package finds VTK again with every component (MPI and Qt
# among them), so its headers and the two libraries used are found directly.
find_path(PCL_INCLUDE_DIR pcl/point_cloud.h PATH_SUFFIXES pcl-1.13 pcl-1.12 REQUIRED)
find_library(PCL_COMMON_LIBRARY pcl_common REQUIRED)
find_library(PCL_IO_LIBRARY pcl_io REQUIRED)

add_library(vp_voxel_core STATIC back_project.cpp pool_row.cpp visual_hull.cpp surface.cpp grid_slice.cpp
  point_cloud.cpp stage_inputs.cpp)
# The back-projection row loop built again for AVX2; pool_row.cpp picks it at run time. VP_PORTABLE
# builds the portable loop only.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT VP_PORTABLE)
  target_sources(vp_voxel_core PRIVATE pool_row_avx2.cpp pool_row_avx512.cpp)
  set_source_files_properties(pool_row_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
  set_source_files_properties(pool_row_avx512.cpp PROPERTIES COMPILE_OPTIONS
    "-mavx512f;-mavx512bw;-mavx512vl;-ffp-contract=off")
  set_source_files_properties(pool_row.cpp pool_row_avx2.cpp pool_row_avx512.cpp PROPERTIES COMPILE_DEFINITIONS
    VP_VOXEL_X86_KERNELS)
endif()
set_target_properties(vp_voxel_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_voxel_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(vp_voxel_core SYSTEM PUBLIC ${VTK_INCLUDE_DIRS} ${PCL_INCLUDE_DIR})
target_link_libraries(vp_voxel_core PUBLIC vpipe vp_vision_types Eigen3::Eigen TBB::tbb opencv_imgproc ${VTK_LIBRARIES}
  ${PCL_COMMON_LIBRARY} ${PCL_IO_LIBRARY})
vtk_module_autoinit(TARGETS vp_voxel_core MODULES ${VTK_LIBRARIES})
vp_set_warnings(vp_voxel_core)

vp_plugin(voxel SOURCES plugin.cpp back_project_stage.cpp visual_hull_stage.cpp ply_writer.cpp vti_writer.cpp
  pcd_writer.cpp slice_stage.cpp draw_hull_stage.cpp
  LIBRARIES vp_voxel_core)
