#include "polyform/physics/worker_pool.hpp"

#include <algorithm>
#include <stdexcept>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace polyform {

WorkerPool::WorkerPool(int threads, std::chrono::microseconds spin) : threads_(threads), spin_(spin) {
  if (threads < 1) throw std::invalid_argument("a worker pool needs at least one thread");
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stop_.store(true, std::memory_order_release);
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

template <typename Ready>
bool WorkerPool::spin_until(Ready&& ready) const {
  if (ready()) return true;
  if (spin_.count() <= 0) return false;
  const auto until = std::chrono::steady_clock::now() + spin_;
  for (int k = 0;; ++k) {
    if (ready()) return true;
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();  // leaves the core's resources to a sibling hardware thread
#endif
    // The clock only every 64 polls: a poll is a few nanoseconds, the clock some 20.
    if ((k & 63) == 63 && std::chrono::steady_clock::now() >= until) return false;
  }
}

void WorkerPool::for_chunks(int count, int chunk, const std::function<void(int, int, int)>& body) {
  if (count <= 0) return;
  if (threads_ == 1 || count <= chunk) {
    body(0, count, 0);
    return;
  }
  if (workers_.empty()) {
    for (int t = 1; t < threads_; ++t) workers_.emplace_back([this, t] { work(t); });
  }
  body_ = &body;
  count_ = count;
  chunk_ = std::max(1, chunk);
  next_.store(0, std::memory_order_relaxed);
  busy_.store(threads_ - 1, std::memory_order_relaxed);
  {
    // Under the lock, so that a worker about to block cannot miss it.
    const std::lock_guard lock(mutex_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  drain(0);
  const auto all_done = [this] { return busy_.load(std::memory_order_acquire) == 0; };
  if (!spin_until(all_done)) {
    std::unique_lock lock(mutex_);
    done_.wait(lock, all_done);
  }
  body_ = nullptr;
}

// Takes chunks until none is left.
void WorkerPool::drain(int thread) {
  for (;;) {
    const int begin = next_.fetch_add(chunk_, std::memory_order_relaxed);
    if (begin >= count_) return;
    (*body_)(begin, std::min(count_, begin + chunk_), thread);
  }
}

void WorkerPool::work(int thread) {
  long seen = 0;
  for (;;) {
    const auto next_loop = [&] {
      return stop_.load(std::memory_order_acquire) || generation_.load(std::memory_order_acquire) != seen;
    };
    if (!spin_until(next_loop)) {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, next_loop);
    }
    if (stop_.load(std::memory_order_acquire)) return;
    seen = generation_.load(std::memory_order_acquire);
    drain(thread);
    if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      // The last one out: the caller may be blocked on done_ (taking the lock orders this
      // after its check of busy_).
      { const std::lock_guard lock(mutex_); }
      done_.notify_one();
    }
  }
}

}  // namespace polyform
