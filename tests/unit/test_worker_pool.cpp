// WorkerPool (util/worker_pool.h) through run_on_threads: every index runs
// exactly once per run, on distinct threads, for many runs of one pool; an
// exception reaches the caller and the pool keeps working; more threads
// than the pool has fall back to threads of their own; and a CPU render
// through a pool gives the bits of one without.
#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "cpu/cpu_renderer.h"
#include "scene/scene_file.h"
#include "util/parallel.h"
#include "util/worker_pool.h"
#include "test_paths.h"

namespace sheen {
namespace {

// The indices one run_on_threads call ran, and on how many distinct threads.
struct RunRecord {
  std::vector<int> count;
  std::set<std::thread::id> threads;
};

RunRecord record_run(int threads, WorkerPool* pool) {
  RunRecord r;
  r.count.assign(static_cast<std::size_t>(threads), 0);
  std::mutex m;
  run_on_threads(
      threads,
      [&](int i) {
        std::lock_guard<std::mutex> lock(m);
        ++r.count[static_cast<std::size_t>(i)];
        r.threads.insert(std::this_thread::get_id());
      },
      nullptr, pool);
  return r;
}

TEST(WorkerPool, EveryIndexRunsOnceOnItsOwnThreadInEveryRun) {
  WorkerPool pool(3);
  ASSERT_EQ(pool.workers(), 3);
  for (int run = 0; run < 200; ++run) {
    const int threads = 1 + run % 4;  // 1 .. 4: some runs leave workers idle
    const RunRecord r = record_run(threads, &pool);
    for (int i = 0; i < threads; ++i) ASSERT_EQ(r.count[static_cast<std::size_t>(i)], 1) << run << " " << i;
    ASSERT_EQ(r.threads.size(), static_cast<std::size_t>(threads)) << run;
    ASSERT_TRUE(r.threads.count(std::this_thread::get_id()));  // index 0 is the caller
  }
}

TEST(WorkerPool, MoreThreadsThanWorkersStartTheirOwn) {
  WorkerPool pool(1);
  const RunRecord r = record_run(4, &pool);
  EXPECT_EQ(r.count, (std::vector<int>{1, 1, 1, 1}));
  EXPECT_EQ(r.threads.size(), 4u);
  WorkerPool none(0);
  EXPECT_EQ(record_run(1, &none).count, std::vector<int>{1});
}

TEST(WorkerPool, AnExceptionReachesTheCallerAndThePoolGoesOn) {
  WorkerPool pool(2);
  for (const int failing : {0, 1, 2}) {
    std::atomic<bool> stop{false};
    std::atomic<int> ran{0};
    EXPECT_THROW(run_on_threads(
                     3,
                     [&](int i) {
                       ++ran;
                       if (i == failing) throw std::runtime_error("worker failed");
                     },
                     &stop, &pool),
                 std::runtime_error)
        << failing;
    EXPECT_EQ(ran, 3);  // every index ran and finished before the rethrow
    EXPECT_TRUE(stop);
  }
  const RunRecord after = record_run(3, &pool);
  EXPECT_EQ(after.count, (std::vector<int>{1, 1, 1}));
}

TEST(WorkerPool, CpuRenderThroughAPoolGivesTheSameBits) {
  AssetLibrary assets;
  Scene scene = load_scene(std::filesystem::path(SHEEN_SOURCE_DIR) / "scenes/tasks/09_combo.json",
                           {{"image.width", "96"}, {"image.height", "72"}});
  scene.format = OutputFormat::exr;  // unquantised: any difference shows
  CpuRenderOptions own;
  own.threads = 2;
  const ImageF expected = render_cpu(scene, assets, own);
  WorkerPool pool(2);
  CpuRenderOptions pooled = own;
  pooled.pool = &pool;
  for (int threads : {1, 2, 3}) {
    pooled.threads = threads;
    const ImageF image = render_cpu(scene, assets, pooled);
    ASSERT_EQ(image.pixels.size(), expected.pixels.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
      differing += std::bit_cast<std::uint32_t>(image.pixels[i]) != std::bit_cast<std::uint32_t>(expected.pixels[i]);
    }
    EXPECT_EQ(differing, 0u) << threads;
  }
}

}  // namespace
}  // namespace sheen
