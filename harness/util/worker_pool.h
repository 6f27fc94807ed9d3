#pragma once
// Worker threads kept from one parallel run to the next. The CPU reference
// renders a frame in milliseconds and runs two parallel phases per frame
// (geometry, tiles); starting and joining a thread for each took about 50 us
// on this project's 2-core VM, so a caller that renders many frames keeps
// one pool and passes it in (CpuRenderOptions::pool). Nothing is global:
// without a pool, run_on_threads (parallel.h) starts threads as before.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sheen {

// The hardware's thread count, at least 1 (render_cpu's default).
inline int hardware_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

class WorkerPool {
 public:
  // `workers` threads besides the callers' (0: none, every run is serial).
  explicit WorkerPool(int workers);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int workers() const { return static_cast<int>(threads_.size()); }

  // job(0) on the calling thread and job(1) ... job(threads - 1) on workers,
  // all finished before it returns; threads - 1 <= workers(). job must not
  // throw (run_on_threads passes one that catches). One run at a time: a
  // second caller waits for the first.
  void run(int threads, const std::function<void(int)>& job);

 private:
  void work(int index);

  // Before sleeping on a condition variable, a worker waits this long for
  // the next run and the caller this long for the workers (yielding):
  // runs follow each other within about 0.1 ms (geometry, tiles, the next
  // frame), and waking a sleeping thread on an idle vCPU cost more.
  static constexpr std::chrono::microseconds kSpin{200};

  std::mutex run_mutex_;  // serialises run()
  std::mutex mutex_;      // guards the fields below (the atomics are also read without it)
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;
  std::atomic<std::uint64_t> generation_ = 0;  // one per run
  int taking_part_ = 0;                        // job indices of this run: 1 .. taking_part_ - 1 on workers
  std::atomic<int> pending_ = 0;               // workers of this run not yet finished
  std::atomic<bool> quit_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace sheen
