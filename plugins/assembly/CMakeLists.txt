# Assemblies: the parts' contact graph, its valid states, and the state seen in voxel evidence. The
# kernels are a library of their own so that tests and benchmarks call them.
add_library(vp_assembly_core STATIC assembly_graph.cpp valid_states.cpp)
set_target_properties(vp_assembly_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_assembly_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_assembly_core PUBLIC vpipe)
vp_set_warnings(vp_assembly_core)
