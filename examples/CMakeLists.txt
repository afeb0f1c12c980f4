# vp_make_shapes: generates the example image folder the README's first command runs on.
add_executable(vp_make_shapes make_shapes.cpp)
target_link_libraries(vp_make_shapes PRIVATE vpipe opencv_imgproc opencv_imgcodecs)
vp_installed_rpath(vp_make_shapes "$ORIGIN/${VP_LIB_RELDIR}")
vp_set_warnings(vp_make_shapes)
install(TARGETS vp_make_shapes RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# examples/custom_matcher is built out of tree against an installed vpipe (see its README).

# vp_make_kit: the part kit (meshes) the detection demo renders and runs on.
add_executable(vp_make_kit make_kit.cpp)
target_link_libraries(vp_make_kit PRIVATE vp_render_core)
vp_installed_rpath(vp_make_kit "$ORIGIN/${VP_LIB_RELDIR}")
vp_set_warnings(vp_make_kit)
install(TARGETS vp_make_kit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# vp_detection_table: the detection demo's table, in the form of paper 000's Tables I and II.
find_package(nlohmann_json 3 REQUIRED)
add_executable(vp_detection_table detection_table.cpp)
target_link_libraries(vp_detection_table PRIVATE nlohmann_json::nlohmann_json)
vp_installed_rpath(vp_detection_table)
vp_set_warnings(vp_detection_table)
install(TARGETS vp_detection_table RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# vp_make_assembly: the synthetic multi-part assembly and its rendered scenes (the assembly-state demo).
add_executable(vp_make_assembly make_assembly.cpp)
target_link_libraries(vp_make_assembly PRIVATE vp_assembly_core vp_render_core opencv_imgcodecs)
vp_installed_rpath(vp_make_assembly "$ORIGIN/${VP_LIB_RELDIR}")
vp_set_warnings(vp_make_assembly)
install(TARGETS vp_make_assembly RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
