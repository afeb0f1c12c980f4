# libvpipe: the SDK (framework/include/vp) and the engine behind it. Plugins link it; the vpipe
# executable, the tests and the benchmarks use the engine headers in framework/src directly.
add_library(vpipe SHARED
  src/sdk/contract.cpp
  src/sdk/core_types.cpp
  src/sdk/error.cpp
  src/sdk/files.cpp
  src/sdk/json_text.cpp
  src/sdk/params.cpp
  src/sdk/stage.cpp
  src/registry/loader.cpp
  src/registry/registry.cpp
  src/pipeline/diagnostics.cpp
  src/pipeline/graph.cpp
  src/pipeline/param_values.cpp
  src/pipeline/reader.cpp
  src/pipeline/suggest.cpp
  src/pipeline/validator.cpp
  src/run/item_state.cpp
  src/run/log.cpp
  src/run/progress.cpp
  src/run/runner.cpp
  src/run/taps.cpp
  src/run/trace.cpp)
add_library(vpipe::vpipe ALIAS vpipe)
set_target_properties(vpipe PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 1 EXPORT_NAME vpipe)
target_include_directories(vpipe
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vpipe
  PUBLIC opencv_core
  PRIVATE opencv_imgcodecs yaml-cpp TBB::tbb nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads)
file(RELATIVE_PATH VP_PLUGIN_RELDIR ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${VP_PLUGIN_INSTALL_DIR})
target_compile_definitions(vpipe PRIVATE VP_PLUGIN_RELDIR="${VP_PLUGIN_RELDIR}")
vp_set_warnings(vpipe)

# Engine internals for in-tree users (CLI, tests, benchmarks, fuzzers); not installed.
add_library(vpipe_engine INTERFACE)
target_include_directories(vpipe_engine INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vpipe_engine INTERFACE vpipe nlohmann_json::nlohmann_json)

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
target_compile_definitions(vpipe_cli PRIVATE VP_VERSION="${PROJECT_VERSION}")
set_target_properties(vpipe_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${VP_LIB_RELDIR}")
vp_set_warnings(vpipe_cli)

# Installation and the CMake package for out-of-tree plugins: find_package(vpipe) gives the target
# vpipe::vpipe and the function vpipe_add_plugin().
include(CMakePackageConfigHelpers)
install(TARGETS vpipe EXPORT vpipeTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS vpipe_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/vp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(VP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vpipe)
install(EXPORT vpipeTargets NAMESPACE vpipe:: DESTINATION ${VP_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vpipeConfig.cmake.in ${PROJECT_BINARY_DIR}/vpipeConfig.cmake
  INSTALL_DESTINATION ${VP_CMAKE_DIR} PATH_VARS VP_PLUGIN_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vpipeConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vpipeConfig.cmake ${PROJECT_BINARY_DIR}/vpipeConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/VpipePlugin.cmake DESTINATION ${VP_CMAKE_DIR})
