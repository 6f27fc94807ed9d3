#pragma once
// `--shard auto` and `--shard auto/N`: the shard a job-array engine gave this
// process, read from its environment (docs/deploy.md, "Shards from the
// environment"), so one job script serves every task of the array.
#include <functional>
#include <string>

#include "grade/grade_batch.h"

namespace sheen {

// The variable lookup (getenv in the program, a map in tests); nullptr for unset.
using EnvironmentLookup = std::function<const char*(const char*)>;

// "i/n" as parse_shard; "auto" or "auto/N" from the first engine found:
// - Slurm job array: SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT,
//   SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_STEP (sbatch(1), "OUTPUT
//   ENVIRONMENT VARIABLES"): shard (ID - MIN) / STEP + 1 of COUNT; N, if
//   given, must equal COUNT.
// - Kubernetes Indexed Job: JOB_COMPLETION_INDEX (0-based; the Job's
//   completions are not in the pod's environment, so N is required): shard
//   INDEX + 1 of N.
// - GNU parallel: PARALLEL_SEQ (the job's sequence number, 1-based, `{#}`;
//   not PARALLEL_JOBSLOT, `{%}`, which is reused by later jobs): shard SEQ
//   of N (N required).
// Error(usage) naming --shard when no engine's variables are set, N is
// missing where required, or the values are not numbers or out of range.
Shard resolve_shard(const std::string& text, const EnvironmentLookup& env);

// resolve_shard with the process's environment.
Shard resolve_shard(const std::string& text);

}  // namespace sheen
