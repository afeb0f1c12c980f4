# An example matcher plugin, built out of tree against an installed vpipe:
#   cmake -S examples/custom_matcher -B build-cm -DCMAKE_PREFIX_PATH=<vpipe install prefix>
#   cmake --build build-cm
#   VP_PLUGIN_PATH=$PWD/build-cm vpipe run examples/custom_matcher/pipeline.yaml --input DIR --output OUT --set template=FILE
cmake_minimum_required(VERSION 3.25)
project(custom_matcher LANGUAGES CXX)

find_package(vpipe REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS imgproc)

vpipe_add_plugin(custom_matcher SOURCES ncc_match.cpp LIBRARIES opencv_imgproc)
