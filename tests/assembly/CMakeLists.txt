# Assembly graphs, their valid states against brute force, the assembly file, contacts, part voxels
# and the state chosen from voxel evidence.
add_executable(vp_assembly_tests valid_states_test.cpp model_test.cpp)
target_link_libraries(vp_assembly_tests PRIVATE vp_assembly_core GTest::gmock GTest::gtest GTest::gtest_main)
vp_set_warnings(vp_assembly_tests)
gtest_discover_tests(vp_assembly_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)

# assembly_state.yaml through the CLI on vp_make_assembly's rendered scenes (renders: under xvfb-run).
vp_test_executable(vp_assembly_cli_tests SOURCES cli_test.cpp)
target_compile_definitions(vp_assembly_cli_tests PRIVATE VP_TEST_MAKE_ASSEMBLY="$<TARGET_FILE:vp_make_assembly>")
add_dependencies(vp_assembly_cli_tests vpipe_cli io image assembly vp_make_assembly)
vp_display_test(vp_assembly_cli_tests FIRST_SERVER 380 COMMAND $<TARGET_FILE:vp_assembly_cli_tests>)
set_tests_properties(vp_assembly_cli_tests PROPERTIES LABELS "cli;render" TIMEOUT 300)
