# vpipe_add_plugin(<name> SOURCES <files...> [LIBRARIES <targets...>])
#
# Builds a vpipe plugin: a MODULE library named vp_<name>.so that links the vpipe SDK, exports only
# its VP_PLUGIN descriptor (hidden visibility) and can be put on VP_PLUGIN_PATH. Shipped by the
# vpipe CMake package, so in-tree and out-of-tree plugins are built by the same function.
function(vpipe_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "vpipe_add_plugin(${name}): no SOURCES given")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE vpipe::vpipe ${ARG_LIBRARIES})
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "vp_${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()
