# Fuzz targets for every parser a user's file reaches. Each NAME_target.cpp is built into a replay
# driver (any compiler) that runs its seed corpus, corpus/NAME, as the test NAME_fuzz_corpus_replay;
# with VP_BUILD_FUZZ=ON and clang, NAME_fuzzer is a libFuzzer binary for real fuzzing:
#   tests/fuzz/run NAME SECONDS
function(vp_fuzz_target name)
  add_library(vp_${name}_fuzz_target OBJECT ${name}_target.cpp)
  target_link_libraries(vp_${name}_fuzz_target PUBLIC ${ARGN})
  target_include_directories(vp_${name}_fuzz_target PRIVATE ${PROJECT_SOURCE_DIR}/tests ${CMAKE_CURRENT_SOURCE_DIR})
  vp_set_warnings(vp_${name}_fuzz_target)

  add_executable(${name}_fuzz_replay replay_main.cpp)
  target_link_libraries(${name}_fuzz_replay PRIVATE vp_${name}_fuzz_target)
  vp_set_warnings(${name}_fuzz_replay)
  add_test(NAME ${name}_fuzz_corpus_replay COMMAND ${name}_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  # What GDAL, libpng, libjpeg and OpenCV print when a file reaches them raw: nothing may.
  set_tests_properties(${name}_fuzz_corpus_replay PROPERTIES LABELS fuzz
    FAIL_REGULAR_EXPRESSION "ERROR [0-9]+: ;libpng (error|warning);Corrupt JPEG data;Premature end of JPEG;imread_\\(")

  if(VP_BUILD_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "VP_BUILD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
    endif()
    add_executable(${name}_fuzzer $<TARGET_OBJECTS:vp_${name}_fuzz_target>)
    target_link_libraries(${name}_fuzzer PRIVATE vp_${name}_fuzz_target -fsanitize=fuzzer)
  endif()
endfunction()

vp_fuzz_target(pipeline vpipe_engine vp_test_support)
vp_fuzz_target(template_file vp_fdcm_core)
vp_fuzz_target(camera_file vp_io_core)
vp_fuzz_target(image_file vp_io_core)
vp_fuzz_target(assembly_file vp_assembly_core)
vp_fuzz_target(point_pairs vp_geom_core)
vp_fuzz_target(pose_file vp_pose_core)
vp_fuzz_target(mesh_file vp_render_core)
