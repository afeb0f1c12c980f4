#pragma once
// Real data from ../shared/data (or VP_DATA_DIR), for tests labelled `realdata`. Without the data
// they skip with a message, except under CI (CI=true), where missing data is a failure.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace vp::test {

inline std::filesystem::path data_dir() {
  const char* env = std::getenv("VP_DATA_DIR");
  return env ? std::filesystem::path(env) : std::filesystem::path(VP_TEST_DATA_DIR);
}

}  // namespace vp::test

#define REQUIRE_DATA(sub)                                                                                              \
  do {                                                                                                                 \
    if (!std::filesystem::exists(::vp::test::data_dir() / sub)) {                                                      \
      const char* ci = std::getenv("CI");                                                                              \
      if (ci && std::string(ci) == "true") FAIL() << "real data missing under CI: " << (::vp::test::data_dir() / sub); \
      GTEST_SKIP() << "real data not found at " << (::vp::test::data_dir() / sub)                                      \
                   << " (set VP_DATA_DIR to ../shared/data)";                                                          \
    }                                                                                                                  \
  } while (0)
