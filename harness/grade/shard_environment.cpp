#include "grade/shard_environment.h"

#include <cstdlib>
#include <optional>
#include <regex>

#include <fmt/format.h>

#include "util/error.h"

namespace sheen {
namespace {

[[noreturn]] void refuse(const std::string& why) { throw Error(ExitCode::usage, "--shard auto: " + why); }

// A variable's value as a number 0..999999; nullopt if unset.
std::optional<int> number(const EnvironmentLookup& env, const char* name) {
  const char* value = env(name);
  if (value == nullptr) return std::nullopt;
  static const std::regex digits("[0-9]{1,6}");
  if (!std::regex_match(value, digits)) refuse(fmt::format("{}='{}' is not a number", name, value));
  return std::stoi(value);
}

Shard checked(Shard s, const char* engine) {
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    refuse(fmt::format("{} gives shard {} of {}: expected 1 <= i <= n", engine, s.index, s.count));
  return s;
}

// given_count: N of auto/N, 0 for plain auto.
Shard slurm_shard(const EnvironmentLookup& env, int id, int given_count) {
  const std::optional<int> count = number(env, "SLURM_ARRAY_TASK_COUNT");
  if (!count) refuse("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not");
  const int min = number(env, "SLURM_ARRAY_TASK_MIN").value_or(0);
  const int step = std::max(number(env, "SLURM_ARRAY_TASK_STEP").value_or(1), 1);
  if (id < min || (id - min) % step != 0)
    refuse(fmt::format("SLURM_ARRAY_TASK_ID {} is not MIN {} plus a multiple of STEP {} (an array with gaps: "
                       "give --shard i/n yourself)",
                       id, min, step));
  if (given_count != 0 && given_count != *count)
    refuse(fmt::format("auto/{}, but the Slurm array has {} tasks", given_count, *count));
  return checked({(id - min) / step + 1, *count}, "Slurm");
}

Shard counted_shard(int given_count, int index, const char* variable, const char* engine) {
  if (given_count == 0)
    refuse(fmt::format("{} is set ({}): give the number of shards as --shard auto/N", variable, engine));
  return checked({index, given_count}, engine);
}

}  // namespace

Shard resolve_shard(const std::string& text, const EnvironmentLookup& env) {
  static const std::regex form("auto(?:/([0-9]{1,6}))?");
  std::smatch m;
  if (!std::regex_match(text, m, form)) return parse_shard(text);
  const int given = m[1].matched ? std::stoi(m[1].str()) : 0;  // 0: plain auto
  if (m[1].matched && given == 0) refuse("auto/0: the number of shards must be at least 1");
  if (const auto id = number(env, "SLURM_ARRAY_TASK_ID")) return slurm_shard(env, *id, given);
  if (const auto index = number(env, "JOB_COMPLETION_INDEX"))
    return counted_shard(given, *index + 1, "JOB_COMPLETION_INDEX", "Kubernetes Indexed Job");
  if (const auto seq = number(env, "PARALLEL_SEQ")) return counted_shard(given, *seq, "PARALLEL_SEQ", "GNU parallel");
  refuse("no job array found: none of SLURM_ARRAY_TASK_ID (Slurm), JOB_COMPLETION_INDEX (Kubernetes Indexed Job), "
         "PARALLEL_SEQ (GNU parallel) is set");
}

Shard resolve_shard(const std::string& text) {
  return resolve_shard(text, [](const char* name) { return std::getenv(name); });
}

}  // namespace sheen
