# The renderer's kernels: cameras, mesh files, and renders of a cube at known poses. They need an X
# server: the whole program runs under one `xvfb-run -a` when there is one (CI installs xvfb);
# without xvfb-run or a DISPLAY the render cases skip, saying why (and fail when CI is set).
add_executable(vp_render_tests render_test.cpp mesh_test.cpp view_sphere_test.cpp)
target_link_libraries(vp_render_tests PRIVATE vp_render_core GTest::gtest GTest::gtest_main)
target_compile_definitions(vp_render_tests PRIVATE VP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vp_set_warnings(vp_render_tests)
vp_display_test(vp_render_tests FIRST_SERVER 120 COMMAND $<TARGET_FILE:vp_render_tests>)
set_tests_properties(vp_render_tests PROPERTIES LABELS "unit;render")
if(VP_SANITIZE)
  # Mesa's GL driver (dlopened by libGL, and closed before LeakSanitizer reports) leaves a few
  # hundred allocations at exit; the mesh and camera cases, which open no GL context, report none.
  set_tests_properties(vp_render_tests PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
