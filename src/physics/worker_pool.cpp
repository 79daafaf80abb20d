#include "polyform/physics/worker_pool.hpp"

#include <algorithm>
#include <stdexcept>

namespace polyform {

WorkerPool::WorkerPool(int threads) : threads_(threads) {
  if (threads < 1) throw std::invalid_argument("a worker pool needs at least one thread");
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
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
  {
    const std::lock_guard lock(mutex_);
    body_ = &body;
    count_ = count;
    chunk_ = std::max(1, chunk);
    next_ = 0;
    busy_ = threads_ - 1;
    ++generation_;
  }
  wake_.notify_all();
  drain(0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return busy_ == 0; });
  body_ = nullptr;
}

// Takes chunks until none is left.
void WorkerPool::drain(int thread) {
  for (;;) {
    int begin = 0;
    int end = 0;
    {
      const std::lock_guard lock(mutex_);
      if (next_ >= count_) return;
      begin = next_;
      end = std::min(count_, begin + chunk_);
      next_ = end;
    }
    (*body_)(begin, end, thread);
  }
}

void WorkerPool::work(int thread) {
  long seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    drain(thread);
    {
      const std::lock_guard lock(mutex_);
      --busy_;
    }
    done_.notify_one();
  }
}

}  // namespace polyform
