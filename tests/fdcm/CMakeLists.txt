# The matcher's kernels against their definitions, its template files, and its real-data parity.
add_executable(vp_fdcm_tests field_test.cpp match_test.cpp)
target_link_libraries(vp_fdcm_tests PRIVATE vp_fdcm_core GTest::gtest GTest::gtest_main)
vp_set_warnings(vp_fdcm_tests)
gtest_discover_tests(vp_fdcm_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
