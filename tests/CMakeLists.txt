find_package(GTest REQUIRED)
# The thinning tests compare with OpenCV contrib's Zhang-Suen (ximgproc), only needed here and in bench/.
find_package(OpenCV 4 REQUIRED COMPONENTS ximgproc)
include(GoogleTest)

# The test code is built at -O1: it runs in milliseconds at any level, and the gtest and gmock
# templates take twice as long to compile at -O3 (three times under the sanitizers, with -g). The
# code under test, built outside tests/, keeps the build type's level.
add_compile_options(-O1)

# Where the real data lives: VP_DATA_DIR, else ../shared/data beside the checkout.
set(VP_DATA_DIR "$ENV{VP_DATA_DIR}")
if(NOT VP_DATA_DIR)
  get_filename_component(VP_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
endif()

# --- test plugins -------------------------------------------------------------------------------
set(VP_TEST_GOOD_PLUGINS ${CMAKE_CURRENT_BINARY_DIR}/plugins/good)
set(VP_TEST_BAD_PLUGINS ${CMAKE_CURRENT_BINARY_DIR}/plugins/bad)

add_library(vp_test_support STATIC support/test_stages.cpp)
set_target_properties(vp_test_support PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(vp_test_support PUBLIC vpipe)
vp_set_warnings(vp_test_support)

vpipe_add_plugin(test_stages SOURCES plugins/test_plugin.cpp support/test_stages.cpp)
set_target_properties(test_stages PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VP_TEST_GOOD_PLUGINS})
vp_set_warnings(test_stages)

function(vp_bad_plugin name)
  cmake_parse_arguments(ARG "" "INTO" "" ${ARGN})
  if(NOT ARG_INTO)
    set(ARG_INTO ${VP_TEST_BAD_PLUGINS})
  endif()
  vpipe_add_plugin(${name} SOURCES plugins/bad_plugin.cpp)
  target_compile_definitions(${name} PRIVATE VP_BAD_NAME="${name}" ${ARG_UNPARSED_ARGUMENTS})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_INTO})
endfunction()
vp_bad_plugin(bad_abi_major VP_BAD_ABI_MAJOR=999)
vp_bad_plugin(bad_abi_minor VP_BAD_ABI_MINOR=99)
vp_bad_plugin(bad_build_tag VP_BAD_TAG="libc++/opencv3")
vp_bad_plugin(bad_throws VP_BAD_THROWS)
vp_bad_plugin(bad_duplicate VP_BAD_DUPLICATE)
vp_bad_plugin(bad_no_descriptor VP_BAD_NO_DESCRIPTOR)
# Plugins that crash or hang while they load, in a folder of their own (a scan of one takes time).
set(VP_TEST_HOSTILE_PLUGINS ${CMAKE_CURRENT_BINARY_DIR}/plugins/hostile)
vp_bad_plugin(bad_crashes VP_BAD_CRASHES INTO ${VP_TEST_HOSTILE_PLUGINS})
vp_bad_plugin(bad_hangs VP_BAD_HANGS INTO ${VP_TEST_HOSTILE_PLUGINS})
# A plugin that uses a payload type declared by a plugin loaded after it.
set(VP_TEST_DEP_PLUGINS ${CMAKE_CURRENT_BINARY_DIR}/plugins/deps)
function(vp_dep_plugin name define)
  vpipe_add_plugin(${name} SOURCES plugins/dep_plugins.cpp)
  target_compile_definitions(${name} PRIVATE ${define})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VP_TEST_DEP_PLUGINS})
  vp_set_warnings(${name})
endfunction()
vp_dep_plugin(a_consumer VP_DEP_CONSUMER)
vp_dep_plugin(b_provider VP_DEP_PROVIDER)
# A plugin compiled against an engine-internal header: it must not load (the ABI test).
set(VP_TEST_ENGINE_PLUGINS ${CMAKE_CURRENT_BINARY_DIR}/plugins/engine)
vpipe_add_plugin(engine_symbol SOURCES plugins/engine_symbol_plugin.cpp)
target_include_directories(engine_symbol PRIVATE ${PROJECT_SOURCE_DIR}/framework/src)
set_target_properties(engine_symbol PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VP_TEST_ENGINE_PLUGINS})
vp_set_warnings(engine_symbol)
# A file named like a plugin that is not a shared library at all.
file(WRITE ${VP_TEST_BAD_PLUGINS}/bad_not_elf.so "this is not a shared library\n")

# A test that renders: run under one `xvfb-run -a` of its own when there is one (CI installs xvfb),
# searching for a free X server number from FIRST_SERVER on, so that concurrent tests do not race
# for one; else as it is (the test skips, saying why, without a DISPLAY).
find_program(VP_XVFB_RUN xvfb-run)
function(vp_display_test name)
  cmake_parse_arguments(ARG "" "FIRST_SERVER" "COMMAND" ${ARGN})
  if(VP_XVFB_RUN)
    add_test(NAME ${name} COMMAND ${VP_XVFB_RUN} -a -n ${ARG_FIRST_SERVER} ${ARG_COMMAND})
  else()
    add_test(NAME ${name} COMMAND ${ARG_COMMAND})
  endif()
endfunction()

# --- test programs ------------------------------------------------------------------------------
# A test program of the CLI tests' kind (vpipe and the test plugins at hand), registered by the
# caller; vp_test registers its cases one by one.
function(vp_test_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE vpipe_engine vp_test_support GTest::gmock GTest::gtest GTest::gtest_main opencv_imgcodecs opencv_imgproc)
  target_compile_definitions(${name} PRIVATE
    VP_TEST_VPIPE="$<TARGET_FILE:vpipe_cli>"
    VP_TEST_MAKE_SHAPES="$<TARGET_FILE:vp_make_shapes>"
    VP_TEST_GOOD_PLUGINS="${VP_TEST_GOOD_PLUGINS}"
    VP_TEST_BAD_PLUGINS="${VP_TEST_BAD_PLUGINS}"
    VP_TEST_DEP_PLUGINS="${VP_TEST_DEP_PLUGINS}"
    VP_TEST_ENGINE_PLUGINS="${VP_TEST_ENGINE_PLUGINS}"
    VP_TEST_HOSTILE_PLUGINS="${VP_TEST_HOSTILE_PLUGINS}"
    VP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VP_TEST_DATA_DIR="${VP_DATA_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  vp_set_warnings(${name})
endfunction()

function(vp_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS" ${ARGN})
  vp_test_executable(${name} SOURCES ${ARG_SOURCES})
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 30)
endfunction()

vp_test(vp_sdk_tests SOURCES engine/params_test.cpp engine/json_test.cpp engine/files_test.cpp engine/suggest_test.cpp
  engine/graph_test.cpp engine/progress_test.cpp engine/draw_test.cpp engine/deadline_test.cpp
  engine/image_decode_test.cpp engine/png_decode_test.cpp engine/pnm_png_codecs_test.cpp LABELS unit)
find_package(PNG REQUIRED)
target_link_libraries(vp_sdk_tests PRIVATE PNG::PNG)  # png_decode_test writes every kind of PNG
vp_test(vp_validate_tests SOURCES engine/validate_test.cpp engine/validate_scale_test.cpp LABELS unit)
vp_test(vp_loader_tests SOURCES engine/loader_test.cpp engine/plugin_cache_test.cpp LABELS unit)
add_dependencies(vp_loader_tests test_stages bad_abi_major bad_abi_minor bad_build_tag bad_throws bad_duplicate bad_no_descriptor bad_crashes bad_hangs a_consumer b_provider engine_symbol)
vp_test(vp_scheduler_tests SOURCES engine/scheduler_test.cpp engine/map_test.cpp engine/pool_test.cpp LABELS unit)
vp_test(vp_cli_tests SOURCES cli/cli_test.cpp cli/run_test.cpp cli/resume_test.cpp cli/tap_test.cpp cli/timeout_test.cpp LABELS cli)
add_dependencies(vp_cli_tests vpipe_cli io image test_stages bad_crashes bad_hangs)
vp_test(vp_realdata_tests SOURCES cli/realdata_test.cpp LABELS realdata)
add_dependencies(vp_realdata_tests vpipe_cli io image)

# Every RUNPATH of the build tree absolute or $ORIGIN-relative (the install tree's: out_of_tree_plugin).
add_test(NAME runpaths COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/runpath_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(runpaths PROPERTIES LABELS cli)

# The out-of-tree plugin: install this build into a scratch prefix, build examples/custom_matcher
# and a `vpipe new-plugin` scaffold against it, and run both from the installed vpipe.
add_test(NAME out_of_tree_plugin
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/out_of_tree_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/out_of_tree)
set_tests_properties(out_of_tree_plugin PROPERTIES LABELS cli TIMEOUT 600)

add_subdirectory(fuzz)
add_subdirectory(vision)
add_subdirectory(fdcm)
add_subdirectory(geom)
add_subdirectory(render)
add_subdirectory(detect)
add_subdirectory(pose)
add_subdirectory(voxel)
add_subdirectory(assembly)
add_subdirectory(dnn)
