# In-tree plugins: built with the same vpipe_add_plugin() that out-of-tree plugins use, placed in
# the build tree's plugin folder and installed into the installation's.
function(vp_plugin name)
  vpipe_add_plugin(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VP_PLUGIN_OUTPUT_DIR})
  vp_set_warnings(${name})
  install(TARGETS ${name} LIBRARY DESTINATION ${VP_PLUGIN_INSTALL_DIR})
endfunction()

add_subdirectory(vision)
add_subdirectory(io)
add_subdirectory(image)
add_subdirectory(edges)
add_subdirectory(contour)
add_subdirectory(lines)
add_subdirectory(shape)
add_subdirectory(fdcm)
add_subdirectory(geom)
add_subdirectory(render)
