# Assembly graphs, their valid states against brute force, the assembly file, contacts, part voxels
# and the state chosen from voxel evidence.
add_executable(vp_assembly_tests valid_states_test.cpp model_test.cpp)
target_link_libraries(vp_assembly_tests PRIVATE vp_assembly_core GTest::gmock GTest::gtest GTest::gtest_main)
vp_set_warnings(vp_assembly_tests)
gtest_discover_tests(vp_assembly_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
