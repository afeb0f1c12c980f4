# The pipeline loader's fuzz target. The replay driver (any compiler) runs the seed corpus as a
# test; with VP_BUILD_FUZZ=ON and clang, pipeline_fuzzer is a libFuzzer binary for real fuzzing:
#   build/tests/fuzz/pipeline_fuzzer -max_total_time=60 tests/fuzz/corpus
add_library(vp_pipeline_fuzz_target OBJECT pipeline_fuzz_target.cpp)
target_link_libraries(vp_pipeline_fuzz_target PUBLIC vpipe_engine vp_test_support)
target_include_directories(vp_pipeline_fuzz_target PRIVATE ${PROJECT_SOURCE_DIR}/tests)
vp_set_warnings(vp_pipeline_fuzz_target)

add_executable(pipeline_fuzz_replay replay_main.cpp)
target_link_libraries(pipeline_fuzz_replay PRIVATE vp_pipeline_fuzz_target)
vp_set_warnings(pipeline_fuzz_replay)
add_test(NAME pipeline_fuzz_corpus_replay COMMAND pipeline_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(pipeline_fuzz_corpus_replay PROPERTIES LABELS fuzz)

if(VP_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VP_BUILD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_executable(pipeline_fuzzer $<TARGET_OBJECTS:vp_pipeline_fuzz_target>)
  target_compile_options(vp_pipeline_fuzz_target PRIVATE -fsanitize=fuzzer-no-link)
  target_link_libraries(pipeline_fuzzer PRIVATE vp_pipeline_fuzz_target -fsanitize=fuzzer)
endif()
