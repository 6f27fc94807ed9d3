#include "util/worker_pool.h"

#include <algorithm>
#include <chrono>

namespace sheen {
namespace {

// Yields until done() or until `limit` has passed.
template <class Done>
void spin_until(Done&& done, std::chrono::microseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  for (int i = 0; !done(); ++i) {
    if ((i & 63) == 63 && std::chrono::steady_clock::now() >= deadline) return;
    std::this_thread::yield();
  }
}

}  // namespace

WorkerPool::WorkerPool(int workers) {
  for (int i = 1; i <= workers; ++i) threads_.emplace_back([this, i] { work(i); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::run(int threads, const std::function<void(int)>& job) {
  std::lock_guard<std::mutex> serial(run_mutex_);
  const int helpers = std::max(0, std::min(threads, workers() + 1) - 1);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    taking_part_ = helpers + 1;
    pending_ = helpers;
    ++generation_;
  }
  if (helpers > 0) wake_.notify_all();
  job(0);
  spin_until([this] { return pending_.load() == 0; }, kSpin);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
}

void WorkerPool::work(int index) {
  std::uint64_t seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    lock.unlock();
    spin_until([&] { return quit_.load() || generation_.load() != seen; }, kSpin);
    lock.lock();
    wake_.wait(lock, [&] { return quit_ || generation_ != seen; });
    if (quit_) return;
    seen = generation_;
    if (index >= taking_part_) continue;  // not needed in this run
    const std::function<void(int)>* job = job_;
    lock.unlock();
    (*job)(index);
    lock.lock();
    if (--pending_ == 0) done_.notify_one();
  }
}

}  // namespace sheen
