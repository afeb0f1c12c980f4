# Warning flags for the project's own targets (never for third-party headers, which come in as
# system includes). VP_WERROR turns them into errors; CI sets it.
function(vp_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string operator+ at -O2 and
  # above (GCC bug 105329); the warning says nothing about our code there.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  # Sanitizer instrumentation makes GCC's flow analysis report uninitialised reads inside
  # std::variant and std::optional that cannot happen; the sanitizers themselves check for real ones.
  if(VP_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
  if(VP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
