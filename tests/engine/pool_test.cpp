// Reuse across items: a stage's pool hands a buffer out again only once no payload holds it, and
// the scheduler releases each value once its last reader has run, so that the pool gets it back
// while the item still waits for its sinks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vp/recycling_pool.hpp>

#include "support/engine_fixture.hpp"

namespace vp::test {
namespace {

TEST(RecyclingPool, HandsBackOnlyWhatNoOneHolds) {
  RecyclingPool<int> pool(2);
  EXPECT_EQ(pool.reusable(), nullptr) << "empty";
  std::shared_ptr<int> a = pool.keep(std::make_shared<int>(1));
  EXPECT_EQ(pool.reusable(), nullptr) << "a is held";
  std::shared_ptr<int> b = pool.keep(std::make_shared<int>(2));
  std::shared_ptr<int> c = pool.keep(std::make_shared<int>(3));
  EXPECT_EQ(pool.size(), 2u) << "at most its limit";
  const int* b_address = b.get();
  b.reset();
  EXPECT_EQ(pool.reusable().get(), b_address) << "b was released";
  c.reset();  // never kept: gone
  EXPECT_EQ(pool.size(), 2u);
  EXPECT_EQ(*a, 1);
}

// Items hold their buffers across later items (test.KeepBuffers keeps the last four): the pool
// must make new ones meanwhile, and reuse a buffer only once it is let go of.
TEST(RecyclingPool, NeverRefillsABufferAPayloadStillHolds) {
  run(R"(vpipe: 1
source: {type: test.Source, params: {count: 120}}
stages:
  - {id: add, type: test.Add, in: {value: source.value}, params: {add: 0, jitter_us: 300}}
  - {id: fill, type: test.PooledFill, in: {value: add.value}}
  - {id: keep, type: test.KeepBuffers, in: {buffer: fill.buffer, value: add.value}, params: {keep: 4}}
sinks:
  - {type: test.Collect, in: {value: keep.value}}
)",
      jobs(2));
  ASSERT_EQ(collected().size(), 120u);
  for (std::size_t i = 0; i < 120; ++i) EXPECT_EQ(collected()[i].value, static_cast<double>(i)) << i;
  EXPECT_EQ(counters().changed_while_held.load(), 0);
  EXPECT_GT(counters().pool_reuses.load(), 0) << "buffers were reused: the check above could fail";
}

// The buffer's last reader is `read`; the item then spends its time in `slow` and waiting for the
// in-order sink. Released after `read`, the buffer is back in its pool before the instance set
// serves another item, so no pool ever needs a second buffer.
TEST(RecyclingPool, ValuesAreReleasedAfterTheirLastReader) {
  run(R"(vpipe: 1
source: {type: test.Source, params: {count: 80}}
stages:
  - {id: fill, type: test.PooledFill, in: {value: source.value}}
  - {id: read, type: test.BufferValue, in: {buffer: fill.buffer}}
  - {id: slow, type: test.Add, in: {value: read.value}, params: {add: 0, jitter_us: 2000}}
sinks:
  - {type: test.Collect, in: {value: slow.value}}
)",
      jobs(2));
  ASSERT_EQ(collected().size(), 80u);
  for (std::size_t i = 0; i < 80; ++i) EXPECT_EQ(collected()[i].value, static_cast<double>(i)) << i;
  EXPECT_EQ(counters().max_pool_size.load(), 1);
  EXPECT_GT(counters().pool_reuses.load(), 0);
}

}  // namespace
}  // namespace vp::test
