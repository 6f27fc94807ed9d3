// --shard auto from each job-array engine's variables (grade/shard_environment.h).
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "grade/shard_environment.h"
#include "util/error.h"

namespace sheen {
namespace {

using Variables = std::map<std::string, std::string>;

Shard shard_in(const std::string& text, const Variables& vars) {
  return resolve_shard(text, [&vars](const char* name) -> const char* {
    const auto found = vars.find(name);
    return found == vars.end() ? nullptr : found->second.c_str();
  });
}

// The usage error's message, "" if it resolved.
std::string refusal(const std::string& text, const Variables& vars) {
  try {
    shard_in(text, vars);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::usage);
    return e.what();
  }
  return "";
}

void expect_shard(const Shard& s, int index, int count) {
  EXPECT_EQ(s.index, index);
  EXPECT_EQ(s.count, count);
}

TEST(ShardEnvironment, AnExplicitShardIgnoresTheEnvironment) {
  expect_shard(shard_in("2/5", {{"SLURM_ARRAY_TASK_ID", "1"}}), 2, 5);
}

// sbatch --array=1-3: IDs 1..3, MIN 1, COUNT 3; --array=0-2 the same shards.
TEST(ShardEnvironment, SlurmArrayTasksAreTheShards) {
  for (int id = 1; id <= 3; ++id)
    expect_shard(shard_in("auto", {{"SLURM_ARRAY_TASK_ID", std::to_string(id)},
                                   {"SLURM_ARRAY_TASK_COUNT", "3"},
                                   {"SLURM_ARRAY_TASK_MIN", "1"},
                                   {"SLURM_ARRAY_TASK_STEP", "1"}}),
                 id, 3);
  expect_shard(shard_in("auto", {{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "3"},
                                 {"SLURM_ARRAY_TASK_MIN", "0"}}),
               1, 3);
  expect_shard(shard_in("auto/3", {{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "3"},
                                   {"SLURM_ARRAY_TASK_MIN", "0"}}),
               3, 3);
}

// sbatch --array=10-20:5: IDs 10, 15, 20 are shards 1..3.
TEST(ShardEnvironment, SlurmArrayWithAStep) {
  const Variables base{{"SLURM_ARRAY_TASK_COUNT", "3"}, {"SLURM_ARRAY_TASK_MIN", "10"}, {"SLURM_ARRAY_TASK_STEP", "5"}};
  Variables v = base;
  v["SLURM_ARRAY_TASK_ID"] = "15";
  expect_shard(shard_in("auto", v), 2, 3);
  v["SLURM_ARRAY_TASK_ID"] = "12";
  EXPECT_NE(refusal("auto", v).find("not MIN 10 plus a multiple of STEP 5"), std::string::npos);
}

TEST(ShardEnvironment, SlurmRefusesWhatDoesNotAddUp) {
  EXPECT_NE(refusal("auto", {{"SLURM_ARRAY_TASK_ID", "1"}}).find("SLURM_ARRAY_TASK_COUNT is not"), std::string::npos);
  EXPECT_NE(refusal("auto/4", {{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "3"},
                               {"SLURM_ARRAY_TASK_MIN", "1"}})
                .find("auto/4, but the Slurm array has 3 tasks"),
            std::string::npos);
  EXPECT_NE(refusal("auto", {{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "3"},
                             {"SLURM_ARRAY_TASK_MIN", "1"}})
                .find("shard 4 of 3"),
            std::string::npos);
  EXPECT_NE(refusal("auto", {{"SLURM_ARRAY_TASK_ID", "1x"}}).find("SLURM_ARRAY_TASK_ID='1x' is not a number"),
            std::string::npos);
}

// A Kubernetes Indexed Job's pods get JOB_COMPLETION_INDEX 0..completions-1.
TEST(ShardEnvironment, KubernetesIndexedJobNeedsTheCount) {
  expect_shard(shard_in("auto/4", {{"JOB_COMPLETION_INDEX", "0"}}), 1, 4);
  expect_shard(shard_in("auto/4", {{"JOB_COMPLETION_INDEX", "3"}}), 4, 4);
  EXPECT_NE(refusal("auto", {{"JOB_COMPLETION_INDEX", "0"}}).find("give the number of shards as --shard auto/N"),
            std::string::npos);
  EXPECT_NE(refusal("auto/4", {{"JOB_COMPLETION_INDEX", "4"}}).find("shard 5 of 4"), std::string::npos);
}

// parallel ... ::: 1 2 3: PARALLEL_SEQ 1..3 ({#}); the job slot ({%}) is not a shard.
TEST(ShardEnvironment, GnuParallelSequenceNumber) {
  expect_shard(shard_in("auto/3", {{"PARALLEL_SEQ", "2"}, {"PARALLEL_JOBSLOT", "1"}}), 2, 3);
  EXPECT_NE(refusal("auto/3", {{"PARALLEL_JOBSLOT", "1"}}).find("no job array found"), std::string::npos);
  EXPECT_NE(refusal("auto", {{"PARALLEL_SEQ", "2"}}).find("auto/N"), std::string::npos);
}

TEST(ShardEnvironment, SlurmComesBeforeTheOthers) {
  expect_shard(shard_in("auto", {{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "2"},
                                 {"SLURM_ARRAY_TASK_MIN", "1"}, {"PARALLEL_SEQ", "1"}}),
               2, 2);
}

TEST(ShardEnvironment, NoEngineIsAUsageErrorNamingEachOne) {
  const std::string why = refusal("auto", {});
  for (const char* name : {"SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX", "PARALLEL_SEQ"})
    EXPECT_NE(why.find(name), std::string::npos) << name;
  EXPECT_NE(refusal("autox", {}).find("expected i/n"), std::string::npos);
}

}  // namespace
}  // namespace sheen
