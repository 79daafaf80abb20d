// The worker pool hands every item of a loop to exactly one thread, loop after loop, whether its
// waiting threads spin, block, or both (short and long gaps between loops); scripts/sanitizers.sh
// runs these under TSan.
#include "polyform/physics/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace polyform {
namespace {

using std::chrono::microseconds;

// `loops` loops of `count` items in chunks of `chunk`; every `pause_every` loops the caller
// sleeps past the spin, so that the workers block and must be woken.
void check_every_item_once(int threads, microseconds spin, int count, int chunk, int loops, int pause_every) {
  WorkerPool pool(threads, spin);
  std::vector<int> hits(static_cast<std::size_t>(count), 0);  // each written by one thread per loop
  std::atomic<int> bad_thread{0};
  for (int loop = 0; loop < loops; ++loop) {
    pool.for_chunks(count, chunk, [&](int begin, int end, int thread) {
      if (thread < 0 || thread >= threads || begin < 0 || end > count || begin >= end) ++bad_thread;
      for (int i = begin; i < end; ++i) ++hits[static_cast<std::size_t>(i)];
    });
    if (pause_every > 0 && loop % pause_every == 0) std::this_thread::sleep_for(spin + microseconds(300));
  }
  EXPECT_EQ(bad_thread.load(), 0);
  for (int i = 0; i < count; ++i) EXPECT_EQ(hits[static_cast<std::size_t>(i)], loops) << "item " << i;
}

TEST(WorkerPool, EveryItemOnceWithSpinningWorkers) {
  check_every_item_once(2, WorkerPool::kDefaultSpin, 1000, 7, 2000, 0);
  check_every_item_once(3, WorkerPool::kDefaultSpin, 257, 1, 500, 0);
}

TEST(WorkerPool, EveryItemOnceWithBlockingWorkers) {
  check_every_item_once(2, microseconds(0), 1000, 64, 500, 0);
  check_every_item_once(3, microseconds(0), 100, 3, 300, 7);
}

TEST(WorkerPool, EveryItemOnceWhenWorkersFallAsleepBetweenLoops) {
  check_every_item_once(2, microseconds(50), 500, 16, 200, 3);
}

TEST(WorkerPool, SmallLoopsAndOneThreadRunOnTheCaller) {
  WorkerPool pool(1);
  int calls = 0;
  pool.for_chunks(10, 2, [&](int begin, int end, int thread) {
    EXPECT_EQ(thread, 0);
    EXPECT_EQ(begin, 0);
    EXPECT_EQ(end, 10);
    ++calls;
  });
  EXPECT_EQ(calls, 1);
  WorkerPool two(2);
  const auto caller = std::this_thread::get_id();
  two.for_chunks(5, 8, [&](int, int, int thread) {
    EXPECT_EQ(thread, 0);
    EXPECT_EQ(std::this_thread::get_id(), caller);
  });
  EXPECT_THROW(WorkerPool(0), std::invalid_argument);
}

}  // namespace
}  // namespace polyform
