#include "mutate/mutant_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <barrier>
#include <chrono>
#include <memory>
#include <mutex>

#include "golden/check_compare.h"
#include "golden/golden_store.h"
#include "mutate/mutation_operators.h"
#include "scene/scene_file.h"
#include "util/parallel.h"

namespace sheen {
namespace fs = std::filesystem;

bool MutantOutcome::equivalent() const {
  return compiles && std::all_of(scenes.begin(), scenes.end(), [](const SceneOutcome& s) {
           return s.status.empty() && s.effect.changed == 0;
         });
}

bool MutantOutcome::visible() const {
  return std::any_of(scenes.begin(), scenes.end(), [](const SceneOutcome& s) { return s.effect.is_visible(); });
}

int MutantOutcome::scenes_failing_check() const {
  return static_cast<int>(std::count_if(scenes.begin(), scenes.end(), [](const SceneOutcome& s) { return s.fails_check; }));
}

int MutantOutcome::scenes_with(Verdict verdict) const {
  return static_cast<int>(
      std::count_if(scenes.begin(), scenes.end(), [&](const SceneOutcome& s) { return s.verdict == verdict; }));
}

double MutantOutcome::max_effect() const {
  double m = 0.0;
  for (const SceneOutcome& s : scenes) m = std::max(m, s.effect.max);
  return m;
}

namespace {

struct JudgedScene {
  Scene scene;
  std::string relative;
  StoredGolden golden;
  ImageF reference;  // the unmodified shaders' picture on this run's renderer
};

struct TargetWork {
  MutationTarget target;
  ShaderPair shaders;
  std::vector<JudgedScene> scenes;
};

struct MutantJob {
  std::size_t target = 0;
  int index = 0;  // among all of the target's mutants
  Mutation mutation;
};

std::vector<TargetWork> selected_targets(const MutateOptions& o) {
  const std::vector<MutationTarget> all = mutation_targets(o.glsl_dir, o.roots.scenes);
  std::vector<TargetWork> work;
  for (const MutationTarget& target : all) {
    if (!o.tasks.empty() &&
        std::none_of(o.tasks.begin(), o.tasks.end(), [&](const std::string& e) { return names_target(e, target); }))
      continue;
    TargetWork w{target, {}, {}};
    for (const fs::path& file : target.scenes) {
      JudgedScene s{load_scene(file), "", {}, {}};
      const GoldenPaths paths = golden_paths(file, s.scene.format, o.roots);
      s.relative = paths.relative;
      s.golden = read_golden(paths);
      w.scenes.push_back(std::move(s));
    }
    w.shaders = load_shader_pair(w.scenes.front().scene, o.glsl_dir);
    work.push_back(std::move(w));
  }
  return work;
}

const std::string& mutated_text(const TargetWork& w) {
  return w.target.stage == ShaderStage::vertex ? w.shaders.vertex.text : w.shaders.fragment.text;
}

// Every mutant of the selected targets and operators.
std::vector<MutantJob> selected_mutants(const std::vector<TargetWork>& targets, const MutateOptions& o) {
  std::vector<MutantJob> jobs;
  std::vector<MutationOperator> all(std::begin(kAllMutationOperators), std::end(kAllMutationOperators));
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const auto mutations = generate_mutations(mutated_text(targets[t]), all);
    for (std::size_t i = 0; i < mutations.size(); ++i)
      if (o.operators.empty() ||
          std::find(o.operators.begin(), o.operators.end(), mutations[i].op) != o.operators.end())
        jobs.push_back({t, static_cast<int>(i), mutations[i]});
  }
  return jobs;
}

// Every k-th, from the first: the same selection on every run.
std::vector<MutantJob> every_kth(std::vector<MutantJob> jobs, int k) {
  std::vector<MutantJob> sampled;
  for (std::size_t i = 0; i < jobs.size(); i += static_cast<std::size_t>(std::max(1, k)))
    sampled.push_back(std::move(jobs[i]));
  return sampled;
}

// One render judged as `sheen check` judges it; with a reference, its
// effect against it too. A GL error fails the scene (as in check).
SceneOutcome judge_scene(GlRenderer& renderer, const JudgedScene& s, const ShaderPair& shaders,
                         const MutateOptions& o, ImageF* picture) {
  SceneOutcome out;
  out.scene = s.relative;
  try {
    ImageF image = renderer.render(s.scene, shaders).image;
    if (!s.reference.empty()) out.effect = picture_effect(s.reference, image);
    if (!s.golden.image) {
      out.status = "no golden";
    } else {
      const CompareResult r = compare_with_golden(s.golden, image, s.scene.tolerances, check_envelope(s.golden, o.ignore_envelope));
      out.verdict = r.verdict;
      out.max_error = r.max_error;
      out.pixels_failing = r.pixels_failing;
    }
    out.fails_check = !check_passes(out.verdict, o.allow_warn);
    if (picture) *picture = std::move(image);
  } catch (const Error& e) {
    if (e.code() == ExitCode::no_context) throw;
    out.verdict = Verdict::fail;
    out.status = e.what();
  }
  return out;
}

MutantOutcome run_mutant(GlRenderer& renderer, const TargetWork& w, const MutantJob& job, const MutateOptions& o) {
  MutantOutcome m;
  m.id = fmt::format("{}#{}", w.target.name, job.index);
  m.target = w.target.name;
  m.task = w.target.task;
  m.mutation = job.mutation;
  m.description = describe_mutation(mutated_text(w), job.mutation);
  ShaderPair shaders = w.shaders;
  std::string& text = w.target.stage == ShaderStage::vertex ? shaders.vertex.text : shaders.fragment.text;
  text = apply_mutation(text, job.mutation);
  try {
    renderer.compile(shaders);
  } catch (const ShaderError& e) {
    m.compiles = false;
    m.compile_error = e.what();
    return m;
  }
  for (const JudgedScene& s : w.scenes) m.scenes.push_back(judge_scene(renderer, s, shaders, o, nullptr));
  renderer.forget(shaders);
  return m;
}

struct References {
  std::vector<std::pair<std::size_t, std::size_t>> scenes;  // (target, scene)
  std::vector<SceneOutcome> outcomes;
};

References reference_jobs(const std::vector<TargetWork>& targets) {
  References r;
  for (std::size_t t = 0; t < targets.size(); ++t)
    for (std::size_t s = 0; s < targets[t].scenes.size(); ++s) r.scenes.push_back({t, s});
  r.outcomes.resize(r.scenes.size());
  return r;
}

}  // namespace

void check_task_names(const MutateOptions& o) {
  const std::vector<MutationTarget> all = mutation_targets(o.glsl_dir, o.roots.scenes);
  for (const std::string& entry : o.tasks)
    if (std::none_of(all.begin(), all.end(), [&](const MutationTarget& t) { return names_target(entry, t); }))
      throw Error(ExitCode::usage, fmt::format("--tasks {}: no such task (e.g. 02, 02_diffuse, torus.vert)", entry));
}

MutateRun run_mutants(const MutateOptions& o, std::ostream& progress) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<TargetWork> targets = selected_targets(o);
  std::vector<MutantJob> selection = selected_mutants(targets, o);
  const std::size_t generated = selection.size();
  const std::vector<MutantJob> jobs = every_kth(std::move(selection), o.sample);
  References refs = reference_jobs(targets);
  MutateRun run;
  run.targets = static_cast<int>(targets.size());
  run.mutants.resize(jobs.size());
  progress << fmt::format("{} targets, {} scenes, {} of {} mutants, {} workers\n", targets.size(), refs.scenes.size(),
                          jobs.size(), generated, o.jobs)
           << std::flush;

  AssetLibrary assets(o.assets);
  std::atomic<std::size_t> next_reference = 0, next_mutant = 0, done = 0;
  std::mutex progress_mutex;
  std::barrier references_done(o.jobs);
  run_on_threads(o.jobs, [&](int worker) {
    std::unique_ptr<GlRenderer> renderer;
    try {
      renderer = std::make_unique<GlRenderer>(o.gpu, assets);
      for (std::size_t i; (i = next_reference++) < refs.scenes.size();) {
        auto [t, s] = refs.scenes[i];
        JudgedScene& scene = targets[t].scenes[s];
        refs.outcomes[i] = judge_scene(*renderer, scene, targets[t].shaders, o, &scene.reference);
      }
    } catch (...) {
      references_done.arrive_and_drop();
      throw;
    }
    references_done.arrive_and_wait();
    if (worker == 0) {
      std::lock_guard lock(progress_mutex);
      run.driver = renderer->driver();
    }
    for (std::size_t i; (i = next_mutant++) < jobs.size();) {
      run.mutants[i] = run_mutant(*renderer, targets[jobs[i].target], jobs[i], o);
      const std::size_t finished = ++done;
      if (finished % 50 == 0 || finished == jobs.size()) {
        std::lock_guard lock(progress_mutex);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        progress << fmt::format("  {}/{} mutants ({:.0f} s)\n", finished, jobs.size(), s) << std::flush;
      }
    }
  });
  run.references = std::move(refs.outcomes);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace sheen
