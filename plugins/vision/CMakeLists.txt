# Payload types shared by the vision plugins (vp.EdgeMap, vp.Contour): header-only and installed
# with the SDK, so out-of-tree plugins (a custom matcher) consume the same definitions.
add_library(vp_vision_types INTERFACE)
target_include_directories(vp_vision_types INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(DIRECTORY include/vp/vision DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vp)
target_link_libraries(vp_vision_types INTERFACE opencv_core opencv_imgproc)
