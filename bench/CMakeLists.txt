# Benchmarks (not tests): run bench/run_benchmarks.sh to reproduce the figures in docs/PERFORMANCE.md.
add_executable(vp_engine_bench engine_bench.cpp)
target_link_libraries(vp_engine_bench PRIVATE vpipe_engine vp_test_support)
target_include_directories(vp_engine_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
vp_set_warnings(vp_engine_bench)
