# Networks the user gives (ONNX) run through OpenCV's dnn module; the kernel is a library of its own
# so that tests call it directly.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc dnn)
add_library(vp_dnn_core STATIC onnx_feature.cpp)
set_target_properties(vp_dnn_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vp_dnn_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_dnn_core PUBLIC vpipe opencv_core opencv_imgproc opencv_dnn)
vp_set_warnings(vp_dnn_core)

vp_plugin(dnn SOURCES plugin.cpp feature_stage.cpp LIBRARIES vp_dnn_core)
