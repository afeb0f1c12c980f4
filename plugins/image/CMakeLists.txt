vp_plugin(image
  SOURCES plugin.cpp grayscale.cpp gaussian_blur.cpp resize.cpp threshold.cpp stats.cpp cut_out.cpp morphology.cpp
  LIBRARIES opencv_imgproc)
