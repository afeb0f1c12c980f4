# The renderer: VTK 9 offscreen (through GLX, so under an X server such as xvfb-run). Its kernels are
# a library of their own so that tests and the kit generator call them directly.
find_package(VTK 9 REQUIRED COMPONENTS CommonComputationalGeometry CommonCore CommonDataModel FiltersCore FiltersGeneral FiltersModeling
  FiltersSources IOGeometry RenderingCore RenderingOpenGL2)
find_package(X11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(vp_render_core STATIC mesh.cpp camera.cpp offscreen_renderer.cpp line_drawing.cpp photo_style.cpp
  view_sphere.cpp view_templates.cpp view_cache.cpp obj_reader.cpp ply_reader.cpp stl_reader.cpp)
set_target_properties(vp_render_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_render_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# VTK's headers are system headers here: the project's -Werror applies to its own code.
target_include_directories(vp_render_core SYSTEM PUBLIC ${VTK_INCLUDE_DIRS})
target_link_libraries(vp_render_core PUBLIC vpipe vp_vision_types vp_lines_core Eigen3::Eigen opencv_imgproc ${VTK_LIBRARIES} X11::X11)
vtk_module_autoinit(TARGETS vp_render_core MODULES ${VTK_LIBRARIES})
vp_set_warnings(vp_render_core)

vp_plugin(render SOURCES plugin.cpp mesh_folder_source.cpp views_stage.cpp view_sphere_stage.cpp LIBRARIES vp_render_core)
