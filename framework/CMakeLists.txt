# libvpipe: the SDK (framework/include/vp), the only library a plugin links. Built with hidden
# visibility: only what the SDK marks VP_API is exported.
add_library(vpipe SHARED
  src/sdk/contract.cpp
  src/sdk/core_types.cpp
  src/sdk/deadline.cpp
  src/sdk/error.cpp
  src/sdk/files.cpp
  src/sdk/image_files.cpp
  src/sdk/image_file_checks.cpp
  src/codecs/png_chunks.cpp
  src/codecs/pnm_header.cpp
  src/sdk/json_text.cpp
  src/sdk/log.cpp
  src/sdk/params.cpp
  src/sdk/recycling_pool.cpp
  src/sdk/run_record.cpp
  src/sdk/stage.cpp)
add_library(vpipe::vpipe ALIAS vpipe)
set_target_properties(vpipe PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 2 EXPORT_NAME vpipe
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(vpipe
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(vpipe PUBLIC cxx_std_20)
target_link_libraries(vpipe PUBLIC opencv_core PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
vp_set_warnings(vpipe)

# The image codecs modules that libvpipe loads on the first image read or written
# (vp/image_files.hpp, src/codecs/codec_module.hpp), in the vpipe folder beside libvpipe:
# vp_codecs, vpipe's own JPEG, PNG and PNM decoders and PNG encoder (libjpeg and libpng with
# handlers of our own), and vp_imgcodecs for every other format, the only binary that links
# OpenCV's imgcodecs (libwebp says whether OpenCV's WebP decoder would claim a file).
find_package(JPEG REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
add_library(vp_codecs MODULE src/codecs/own_codecs.cpp src/codecs/imread_rules.cpp src/codecs/jpeg_decode.cpp
                             src/codecs/png_decode.cpp src/codecs/png_encode.cpp src/codecs/pnm_decode.cpp
                             src/codecs/png_chunks.cpp src/codecs/pnm_header.cpp)
target_link_libraries(vp_codecs PRIVATE opencv_imgproc JPEG::JPEG PNG::PNG ZLIB::ZLIB)
add_library(vp_imgcodecs MODULE src/codecs/opencv_codecs.cpp src/codecs/cerr_capture.cpp)
target_link_libraries(vp_imgcodecs PRIVATE opencv_imgcodecs PkgConfig::WEBP)
foreach(module vp_codecs vp_imgcodecs)
  set_target_properties(${module} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/vpipe)
  vp_set_warnings(${module})
  add_dependencies(vpipe ${module})
endforeach()

# The engine: registry and plugin loader, pipeline reader and validator, scheduler. A static
# library linked into the vpipe executable (and the tests, benchmarks and fuzzers), never exported
# to plugins. Not installed.
add_library(vpipe_engine STATIC
  src/registry/loader.cpp
  src/registry/plugin_cache.cpp
  src/registry/plugin_scan.cpp
  src/registry/registry.cpp
  src/pipeline/diagnostics.cpp
  src/pipeline/graph.cpp
  src/pipeline/param_values.cpp
  src/pipeline/reader.cpp
  src/pipeline/suggest.cpp
  src/pipeline/validator.cpp
  src/run/instance_pool.cpp
  src/run/item_state.cpp
  src/run/memory.cpp
  src/run/progress.cpp
  src/run/run_identity.cpp
  src/run/runner.cpp
  src/run/taps.cpp
  src/run/trace.cpp)
target_include_directories(vpipe_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vpipe_engine
  PUBLIC vpipe nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp TBB::tbb ${CMAKE_DL_LIBS} Threads::Threads)
file(RELATIVE_PATH VP_PLUGIN_RELDIR ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${VP_PLUGIN_INSTALL_DIR})
target_compile_definitions(vpipe_engine PRIVATE VP_PLUGIN_RELDIR="${VP_PLUGIN_RELDIR}")
vp_set_warnings(vpipe_engine)

set(VP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vpipe)
add_executable(vpipe_cli
  cli/main.cpp
  cli/host.cpp
  cli/run_command.cpp
  cli/validate_command.cpp
  cli/plugins_command.cpp
  cli/describe_command.cpp
  cli/graph_command.cpp
  cli/new_plugin_command.cpp)
set_target_properties(vpipe_cli PROPERTIES OUTPUT_NAME vpipe)
target_link_libraries(vpipe_cli PRIVATE vpipe_engine CLI11::CLI11)
file(RELATIVE_PATH VP_BINDIR_TO_PREFIX ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX})
target_compile_definitions(vpipe_cli PRIVATE VP_VERSION="${PROJECT_VERSION}" VP_BINDIR_TO_PREFIX="${VP_BINDIR_TO_PREFIX}"
  VP_CMAKE_CONFIG_DIR="${VP_CMAKE_DIR}")
vp_installed_rpath(vpipe_cli "$ORIGIN/${VP_LIB_RELDIR}")
vp_set_warnings(vpipe_cli)

# Installation and the CMake package for out-of-tree plugins: find_package(vpipe) gives the target
# vpipe::vpipe and the function vpipe_add_plugin(). The build tree carries the same package, so
# CMAKE_PREFIX_PATH=<build folder> works as well as the install prefix.
include(CMakePackageConfigHelpers)
vp_installed_rpath(vpipe)  # system libraries only
vp_installed_rpath(vp_codecs)
vp_installed_rpath(vp_imgcodecs)
install(TARGETS vpipe EXPORT vpipeTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS vp_codecs vp_imgcodecs LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/vpipe)
install(TARGETS vpipe_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/vp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT vpipeTargets NAMESPACE vpipe:: DESTINATION ${VP_CMAKE_DIR})
# The files to install are made in a folder of their own, where find_package never looks.
set(VP_INSTALL_CONFIG ${PROJECT_BINARY_DIR}/install-config)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vpipeConfig.cmake.in ${VP_INSTALL_CONFIG}/vpipeConfig.cmake
  INSTALL_DESTINATION ${VP_CMAKE_DIR} PATH_VARS VP_PLUGIN_INSTALL_DIR)
write_basic_package_version_file(${VP_INSTALL_CONFIG}/vpipeConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${VP_INSTALL_CONFIG}/vpipeConfig.cmake ${VP_INSTALL_CONFIG}/vpipeConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/VpipePlugin.cmake DESTINATION ${VP_CMAKE_DIR})

set(VP_BUILD_CMAKE_DIR ${PROJECT_BINARY_DIR}/${VP_CMAKE_DIR})
export(EXPORT vpipeTargets NAMESPACE vpipe:: FILE ${VP_BUILD_CMAKE_DIR}/vpipeTargets.cmake)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vpipeConfig.cmake.in ${VP_BUILD_CMAKE_DIR}/vpipeConfig.cmake
  INSTALL_DESTINATION ${VP_CMAKE_DIR} INSTALL_PREFIX ${PROJECT_BINARY_DIR} PATH_VARS VP_PLUGIN_INSTALL_DIR)
configure_file(${VP_INSTALL_CONFIG}/vpipeConfigVersion.cmake ${VP_BUILD_CMAKE_DIR}/vpipeConfigVersion.cmake COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/VpipePlugin.cmake ${VP_BUILD_CMAKE_DIR}/VpipePlugin.cmake COPYONLY)
