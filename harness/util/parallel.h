#pragma once
// Runs work(0) ... work(threads - 1) at once: work(0) on the calling thread,
// the others on threads of their own (a pool's workers where `pool` has
// enough, worker_pool.h), all finished before it returns. The first
// exception thrown by any of them is rethrown after all have finished; the
// others can stop early by polling `stop` (set once one has thrown).
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "util/worker_pool.h"

namespace sheen {

template <class Work>
void run_on_threads(int threads, Work&& work, std::atomic<bool>* stop = nullptr, WorkerPool* pool = nullptr) {
  std::exception_ptr error;
  std::mutex error_mutex;
  auto guarded = [&](int index) {
    try {
      work(index);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      if (stop != nullptr) *stop = true;
    }
  };
  if (pool != nullptr && threads - 1 <= pool->workers()) {
    pool->run(threads, guarded);
  } else {
    std::vector<std::thread> started;
    for (int i = 1; i < threads; ++i) started.emplace_back(guarded, i);
    guarded(0);
    for (std::thread& t : started) t.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace sheen
