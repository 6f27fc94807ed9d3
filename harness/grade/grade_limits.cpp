#include "grade/grade_limits.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "util/error.h"

namespace sheen {
namespace {

[[noreturn]] void bad_option(const std::string& option, const std::string& text, const std::string& expected) {
  throw Error(ExitCode::usage, fmt::format("{}: '{}': {}", option, text, expected));
}

// The multiplier of a --memory suffix, 0 for an unknown one.
std::uint64_t suffix_scale(const std::string& suffix) {
  if (suffix.empty()) return 1;
  if (suffix == "K" || suffix == "k") return 1ull << 10;
  if (suffix == "M") return 1ull << 20;
  if (suffix == "G") return 1ull << 30;
  return 0;
}

// The first number in `file`, if it holds one ("max" and missing files do not).
std::optional<std::uint64_t> number_in(const char* file) {
  std::ifstream in(file);
  std::uint64_t value = 0;
  if (in >> value) return value;
  return std::nullopt;
}

}  // namespace

std::uint64_t cgroup_memory_limit() {
  // A container sees the host's memory through sysconf; its own limit is its
  // cgroup's (v2 memory.max, v1 memory.limit_in_bytes; Linux cgroup docs).
  for (const char* file : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"})
    if (const auto limit = number_in(file)) return *limit;
  return std::numeric_limits<std::uint64_t>::max();
}

double parse_timeout(const std::string& text) {
  const std::string expected = fmt::format("expected seconds of CPU time, 0 < S <= {}", kMaxTimeoutSeconds);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  // from_chars also reads "nan" and "inf": refused here, with 0 and negatives.
  if (ec != std::errc() || ptr != end || !std::isfinite(value) || value <= 0.0 || value > kMaxTimeoutSeconds)
    bad_option("--timeout", text, expected);
  return value;
}

std::uint64_t parse_memory(const std::string& text) {
  const std::string expected = "expected bytes, optionally with K, M or G (powers of 1024), e.g. 8G";
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  const std::uint64_t scale = ec == std::errc() ? suffix_scale(std::string(ptr, end)) : 0;
  if (scale == 0 || value == 0 || value > std::numeric_limits<std::uint64_t>::max() / scale)
    bad_option("--memory", text, expected);
  return value * scale;
}

std::uint64_t default_memory_budget() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return kMaxTaskMemory;  // unknown: one child's worth
  const std::uint64_t physical = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
  const std::uint64_t half = std::min(physical, cgroup_memory_limit()) / 2;
  return std::max(half, task_memory_floor());  // one task at a time always fits
}

std::uint64_t task_memory_floor() {
  const long cpus = std::clamp(sysconf(_SC_NPROCESSORS_ONLN), 1L, 32L);
  return (512ull << 20) + (32ull << 20) * static_cast<std::uint64_t>(cpus);
}

std::uint64_t task_memory_limit(std::uint64_t budget, int jobs) {
  const std::uint64_t floor = task_memory_floor();
  if (budget < floor)
    throw Error(ExitCode::usage,
                fmt::format("--memory: {} is below the {} one task needs", memory_text(budget), memory_text(floor)));
  const std::uint64_t share = budget / static_cast<std::uint64_t>(std::max(jobs, 1));
  if (share < floor)
    throw Error(ExitCode::usage,
                fmt::format("--jobs {}: a memory budget of {} leaves {} per task, below the {} a task needs; "
                            "use --jobs {} or fewer, or a larger --memory",
                            jobs, memory_text(budget), memory_text(share), memory_text(floor), budget / floor));
  return std::min(kMaxTaskMemory, share);
}

ChildLimits task_limits(double timeout_s, std::uint64_t memory_bytes) {
  return {timeout_s, kWallClockFactor * timeout_s, memory_bytes};
}

std::string memory_text(std::uint64_t bytes) {
  if (bytes >= (1ull << 30) && bytes % (1ull << 30) == 0) return fmt::format("{} GiB", bytes >> 30);
  if (bytes >= (1ull << 30)) return fmt::format("{:.1f} GiB", static_cast<double>(bytes) / (1ull << 30));
  if (bytes >= (1ull << 20)) return fmt::format("{} MiB", bytes >> 20);
  return fmt::format("{} bytes", bytes);
}

}  // namespace sheen
