# The homography and rigid-fit kernels are a library of their own so that tests call them directly.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(vp_geom_core STATIC homography_checks.cpp quadrant_points.cpp quadrant_homography.cpp
  feature_homography.cpp rigid_fit.cpp point_pairs_file.cpp)
set_target_properties(vp_geom_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_geom_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_geom_core PUBLIC vpipe vp_vision_types vp_shape_core opencv_imgproc opencv_features2d
  opencv_calib3d Eigen3::Eigen)
vp_set_warnings(vp_geom_core)

vp_plugin(geom SOURCES plugin.cpp feature_homography_stage.cpp quadrant_homography_stage.cpp
  draw_homography_stage.cpp point_pairs_stage.cpp rigid_ransac_stage.cpp LIBRARIES vp_geom_core)
