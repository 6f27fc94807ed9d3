#pragma once
// Row-parallel loops for the comparator: contiguous bands of rows, one
// std::thread per band. Callers write per-row results into their own slots
// and combine them in row order, so results never depend on the thread count.
#include <functional>

namespace sheen {

// threads = 0: std::thread::hardware_concurrency() (at least 1); never more
// threads than rows. Throws Error(usage) for threads < 0.
int resolve_thread_count(int threads, int rows);

// Calls row(y) once for every y in [0, rows). The first exception (in band
// order) is rethrown after every thread has joined.
void parallel_rows(int rows, int threads, const std::function<void(int y)>& row);

}  // namespace sheen
