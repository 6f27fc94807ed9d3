#include "compare/parallel_rows.h"

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

#include "util/error.h"

namespace sheen {

int resolve_thread_count(int threads, int rows) {
  if (threads < 0) throw Error(ExitCode::usage, "--threads: must be >= 0");
  int count = threads;
  if (count == 0) count = static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(count, 1, std::max(rows, 1));
}

void parallel_rows(int rows, int threads, const std::function<void(int y)>& row) {
  const int count = resolve_thread_count(threads, rows);
  auto run_band = [&](int band, std::exception_ptr& error) {
    const int begin = static_cast<int>(static_cast<long long>(rows) * band / count);
    const int end = static_cast<int>(static_cast<long long>(rows) * (band + 1) / count);
    try {
      for (int y = begin; y < end; ++y) row(y);
    } catch (...) {
      error = std::current_exception();
    }
  };
  std::vector<std::exception_ptr> errors(count);
  std::vector<std::thread> workers;
  for (int band = 1; band < count; ++band) workers.emplace_back(run_band, band, std::ref(errors[band]));
  run_band(0, errors[0]);  // the calling thread takes the first band
  for (auto& worker : workers) worker.join();
  for (const auto& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

}  // namespace sheen
