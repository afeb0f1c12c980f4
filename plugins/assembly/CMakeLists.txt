# Assemblies: the parts' contact graph, its valid states, and the state seen in voxel evidence. The
# kernels are a library of their own so that tests and benchmarks call them.
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonTransforms FiltersCore FiltersGeneral
  ImagingStencil)

add_library(vp_assembly_core STATIC assembly_graph.cpp valid_states.cpp state_estimate.cpp assembly_model.cpp
  contacts.cpp part_voxels.cpp)
set_target_properties(vp_assembly_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_assembly_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(vp_assembly_core SYSTEM PUBLIC ${VTK_INCLUDE_DIRS})
target_link_libraries(vp_assembly_core PUBLIC vpipe vp_vision_types vp_voxel_core vp_render_core yaml-cpp ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS vp_assembly_core MODULES ${VTK_LIBRARIES})
vp_set_warnings(vp_assembly_core)

vp_plugin(assembly SOURCES plugin.cpp state_stage.cpp draw_stage.cpp LIBRARIES vp_assembly_core)
