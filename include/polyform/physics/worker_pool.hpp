#pragma once
// The calling thread plus `threads - 1` workers sharing a loop over independent items.
// Debian's Bullet is built without its task scheduler, so the threads come from here; the
// caller decides which parts of a step are independent (see island_world.hpp). Which thread
// handles an item is not fixed, so an item's work must not depend on the thread (or use only
// per-thread state picked by the thread index).
// A physics step hands work over several times, with short serial parts between: a thread that
// waits (a worker for the next loop, the caller for the workers) first spins for `spin`, since
// waking a blocked thread costs tens of microseconds on a virtual machine, and then blocks.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace polyform {

class WorkerPool {
 public:
  static constexpr std::chrono::microseconds kDefaultSpin{1000};

  /// `threads` >= 1 in all (1: everything runs on the caller); workers start on first use.
  explicit WorkerPool(int threads, std::chrono::microseconds spin = kDefaultSpin);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  [[nodiscard]] int threads() const { return threads_; }
  /// Calls body(begin, end, thread) over [0, count) in chunks of `chunk` items, on every thread
  /// (thread 0 is the caller), and returns when all are done.
  void for_chunks(int count, int chunk, const std::function<void(int, int, int)>& body);

 private:
  void work(int thread);
  void drain(int thread);
  // Spins up to spin_ until `ready` holds; true if it did.
  template <typename Ready>
  bool spin_until(Ready&& ready) const;

  int threads_;
  std::chrono::microseconds spin_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;  // guards the blocking waits
  std::condition_variable wake_;
  std::condition_variable done_;
  // The current loop: written by the caller before generation_ is bumped (release), read by
  // the workers after they see it (acquire).
  const std::function<void(int, int, int)>* body_ = nullptr;
  int count_ = 0;
  int chunk_ = 1;
  std::atomic<int> next_{0};         // next chunk start
  std::atomic<long> generation_{0};  // bumped for each loop
  std::atomic<int> busy_{0};         // workers still in the current loop
  std::atomic<bool> stop_{false};
};

}  // namespace polyform
