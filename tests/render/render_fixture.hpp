#pragma once
// A renderer for the tests, or a skip that says why there is none (a failure under CI, which
// provides an X server through xvfb-run).
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <vp/error.hpp>

#include "offscreen_renderer.hpp"

namespace vp::render::test {

inline std::unique_ptr<OffscreenRenderer> renderer_or_skip_reason(std::string* why) {
  try {
    return std::make_unique<OffscreenRenderer>();
  } catch (const Error& e) {
    *why = e.what();
    return nullptr;
  }
}

#define VP_RENDERER_OR_SKIP(name)                                                            \
  std::string why_no_renderer;                                                               \
  auto name = ::vp::render::test::renderer_or_skip_reason(&why_no_renderer);                 \
  if (!name) {                                                                               \
    if (std::getenv("CI") != nullptr) FAIL() << "CI needs an X server: " << why_no_renderer; \
    GTEST_SKIP() << why_no_renderer;                                                         \
  }

}  // namespace vp::render::test
